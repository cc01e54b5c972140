// The device rules of the time-step loop (issue 3: "no per-step allocation, no host copies
// per step beyond a few reduced scalars"), checked on the host through the Kokkos Tools
// callbacks (kokkos_events.hpp). After a first step, which may size what it fills lazily
// (the coupled provider's wall distance of the body's yaw), each further step
//  - allocates no View: on a GPU an allocation is a device malloc and a synchronisation;
//  - copies only between the solver's own Views, never a View into a host scalar or into
//    a host array: the solver's scalars (Poisson residuals, CFL, loads) come back as
//    reduction results, not as copies. A host array is told by its label: Kokkos names a
//    create_mirror "<label>_mirror", crosswind names its host arrays "..._host", and every
//    View of the solver's is labelled "crosswind::...";
// and the number of kernel launches per step is reported: on a GPU each costs a few
// microseconds of launch latency whatever its size, a floor under a small grid's step.
#include <string>

#include <gtest/gtest.h>

#include <crosswind/coupling/truck_gust_case.hpp>
#include <crosswind/coupling/truck_gust_les.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/convection/kawamura_kuwahara3.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/flow/sgs/wale.hpp>
#include <crosswind/io/case_config.hpp>
#include <crosswind/motion.hpp>
#include <crosswind/wind/crosswind_band.hpp>

#include <kokkos_events.hpp>
#include <report.hpp>

namespace {
namespace cw = crosswind;
using Memory = Kokkos::DefaultExecutionSpace::memory_space;
using Grid = cw::grid::RectilinearGrid<Memory>;
using Events = cw::test::KokkosEvents;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
// A View of the solver's in its own memory space (the module comment's label rule).
bool solver_view(const std::string& label) {
  return starts_with(label, "crosswind::") && !ends_with(label, "_mirror") && !ends_with(label, "_host");
}

// The assertions of the module comment, on what was recorded over n steps.
void expect_device_clean(const Events::Recorded& r, int n, const std::string& what) {
  EXPECT_TRUE(r.allocations.empty()) << what << ": " << r.allocations.size() << " allocations in " << n
                                     << " steps, the first: " << (r.allocations.empty() ? "" : r.allocations.front());
  long scalar_fills = 0;
  for (const auto& c : r.copies) {
    if (Events::is_scalar(c.src)) {  // a fill with a value: a kernel on the device, no transfer
      EXPECT_TRUE(solver_view(c.dst)) << what << ": fill of '" << c.dst << "'";
      ++scalar_fills;
      continue;
    }
    if (Events::is_scalar(c.dst)) {
      ADD_FAILURE() << what << ": View '" << c.src << "' copied into a host scalar";
      continue;
    }
    EXPECT_TRUE(solver_view(c.dst) && solver_view(c.src))
        << what << ": copy '" << c.src << "' -> '" << c.dst << "' (" << c.bytes << " B), not between the solver's Views";
  }
  cw::test::report(what + " kernel launches per step", static_cast<double>(r.launches) / n);
  cw::test::report(what + " View copies per step", static_cast<double>(static_cast<long>(r.copies.size()) - scalar_fills) / n);
}

Grid box(int n, bool periodic) {
  return Grid({cw::grid::Axis::uniform(0, 1, n), cw::grid::Axis::clustered(0, 1, n, 0.0, 0.3, 3.0, 0.2),
               cw::grid::Axis::uniform(0, 1, n)},
              2, {periodic, false, periodic});
}

// A channel-like shear flow, steps of the largest stable dt (its reduction included).
template <class Solver>
void run_solver(Solver& s, int steps) {
  s.set_velocity([](double, double y, double z) { return std::sin(3.0 * y) * (1.0 + 0.1 * std::cos(6.28 * z)); },
                 [](double x, double, double) { return 0.05 * std::sin(6.28 * x); },
                 [](double, double, double) { return 0.0; });
  for (int n = 0; n < steps; ++n) s.step(s.max_stable_dt(0.4));
}

} // namespace

