// bench_flow: the flow kernels against the machine's memory bandwidth.
//   build/bin/bench_flow [--benchmark_filter=REGEX]
// Each benchmark times its kernel between fences (manual time) and reports bytes/s from the
// bytes the kernel must move at the least (each array read or written once per cell, 8 B a
// double; ghosts, metrics and write-allocate traffic not counted), so its distance from the
// STREAM-like triad's bandwidth can be read off. Items = cells. Periodic cubes.
#include <chrono>
#include <cmath>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include "bench_main.hpp"

#include <crosswind/config.hpp>
#include <crosswind/flow/convection.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs.hpp>
#include <crosswind/grid.hpp>
#include <crosswind/poisson.hpp>

namespace cw = crosswind;
using crosswind::bench::timed;
using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;

namespace {

cw::grid::RectilinearGrid<Mem> periodic_cube(int n, int ghosts) {
  const auto a = cw::grid::Axis::uniform(0.0, 2.0 * M_PI, n);
  return cw::grid::RectilinearGrid<Mem>({a, a, a}, ghosts, {true, true, true});
}

// Bytes per cell counted for bytes/s: what the kernel must move at the least.
void counters(benchmark::State& state, double cells, double bytes_per_cell) {
  state.SetBytesProcessed(static_cast<int64_t>(static_cast<double>(state.iterations()) * cells * bytes_per_cell));
  state.SetItemsProcessed(static_cast<int64_t>(static_cast<double>(state.iterations()) * cells));
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * cells, benchmark::Counter::kIsRate);
  state.counters["moved_bytes_per_cell"] = bytes_per_cell;
}

// Net bytes allocated through Kokkos while `make` runs (Kokkos Tools allocation callbacks,
// the same on 3.4 and 4.x): all the memory an object built there holds in Views.
std::int64_t tracked_bytes = 0;
bool tracking = false;
void on_allocate(Kokkos_Profiling_SpaceHandle, const char*, const void*, uint64_t size) {
  if (tracking) tracked_bytes += static_cast<std::int64_t>(size);
}
void on_deallocate(Kokkos_Profiling_SpaceHandle, const char*, const void*, uint64_t size) {
  if (tracking) tracked_bytes -= static_cast<std::int64_t>(size);
}
template <class Make>
auto allocated_while(Make&& make, std::int64_t& bytes) {
  Kokkos::Tools::Experimental::set_allocate_data_callback(on_allocate);
  Kokkos::Tools::Experimental::set_deallocate_data_callback(on_deallocate);
  tracked_bytes = 0;
  tracking = true;
  auto object = make();
  tracking = false;
  Kokkos::Tools::Experimental::set_allocate_data_callback(nullptr);
  Kokkos::Tools::Experimental::set_deallocate_data_callback(nullptr);
  bytes = tracked_bytes;
  return object;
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

// The cost of a kernel launch itself: 100 launches of a kernel of range(0) trivial items,
// one fence after them (as the step's kernels run, fenced only at its reductions);
// reported per launch. With launches_per_step (BM_LesStep, bench_truck_gust) it bounds
// what a small grid's step can cost at the least.
void BM_KernelLaunch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Kokkos::View<double*, Mem> a("crosswind::bench::a", n);
  constexpr int launches = 100;
  const double seconds = timed(state, [&] {
    for (int r = 0; r < launches; ++r)
      Kokkos::parallel_for("crosswind::bench::launch", Kokkos::RangePolicy<Exec>(0, n),
                           KOKKOS_LAMBDA(const int i) { a(i) += 1.0; });
  });
  state.counters["us_per_launch"] = seconds * 1.0e6 / (static_cast<double>(state.iterations()) * launches);
}

void fill_taylor_green(const cw::grid::StaggeredFields<double, Mem>& f) {
  Kokkos::deep_copy(f.u, 0.3);
  Kokkos::deep_copy(f.v, -0.2);
  Kokkos::deep_copy(f.w, 0.1);
}

// The scheme a benchmark runs: default-constructed, except the truck case's zoned scheme,
// whose third-order zone is given the lower half of the cube along x.
template <class Scheme>
Scheme bench_scheme() {
  return Scheme{};
}

