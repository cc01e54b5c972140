// Frame checks of the immersed boundary in a fully periodic box, where they are exact for
// the continuous equations: a body moving at constant speed through fluid at rest feels
// the force of the fixed body in the oncoming uniform flow (Galilean invariance), and a
// yawed body in a flow yawed with it feels the force turned by the yaw and the same yaw
// moment (frame consistency).
//
// The box is periodic on every axis (quasi-2-D: 2 cells along z), so the uniform flow
// needs no inflow condition and the transformation between the two set-ups is exact; the
// comparison window ends before the wake reaches the
// periodic images (8 x 8 body lengths, 24 cells per length). Re = U L / ν = 40.
#include <cmath>
#include <functional>

#include "ibm_flows.hpp"

#include <crosswind/body/box.hpp>
#include <crosswind/body/cylinder.hpp>

namespace {
using namespace crosswind;
using namespace crosswind::test::ibm_flows;

struct PeriodicRun {
  double cells_per_length = 24, half_box = 4, reynolds = 40, t_end = 3.0;
  double u0 = 0, v0 = 0;  // initial uniform flow
  ibm::Vec3 region_lo{}, region_hi{};
};

template <class Body>
std::vector<LoadSample> run_periodic(const Body& body, const PeriodicRun& r,
                                     const std::function<ibm::RigidMotion(double)>& motion_at) {
  const double L = r.half_box;
  const int n = static_cast<int>(2 * L * r.cells_per_length);
  const Grid grid({grid::Axis::uniform(-L, L, n), grid::Axis::uniform(-L, L, n), grid::Axis::uniform(-1, 1, 2)}, 1,
                  {true, true, true});
  flow::LesParams params;
  params.nu = 1.0 / r.reynolds;
  params.poisson.relative_tolerance = 1e-8;
  Solver solver(grid, flow::BoxBoundary::for_grid(grid), params);
  const double u0 = r.u0, v0 = r.v0;
  solver.set_velocity([u0](double, double, double) { return u0; }, [v0](double, double, double) { return v0; },
                      [](double, double, double) { return 0.0; });
  ibm::ForcingParams fp;
  fp.region_lo = r.region_lo;
  fp.region_hi = r.region_hi;
  ibm::DirectForcing<Body> forcing(grid, body, motion_at(0.0), fp);
  std::vector<LoadSample> out;
  const Kokkos::DefaultExecutionSpace exec;
  const double dt = 0.3 / (r.cells_per_length * 1.5);  // fixed: CFL 0.3 at 1.5 U
  while (solver.time() < r.t_end - 1e-12) {
    forcing.set_motion(motion_at(solver.time() + dt));
    const auto st = solver.step(exec, dt, forcing);
    EXPECT_TRUE(st.poisson.converged);
    const auto& l = forcing.loads();
    out.push_back({l.time, l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z});
  }
  return out;
}

// The Galilean tolerance, 2 %: the issue's. The moving body crosses the grid, so its
// discrete shape changes from step to step (the fixed one's does not); averaged over the
// window that changes the force by far less than the interface interpolation's own error.
TEST(IbmFrames, GalileanInvarianceOfAMovingCylinder) {
  const body::Cylinder cyl({0, 0, 0}, {0, 0, 1}, 0.5, 10.0);
  PeriodicRun fixed;
  fixed.u0 = 1.0;
  const auto hf = run_periodic(cyl, fixed, [](double) { return ibm::RigidMotion{}; });
  PeriodicRun moving = fixed;
  moving.u0 = 0.0;
  moving.region_lo = {-3.6, -0.8, -1.0};
  moving.region_hi = {0.8, 0.8, 1.0};
  const auto hm = run_periodic(cyl, moving, [](double t) {
    ibm::RigidMotion m;
    m.placement.translation = {-t, 0.0, 0.0};  // from x = 0 towards −x at 1 m/s
    m.velocity = {-1.0, 0.0, 0.0};
    return m;
  });
  const double f_fixed = mean(hf, 0.5, fixed.t_end, &LoadSample::fx);
  const double f_moving = mean(hm, 0.5, fixed.t_end, &LoadSample::fx);
  std::printf("[ibm] Galilean: mean drag over t in [0.5, %.1f]: fixed %.5f, moving %.5f (ratio %.4f)\n", fixed.t_end,
              f_fixed, f_moving, f_moving / f_fixed);
  crosswind::test::report("ibm_galilean_force_ratio", f_moving / f_fixed);
  EXPECT_GT(f_fixed, 0.0);
  EXPECT_NEAR(f_moving / f_fixed, 1.0, 0.02);
  EXPECT_NEAR(mean(hm, 0.5, fixed.t_end, &LoadSample::fy), 0.0, 0.02 * f_fixed);
}

// A 1 x 0.5 box with rounded edges (radius 0.1, so that the discrete shape changes smoothly
// with the yaw) in a flow at 20° to its axis, and the same box yawed by 30° in a flow at 50°.
// Tolerance 5 % of |F|: the two discrete shapes differ by up to half a cell along the
// surface (h = L/24), which moves the force by a few per cent at this resolution.
TEST(IbmFrames, YawedBoxLoadsRotateWithIt) {
  const body::RoundedBox box({0, 0, 0}, {0.5, 0.25, 10.0}, 0.1);
  const double alpha = 20.0 * M_PI / 180.0, beta = 30.0 * M_PI / 180.0;
  auto run = [&](double yaw) {
    PeriodicRun r;
    r.u0 = std::cos(alpha + yaw);
    r.v0 = std::sin(alpha + yaw);
    return run_periodic(box, r, [yaw](double) {
      ibm::RigidMotion m;
      m.placement.yaw = yaw;
      return m;
    });
  };
  const auto h0 = run(0.0), hb = run(beta);
  const double t0 = 0.5, t1 = 3.0;
  const double fx0 = mean(h0, t0, t1, &LoadSample::fx), fy0 = mean(h0, t0, t1, &LoadSample::fy);
  const double fxb = mean(hb, t0, t1, &LoadSample::fx), fyb = mean(hb, t0, t1, &LoadSample::fy);
  const double mz0 = mean(h0, t0, t1, &LoadSample::mz), mzb = mean(hb, t0, t1, &LoadSample::mz);
  // F_b turned back by −β, in the body's frame:
  const double fx_body = std::cos(beta) * fxb + std::sin(beta) * fyb, fy_body = -std::sin(beta) * fxb + std::cos(beta) * fyb;
  const double f0 = std::hypot(fx0, fy0);
  std::printf("[ibm] yawed box: F(0) = (%.5f, %.5f), F(30°) in body axes = (%.5f, %.5f); Mz %.5f vs %.5f\n", fx0, fy0,
              fx_body, fy_body, mz0, mzb);
  crosswind::test::report("ibm_yaw_force_difference", std::hypot(fx_body - fx0, fy_body - fy0) / f0);
  crosswind::test::report("ibm_yaw_moment_ratio", mzb / mz0);
  EXPECT_GT(std::abs(fy0), 0.1 * f0) << "the 20° flow should give a side force";
  EXPECT_LT(std::hypot(fx_body - fx0, fy_body - fy0), 0.05 * f0);
  EXPECT_NEAR(mzb, mz0, 0.05 * std::abs(mz0) + 0.02 * f0 * 0.5);
}
} // namespace
