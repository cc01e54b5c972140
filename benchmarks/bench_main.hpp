#pragma once
// The main of every crosswind benchmark executable: Kokkos is initialised here (the library
// never does it), and the context names the crosswind version, git hash and Kokkos set-up.
#include <string>

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <crosswind/config.hpp>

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