// A periodic cube with a velocity for Scheme, its convective-term outputs and the scheme.
template <class Scheme>
struct ConvectionCase {
  cw::grid::RectilinearGrid<Mem> grid;
  cw::grid::StaggeredFields<double, Mem> f, c;
  Scheme scheme = bench_scheme<Scheme>();
  explicit ConvectionCase(int n) : grid(periodic_cube(n, Scheme::stencil_half_width)), f(grid), c(grid) {
    fill_taylor_green(f);
  }
};

// Convective term of u, v, w: reads u, v, w and writes Cu, Cv, Cw once each (48 B/cell).
template <class Scheme>
void BM_ConvectiveTerm(benchmark::State& state) {
  const ConvectionCase<Scheme> b(static_cast<int>(state.range(0)));
  const Exec exec;
  timed(state, [&] { cw::flow::convective_term(exec, b.grid, b.scheme, b.f.u, b.f.v, b.f.w, b.c.u, b.c.v, b.c.w); });
  counters(state, b.grid.cell_count(), 48.0);
}

// The same kernels under each host launch, to compare them in one run: every point
// computing its six face fluxes (for_each_face_point), or tiles computing each face flux
// once (for_each_face_point_in_flux_form). convective_term picks one per scheme.
template <class Scheme, bool FluxOnce>
void BM_ConvectiveTermLaunch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ConvectionCase<Scheme> b(n);
  const Exec exec;
  const auto& f = b.f;
  const auto k0 = cw::flow::detail::convective_term_kernel<0>(b.grid, b.scheme, f.u, f.v, f.w, b.c.u);
  const auto k1 = cw::flow::detail::convective_term_kernel<1>(b.grid, b.scheme, f.u, f.v, f.w, b.c.v);
  const auto k2 = cw::flow::detail::convective_term_kernel<2>(b.grid, b.scheme, f.u, f.v, f.w, b.c.w);
  const std::array<int, 3> cells{n, n, n};
  timed(state, [&] {
    if constexpr (FluxOnce)
      cw::detail::for_each_face_point_in_flux_form("bench_flux_once", exec, cells, k0, k1, k2);
    else
      cw::detail::for_each_face_point("bench_flux_twice", exec, cells, k0, k1, k2);
  });
  counters(state, b.grid.cell_count(), 48.0);
}

// Viscous term: reads u, v, w, nu_t and writes Du, Dv, Dw (56 B/cell).
void BM_ViscousTerm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, 1);
  const cw::grid::StaggeredFields<double, Mem> f(grid), d(grid);
  fill_taylor_green(f);
  Kokkos::deep_copy(f.nu_t, 1.0e-4);
  const Exec exec;
  timed(state, [&] { cw::flow::viscous_term(exec, grid, 1.0e-3, f.nu_t, f.u, f.v, f.w, d.u, d.v, d.w); });
  counters(state, grid.cell_count(), 56.0);
}

// Smagorinsky eddy viscosity: reads u, v, w, writes nu_t (32 B/cell).
void BM_EddyViscosity(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, 1);
  const cw::grid::StaggeredFields<double, Mem> f(grid);
  fill_taylor_green(f);
  const Exec exec;
  timed(state, [&] { cw::flow::sgs::eddy_viscosity(exec, grid, cw::flow::sgs::Smagorinsky<>{}, f.u, f.v, f.w, f.nu_t); });
  counters(state, grid.cell_count(), 32.0);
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

// Gradient correction (u, v, w) -= s G phi, phi's halo included: reads phi, u, v, w and
// writes u, v, w (56 B/cell).
void BM_GradientCorrection(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = periodic_cube(n, 1);
  const cw::grid::StaggeredFields<double, Mem> f(grid);
  fill_taylor_green(f);
  const cw::poisson::Projection<Mem> projection(grid, cw::poisson::PoissonBoundary::for_grid(grid));
  auto phi = cw::grid::make_field<cw::grid::Cell>(grid, "bench::phi");
  Kokkos::deep_copy(phi, 1.0e-3);
  const Exec exec;
  timed(state, [&] { projection.correct(exec, phi, 1.0e-3, f.u, f.v, f.w); });
  counters(state, grid.cell_count(), 56.0);
}

// The V-cycle of a periodic cube with the line or the point smoother.
cw::poisson::MultigridPreconditioner<Mem> multigrid(const cw::grid::RectilinearGrid<Mem>& grid, bool line) {
  cw::poisson::MultigridParams params;
  params.smoother = line ? cw::poisson::Smoother::line : cw::poisson::Smoother::point;
  return cw::poisson::MultigridPreconditioner<Mem>(grid, cw::poisson::PoissonBoundary::for_grid(grid), params);
}

