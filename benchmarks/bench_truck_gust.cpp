// Benchmarks of the truck gust LES: one coupling step of the two-way coupled provider
// (aero::Les with MovingBody: frame force, body pose, wall distance, flow step with the
// immersed truck, pressure extension, loads, CFL) on the case's grid, the truck yawing
// slowly so every step refreshes the distances, as in the coupled run.
//   BM_TruckGustLesStep/<grid>/<tolerance exponent>
// grid 0: the default (80 x 28 x 20, stretch 12); 1: the earlier default (96 x 48 x 32,
// stretch 8); 2: the `paper` preset (288 x 128 x 96, 3.5 M cells, dt 0.25 ms), registered
// only where the kernels run on a GPU (on two host cores one step takes seconds). Tolerance 1e-6 (the default) or 1e-8. Counters: cells/s, ns per cell and
// step, CG iterations per step, kernel launches of one more step (untimed).
#include <cmath>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include <crosswind/coupling/truck_gust_case.hpp>
#include <crosswind/coupling/truck_gust_les.hpp>
#include <crosswind/motion.hpp>
#include <crosswind/wind/crosswind_band.hpp>

#include "bench_main.hpp"

namespace {

namespace cw = crosswind;

cw::coupling::TruckGustCase truck_gust_case(int grid, int tolerance_exponent) {
  cw::io::CaseConfig config(cw::coupling::default_truck_gust_toml());
  if (grid == 1) config.merge_text("[les]\ncells_x = 96\ncells_y = 48\ncells_z = 32\nstretch_ratio = 8.0\n", "bench");
  if (grid == 2) config.merge_text(cw::coupling::truck_gust_preset("paper"), "preset paper");
  config.set(fmt::format("les.poisson_tolerance=1e-{}", tolerance_exponent));
  return cw::coupling::read_truck_gust_case(config);
}

void BM_TruckGustLesStep(benchmark::State& state) {
  using Les = cw::coupling::TruckGustLes<cw::motion::MovingBody>;
  const cw::coupling::TruckGustCase k = truck_gust_case(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const auto grid = cw::coupling::truck_gust_grid<typename Les::memory_space>(k);
  const cw::coupling::TruckGustBody body(k, grid);
  cw::aero::LesCouplingParams coupling = cw::coupling::truck_gust_coupling(k, grid);
  coupling.spinup = 0.0;
  const double dt = coupling.dt;
  cw::BodyKinematics kin{0.0, 0.0, 0.0, 0.0, k.initial.U, 0.0, 0.0};
  Les les(cw::coupling::truck_gust_flow(k, grid), body.body(), cw::motion::MovingBody{}, cw::wind::CrosswindBand(k.gust),
          coupling, kin);
  // Ten steps to leave the start behind, then the timed ones; the truck turns at 0.05 rad/s.
  auto advance = [&] {
    les.synchronize(kin.t, kin);
    kin.t += dt;
    kin.X += kin.U * dt;
    kin.r = 0.05;
    kin.psi += kin.r * dt;
  };
  for (int s = 0; s < 10; ++s) advance();
  long iterations = 0;
  const double seconds = cw::bench::timed(state, [&] {
    advance();
    iterations += les.last_status().poisson.iterations;
  });
  const double cells = static_cast<double>(grid.cell_count());
  const double steps = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<int64_t>(steps * cells));
  state.counters["cells/s"] = benchmark::Counter(steps * cells, benchmark::Counter::kIsRate);
  state.counters["cells"] = cells;
  state.counters["ns_per_cell_step"] = seconds * 1.0e9 / (steps * cells);
  state.counters["poisson_iterations"] = static_cast<double>(iterations) / steps;
  state.counters["launches_per_step"] = static_cast<double>(cw::bench::launches_of(advance));
  state.SetLabel(fmt::format("{} x {} x {}, dt {} s", grid.cells(0), grid.cells(1), grid.cells(2), dt));
}

void truck_gust_grids(benchmark::internal::Benchmark* b) {
  b->Args({0, 6})->Args({0, 8})->Args({1, 6});
  using Mem = cw::coupling::TruckGustLes<cw::motion::MovingBody>::memory_space;
  if (!std::is_same<Mem, Kokkos::HostSpace>::value) b->Args({2, 6});
  b->UseManualTime()->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_TruckGustLesStep)->Apply(truck_gust_grids);

CROSSWIND_BENCHMARK_MAIN()