// Periodic x and z, walls along y (clustered): Central2 without a model, the point
// smoother on the isotropic coarse levels, lines on the fine ones.
TEST(StepLoop, PeriodicChannelAllocatesNothingAndCopiesNoScalar) {
  using Solver = cw::flow::LesSolver<cw::flow::convection::Central2, cw::flow::sgs::NoModel>;
  cw::flow::LesParams p;
  p.nu = 1e-3;
  Solver s(box(16, true), p);
  run_solver(s, 1);
  const int n = 4;
  Events events;
  for (int m = 0; m < n; ++m) s.step(s.max_stable_dt(0.4));
  expect_device_clean(events.recorded(), n, "periodic channel");
}

// Walls, an inflow and a convective outflow (its mass-flux correction is a reduction),
// KK3 and WALE.
TEST(StepLoop, InflowOutflowBoxAllocatesNothingAndCopiesNoScalar) {
  using Solver = cw::flow::LesSolver<cw::flow::convection::KawamuraKuwahara3, cw::flow::sgs::Wale>;
  const Grid g = box(16, false);
  cw::flow::BoxBoundary b = cw::flow::BoxBoundary::for_grid(g, cw::flow::FaceKind::no_slip);
  b.face(0, 0).kind = cw::flow::FaceKind::dirichlet;
  b.face(0, 1).kind = cw::flow::FaceKind::outflow;
  cw::flow::LesParams p;
  p.nu = 1e-3;
  Solver s(g, b, p, {}, {}, cw::flow::UniformInflow::everywhere({1.0, 0.0, 0.0}));
  run_solver(s, 1);
  const int n = 4;
  Events events;
  for (int m = 0; m < n; ++m) s.step(s.max_stable_dt(0.4));
  expect_device_clean(events.recorded(), n, "inflow-outflow box");
}

// The truck gust case's coupled step on the smoke preset's grid: frame force, body pose,
// wall distance of the new yaw, the flow step with the immersed truck (Zoned KK3 / Blended,
// Smagorinsky-Van Driest, gust inflow), the pressure extension, loads and CFL; the truck
// turns at 0.05 rad/s, so every step moves the body.
template <class Motion>
void coupled_truck_steps(const std::string& what) {
  using Les = cw::coupling::TruckGustLes<Motion>;
  cw::io::CaseConfig config(cw::coupling::default_truck_gust_toml());
  config.merge_text("[les]\ncells_x = 32\ncells_y = 16\ncells_z = 16\nstretch_ratio = 4.0\ndt = 0.004\n", "smoke");
  const cw::coupling::TruckGustCase k = cw::coupling::read_truck_gust_case(config);
  const auto grid = cw::coupling::truck_gust_grid<typename Les::memory_space>(k);
  const cw::coupling::TruckGustBody body(k, grid);
  cw::aero::LesCouplingParams coupling = cw::coupling::truck_gust_coupling(k, grid);
  coupling.spinup = 0.0;
  const double dt = coupling.dt;
  cw::BodyKinematics kin{0.0, 0.0, 0.0, 0.0, k.initial.U, 0.0, 0.0};
  Les les(cw::coupling::truck_gust_flow(k, grid), body.body(), Motion{}, cw::wind::CrosswindBand(k.gust), coupling, kin);
  auto advance = [&] {
    les.synchronize(kin.t, kin);
    (void)les.evaluate(kin);
    kin.t += dt;
    kin.X += kin.U * dt;
    kin.r = 0.05;
    kin.psi += kin.r * dt;
  };
  advance();
  const int n = 4;
  Events events;
  for (int m = 0; m < n; ++m) advance();
  expect_device_clean(events.recorded(), n, what);
}

TEST(StepLoop, CoupledTruckStepMovingBodyAllocatesNothingAndCopiesNoScalar) {
  coupled_truck_steps<cw::motion::MovingBody>("coupled truck, moving body");
}

TEST(StepLoop, CoupledTruckStepRotatingFrameAllocatesNothingAndCopiesNoScalar) {
  coupled_truck_steps<cw::motion::RotatingFrame>("coupled truck, rotating frame");
}