// One smoothing sweep of the V-cycle on the finest level, halo exchanges included. Point
// (red-black): reads b and x, writes x (24 B/cell). Line (zebra, x then y then z): the same
// and the level's reciprocal pivots, once per direction (96 B/cell; the Thomas work array,
// written and read back, not counted).
void BM_SmootherSweep(benchmark::State& state) {
  const bool line = state.range(1) != 0;
  const auto grid = periodic_cube(static_cast<int>(state.range(0)), 1);
  const auto mg = multigrid(grid, line);
  auto b = cw::grid::make_field<cw::grid::Cell>(grid, "bench::b");
  auto x = cw::grid::make_field<cw::grid::Cell>(grid, "bench::x");
  Kokkos::deep_copy(b, 1.0e-3);
  const Exec exec;
  timed(state, [&] { mg.smooth(exec, 0, b, x, 1, false); });
  state.SetLabel(line ? "line" : "point");
  counters(state, grid.cell_count(), line ? 96.0 : 24.0);
}

// One multigrid V-cycle (the pressure preconditioner): a chain of kernels over the levels,
// reported in cells/s (bytes not counted).
void BM_VCycle(benchmark::State& state) {
  const bool line = state.range(1) != 0;
  const auto grid = periodic_cube(static_cast<int>(state.range(0)), 1);
  const auto mg = multigrid(grid, line);
  auto r = cw::grid::make_field<cw::grid::Cell>(grid, "bench::r");
  auto z = cw::grid::make_field<cw::grid::Cell>(grid, "bench::z");
  Kokkos::deep_copy(r, 1.0e-3);
  const Exec exec;
  timed(state, [&] { mg.apply(exec, r, z); });
  state.SetLabel(line ? "line" : "point");
  counters(state, grid.cell_count(), 0.0);
}

// The full LES step, pressure to 1e-6 relative, warm-started from the previous step's
// increment (the solver's default), on the 3-D Taylor-Green vortex (u = sin x cos y cos z,
// v = -cos x sin y cos z, w = 0, which becomes three-dimensional and nonlinear at once), at
// CFL 0.3 after 10 untimed steps. range(1): 2 the automatic smoother (the default: lines
// where the grid is anisotropic, which this uniform cube is nowhere, so point everywhere),
// 1 line, 0 point.
// Counters: cells, ns_per_cell_step, bytes_per_cell (all memory the solver holds in Views /
// cells: net Kokkos allocations during its construction, tracked with the Kokkos Tools
// allocation callbacks), poisson_iterations per step, launches_per_step (kernel launches
// of one more step, untimed). Scalar: the solver's field type (float halves
// bytes_per_cell and the bytes every kernel moves; 1e-6 is just above float's attainable
// relative residual, ConjugateGradient::residual_floor).
template <class Scheme, class Model, class Scalar = double>
void BM_LesStep(benchmark::State& state) {
  using Solver = cw::flow::LesSolver<Scheme, Model, cw::flow::UniformInflow, Mem, Scalar>;
  const int n = static_cast<int>(state.range(0));
  static const cw::poisson::Smoother smoothers[] = {cw::poisson::Smoother::point, cw::poisson::Smoother::line,
                                                    cw::poisson::Smoother::automatic};
  static const char* smoother_names[] = {"point", "line", "automatic"};
  const int smoother = static_cast<int>(state.range(1));
  const auto grid = periodic_cube(n, Scheme::stencil_half_width);
  cw::flow::LesParams params;
  params.nu = 1.0e-3;
  params.poisson.relative_tolerance = 1.0e-6;
  params.poisson.multigrid.smoother = smoothers[smoother];
  std::int64_t bytes = 0;
  auto les = allocated_while(
      [&] { return std::make_unique<Solver>(grid, params, Scheme{}, Model{}); }, bytes);
  les->set_velocity([](double x, double y, double z) { return std::sin(x) * std::cos(y) * std::cos(z); },
                    [](double x, double y, double z) { return -std::cos(x) * std::sin(y) * std::cos(z); },
                    [](double, double, double) { return 0.0; });
  const double dt = les->max_stable_dt(0.3);
  for (int s = 0; s < 10; ++s) les->step(dt);
  long iterations = 0;
  const double seconds = timed(state, [&] { iterations += les->step(dt).poisson.iterations; });
  const double cells = static_cast<double>(grid.cell_count());
  const double steps = static_cast<double>(state.iterations());
  counters(state, cells, 0.0);
  state.SetLabel(std::string(smoother_names[smoother]) + (sizeof(Scalar) == 4 ? " float" : " double"));
  state.counters["cells"] = cells;
  state.counters["bytes_per_cell"] = static_cast<double>(bytes) / cells;
  state.counters["poisson_iterations"] = static_cast<double>(iterations) / steps;
  state.counters["ns_per_cell_step"] = seconds * 1.0e9 / (steps * cells);
  state.counters["launches_per_step"] = static_cast<double>(cw::bench::launches_of([&] { les->step(dt); }));
}

