#pragma once
// The main of every crosswind benchmark executable: Kokkos is initialised here (the library
// never does it), and the context names the crosswind version, git hash and Kokkos set-up.
#include <chrono>
#include <cstdint>
#include <string>

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <crosswind/config.hpp>

namespace crosswind::bench {

// Times `body` (which launches kernels) between fences, per iteration, as the benchmark's
// manual time; returns the total [s].
template <class Body>
double timed(benchmark::State& state, Body&& body) {
  double total = 0.0;
  for (auto _ : state) {
    Kokkos::fence();
    const auto t0 = std::chrono::steady_clock::now();
    body();
    Kokkos::fence();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(t);
    total += t;
  }
  return total;
}

// The kernel launches (parallel_for, _reduce, _scan, fills included) that `body` makes,
// counted through the Kokkos Tools callbacks; call it outside the timed loop. On a GPU each
// launch costs a few microseconds of latency whatever its size: a floor under a small
// grid's step that the host's timings do not show.
inline long& launch_counter() {
  static long n = 0;
  return n;
}
template <class Body>
long launches_of(Body&& body) {
  namespace kt = Kokkos::Tools::Experimental;
  void (*count)(const char*, std::uint32_t, std::uint64_t*) = [](const char*, std::uint32_t, std::uint64_t* id) {
    *id = static_cast<std::uint64_t>(launch_counter()++);
  };
  Kokkos::fence();
  launch_counter() = 0;
  kt::set_begin_parallel_for_callback(count);
  kt::set_begin_parallel_reduce_callback(count);
  kt::set_begin_parallel_scan_callback(count);
  body();
  Kokkos::fence();
  kt::set_begin_parallel_for_callback(nullptr);
  kt::set_begin_parallel_reduce_callback(nullptr);
  kt::set_begin_parallel_scan_callback(nullptr);
  return launch_counter();
}

} // namespace crosswind::bench

#define CROSSWIND_BENCHMARK_MAIN()                                                              \
  int main(int argc, char** argv) {                                                            \
    Kokkos::ScopeGuard kokkos(argc, argv);                                                     \
    benchmark::Initialize(&argc, argv);                                                        \
    benchmark::AddCustomContext("crosswind_version", CROSSWIND_VERSION_STRING);                \
    benchmark::AddCustomContext("crosswind_git", CROSSWIND_GIT_HASH);                          \
    benchmark::AddCustomContext("kokkos_version", std::to_string(KOKKOS_VERSION));             \
    benchmark::AddCustomContext("kokkos_execution_space", Kokkos::DefaultExecutionSpace::name()); \
    benchmark::RunSpecifiedBenchmarks();                                                       \
    benchmark::Shutdown();                                                                     \
    return 0;                                                                                  \
  }
