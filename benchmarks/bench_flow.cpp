// bench_flow: the flow kernels against the machine's memory bandwidth.
//   build/bin/bench_flow [--benchmark_filter=REGEX]
// Each benchmark times its kernel between fences (manual time) and reports bytes/s from the
// bytes the kernel must move at the least (each array read or written once per cell), so
// its distance from the STREAM-like triad's bandwidth can be read off. Periodic cubes.
#include <chrono>
#include <cmath>
#include <string>

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include "bench_main.hpp"

#include <crosswind/config.hpp>
#include <crosswind/flow/convection.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/grid.hpp>
#include <crosswind/poisson.hpp>

namespace cw = crosswind;
using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;

namespace {

cw::grid::RectilinearGrid<Mem> periodic_cube(int n, int ghosts) {
  const auto a = cw::grid::Axis::uniform(0.0, 2.0 * M_PI, n);
  return cw::grid::RectilinearGrid<Mem>({a, a, a}, ghosts, {true, true, true});
}

// Times `body` (which launches kernels) between fences, per iteration.
template <class Body>
void timed(benchmark::State& state, Body&& body) {
  for (auto _ : state) {
    Kokkos::fence();
    const auto t0 = std::chrono::steady_clock::now();
    body();
    Kokkos::fence();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

void counters(benchmark::State& state, double cells, double bytes_per_cell) {
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * cells * bytes_per_cell));
  state.counters["cells/s"] = benchmark::Counter(state.iterations() * cells, benchmark::Counter::kIsRate);
  state.counters["bytes_per_cell"] = bytes_per_cell;
}

// STREAM triad a = b + s c: 3 arrays of 8 bytes (the write-allocate read a CPU adds is not counted).
void BM_StreamTriad(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Kokkos::View<double*, Mem> a("crosswind::bench::a", n), b("crosswind::bench::b", n), c("crosswind::bench::c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  timed(state, [&] {
    Kokkos::parallel_for("crosswind::bench::triad", Kokkos::RangePolicy<Exec>(0, n),
                         KOKKOS_LAMBDA(const int i) { a(i) = b(i) + 0.5 * c(i); });
  });
  counters(state, n, 24.0);
}

void fill_taylor_green(const cw::grid::StaggeredFields<double, Mem>& f) {
  Kokkos::deep_copy(f.u, 0.3);
  Kokkos::deep_copy(f.v, -0.2);
  Kokkos::deep_copy(f.w, 0.1);
}

// Convective term of u, v, w: reads u, v, w and writes Cu, Cv, Cw once each (48 B/cell).
template <class Scheme>
void BM_ConvectiveTerm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, Scheme::stencil_half_width);
  const cw::grid::StaggeredFields<double, Mem> f(grid), c(grid);
  fill_taylor_green(f);
  const Exec exec;
  timed(state, [&] { cw::flow::convective_term(exec, grid, Scheme{}, f.u, f.v, f.w, c.u, c.v, c.w); });
  counters(state, grid.cell_count(), 48.0);
}

// Divergence: reads u, v, w, writes div (32 B/cell).
void BM_Divergence(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, 1);
  const cw::grid::StaggeredFields<double, Mem> f(grid);
  fill_taylor_green(f);
  const cw::poisson::Projection<Mem> projection(grid, cw::poisson::PoissonBoundary::for_grid(grid));
  auto div = cw::grid::make_field<cw::grid::Cell>(grid, "bench::div");
  const Exec exec;
  timed(state, [&] { projection.divergence(exec, f.u, f.v, f.w, div); });
  counters(state, grid.cell_count(), 32.0);
}

// One multigrid V-cycle (the pressure preconditioner); bytes not counted: it is a chain of
// small kernels over the levels, reported in cells/s.
void BM_VCycle(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, 1);
  const cw::poisson::MultigridPreconditioner<Mem> mg(grid, cw::poisson::PoissonBoundary::for_grid(grid));
  auto r = cw::grid::make_field<cw::grid::Cell>(grid, "bench::r");
  auto z = cw::grid::make_field<cw::grid::Cell>(grid, "bench::z");
  Kokkos::deep_copy(r, 1.0e-3);
  const Exec exec;
  timed(state, [&] { mg.apply(exec, r, z); });
  counters(state, grid.cell_count(), 0.0);
}

// The full LES step (Central2 + NoModel, pressure to 1e-6 relative from a warm start).
void BM_LesStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, 1);
  cw::flow::LesParams params;
  params.nu = 1.0e-3;
  params.poisson.relative_tolerance = 1.0e-6;
  cw::flow::LesSolver<cw::flow::convection::Central2> les(grid, params);
  les.set_velocity([](double x, double y, double) { return std::sin(x) * std::cos(y); },
                   [](double x, double y, double) { return -std::cos(x) * std::sin(y); },
                   [](double, double, double) { return 0.0; });
  les.step(1.0e-3);
  timed(state, [&] { les.step(1.0e-3); });
  counters(state, grid.cell_count(), 0.0);
  // time / (iterations x cells), in ns: the inverse of a rate of (iterations x cells / 1e9).
  state.counters["ns_per_cell_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(grid.cell_count()) * 1.0e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

} // namespace

BENCHMARK(BM_StreamTriad)->Arg(1 << 24)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTerm, cw::flow::convection::Central2)->Arg(64)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTerm, cw::flow::convection::KawamuraKuwahara3)->Arg(64)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Divergence)->Arg(64)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VCycle)->Arg(64)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LesStep)->Arg(32)->Arg(64)->UseManualTime()->Unit(benchmark::kMillisecond);

CROSSWIND_BENCHMARK_MAIN()