using Central2 = cw::flow::convection::Central2;
using KK3 = cw::flow::convection::KawamuraKuwahara3;
using Blended = cw::flow::convection::Blended<Central2, cw::flow::convection::Upwind1>;
// The truck case's scheme (coupling::TruckGustConvection, not included here: it brings the whole case).
using TruckZoned = cw::flow::convection::Zoned<KK3, Blended>;
using NoModel = cw::flow::sgs::NoModel;
using Smagorinsky = cw::flow::sgs::Smagorinsky<>;

template <>
TruckZoned bench_scheme<TruckZoned>() {
  cw::flow::convection::Box zone;
  zone.lo[0] = 0.0, zone.hi[0] = M_PI;
  zone.lo[1] = zone.lo[2] = -1.0;
  zone.hi[1] = zone.hi[2] = 2.0 * M_PI + 1.0;
  return TruckZoned(zone, KK3{}, Blended(0.05));
}

// The full step's grids: 32^3 to 128^3, and 256^3 (16.8 M cells) where the kernels run on a
// GPU, whose memory holds it and whose step at 128^3 is too short to show the bandwidth
// limit; on the host 256^3 would take minutes per run for nothing 128^3 does not show.
template <int... Smoothers>
void les_step_grids(benchmark::internal::Benchmark* b) {
  std::vector<std::int64_t> sizes{32, 64, 128};
  if (!std::is_same<Mem, Kokkos::HostSpace>::value) sizes.push_back(256);
  b->ArgsProduct({sizes, {Smoothers...}})->UseManualTime()->Unit(benchmark::kMillisecond);
}

} // namespace

#define CROSSWIND_SIZES ->Arg(32)->Arg(64)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond)
BENCHMARK(BM_StreamTriad)->Arg(1 << 24)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KernelLaunch)->Arg(1)->Arg(1024)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTerm, Central2) CROSSWIND_SIZES;
BENCHMARK_TEMPLATE(BM_ConvectiveTerm, KK3) CROSSWIND_SIZES;
BENCHMARK_TEMPLATE(BM_ConvectiveTerm, Blended) CROSSWIND_SIZES;
BENCHMARK_TEMPLATE(BM_ConvectiveTerm, TruckZoned) CROSSWIND_SIZES;
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, Central2, false)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, Central2, true)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, Blended, false)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, Blended, true)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, KK3, false)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, KK3, true)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, TruckZoned, false)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ConvectiveTermLaunch, TruckZoned, true)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViscousTerm) CROSSWIND_SIZES;
BENCHMARK(BM_EddyViscosity) CROSSWIND_SIZES;
BENCHMARK(BM_Divergence) CROSSWIND_SIZES;
BENCHMARK(BM_GradientCorrection) CROSSWIND_SIZES;
BENCHMARK(BM_SmootherSweep)->ArgsProduct({{32, 64, 128}, {1, 0}})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VCycle)->ArgsProduct({{32, 64, 128}, {1, 0}})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LesStep, Central2, NoModel)->Apply(les_step_grids<2, 1, 0>);
BENCHMARK_TEMPLATE(BM_LesStep, Central2, NoModel, float)->Apply(les_step_grids<2, 1>);
BENCHMARK_TEMPLATE(BM_LesStep, Blended, Smagorinsky)->Apply(les_step_grids<2, 1>);

CROSSWIND_BENCHMARK_MAIN()
