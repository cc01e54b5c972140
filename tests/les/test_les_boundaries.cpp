// Verification of the LES step on boxes with walls, inflow and outflow: the Taylor–Green
// vortex with Dirichlet faces from the exact solution (uniform and stretched grids,
// velocity and pressure), Couette flow between a moving and a resting wall, and a uniform
// stream with a disturbance leaving through a convective outflow. After every step the
// divergence is checked in every cell, boundary cells included.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/flow/taylor_green.hpp>
#include <report.hpp>

#include "taylor_green_setup.hpp"
#include <test_support.hpp>

using namespace crosswind;

namespace {

using Grid = grid::RectilinearGrid<>;
using HostField = Kokkos::View<double***, Kokkos::LayoutLeft, Kokkos::HostSpace>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The exact decaying vortex as the velocity of every Dirichlet face.
using TaylorGreenInflow = flow::TaylorGreen;
using TgSolver = flow::LesSolver<flow::convection::Central2, flow::sgs::NoModel, TaylorGreenInflow>;

flow::LesParams params(double nu, double tol) {
  flow::LesParams p;
  p.nu = nu;
  p.poisson.relative_tolerance = tol;
  return p;
}

// max |div u| after each step below 10 × tolerance × max(|div u*|, 1e-3 U/h) (the scale the
// relative tolerance refers to, floored so that round-off cannot fail it).
void check_divergence(const flow::StepStatus& st, double tol, double u_over_h, long step) {
  ASSERT_TRUE(st.poisson.converged) << "step " << step << ": residual " << st.poisson.relative_residual;
  const double scale = std::max(st.max_divergence_predictor, 1e-3 * u_over_h);
  ASSERT_LE(st.max_divergence, 10.0 * tol * scale) << "step " << step;
}

// RMS errors of u, v and of the mean-free p against the exact vortex (taylor_green_setup.hpp).
using TgErrors = test::tg::Errors;
TgErrors taylor_green_errors(const TgSolver& s, double nu) { return test::tg::taylor_green_errors(s, nu, true); }

// The box [0.4, 0.4 + 2] × [−0.3, −0.3 + 2] (the boundary fluxes of the vortex do not vanish
// on its faces) × 2 periodic cells along z; Dirichlet faces from the exact solution; dt ∝ h
// (CFL 0.2 on the finest cell), so time and space errors both scale as h².
TgErrors taylor_green_walls(int n, bool stretched, double nu, double tol) {
  const double length = 2.0;
  const Grid grid({test::tg::axis(0.4, length, n, stretched), test::tg::axis(-0.3, length, n, stretched),
                   grid::Axis::uniform(0.0, 2 * length / n, 2)},
                  1, {false, false, true});
  flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::dirichlet);
  TgSolver s(grid, box, params(nu, tol), {}, {}, TaylorGreenInflow{nu});
  s.set_velocity([](double x, double y, double) { return std::sin(x) * std::cos(y); },
                 [](double x, double y, double) { return -std::cos(x) * std::sin(y); },
                 [](double, double, double) { return 0.0; });
  s.set_pressure([](double x, double y, double) { return 0.25 * (std::cos(2 * x) + std::cos(2 * y)); });
  double h_min = 1e30;
  for (int i = 0; i < n; ++i) h_min = std::min(h_min, grid.axis(0).width(i));
  const double t_end = 0.5;
  const int steps = static_cast<int>(std::ceil(t_end / (0.2 * h_min)));
  const double dt = t_end / steps;
  for (int m = 0; m < steps; ++m) {
    const auto st = s.step(dt);
    check_divergence(st, tol, 1.0 / h_min, m);
    if (::testing::Test::HasFatalFailure()) return {0, 0};
  }
  EXPECT_NEAR(s.time(), t_end, 1e-12);
  return taylor_green_errors(s, nu);
}

void taylor_green_convergence(bool stretched, const char* tag) {
  const auto t0 = std::chrono::steady_clock::now();
  const double nu = 0.01, tol = 1e-10;
  std::vector<TgErrors> e;
  for (int n : {16, 32, 64}) {
    e.push_back(taylor_green_walls(n, stretched, nu, tol));
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
  }
  const double ou1 = std::log2(e[0].velocity / e[1].velocity), ou2 = std::log2(e[1].velocity / e[2].velocity);
  const double op1 = std::log2(e[0].pressure / e[1].pressure), op2 = std::log2(e[1].pressure / e[2].pressure);
  std::printf("[les] TG with Dirichlet walls (%s): velocity %.3e %.3e %.3e orders %.3f %.3f; pressure %.3e %.3e %.3e "
              "orders %.3f %.3f (%.1f s)\n",
              tag, e[0].velocity, e[1].velocity, e[2].velocity, ou1, ou2, e[0].pressure, e[1].pressure, e[2].pressure,
              op1, op2, seconds_since(t0));
  const std::string prefix = std::string("les_tg_walls_") + tag;
  crosswind::test::report(prefix + "_velocity_order_16_32", ou1);
  crosswind::test::report(prefix + "_pressure_order_16_32", op1);
  crosswind::test::report(prefix + "_velocity_order_32_64", ou2);
  crosswind::test::report(prefix + "_pressure_order_32_64", op2);
  crosswind::test::report(prefix + "_velocity_error_64", e[2].velocity);
  crosswind::test::report(prefix + "_pressure_error_64", e[2].pressure);
  // The order is asserted between the two finest grids (the asymptotic range); between 16
  // and 32 cells the boundary layers of the error are still forming (measured 1.82 and
  // 1.84 for the velocity), so that pair only has to show clear second-order behaviour.
  EXPECT_GE(ou2, 1.9);
  EXPECT_GE(op2, 1.9);
  EXPECT_GE(ou1, 1.75);
  EXPECT_GE(op1, 1.75);
}

} // namespace

TEST(LesBoundaryVerification, TaylorGreenDirichletUniform) { taylor_green_convergence(false, "uniform"); }
TEST(LesBoundaryVerification, TaylorGreenDirichletStretched) { taylor_green_convergence(true, "stretched"); }

namespace {

using PlainSolver = flow::LesSolver<flow::convection::Central2>;

// Largest |q - exact| over the interior points of a face field, exact(x, y) at its points.
template <class Location, class F>
double max_error(const PlainSolver& s, const grid::Field<double, Grid::memory_space>& q, const F& exact) {
  const Grid& grid = s.grid();
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q);
  const int g = grid.ghosts();
  int n[3];
  for (int d = 0; d < 3; ++d) n[d] = grid::points_along<Location>(d, grid.cells(d));
  auto coord = [&](int d, int i) {
    return Location::normal == d ? grid.axis(d).node(i) : grid.axis(d).centre(i);
  };
  double e = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        e = std::max(e, std::abs(h(i + g, j + g, k + g) - exact(coord(0, i), coord(1, j), coord(2, k))));
  return e;
}

} // namespace

// Couette flow between a resting wall (y = 0) and one moving at U (y = H), periodic along x
// and z, on a stretched y axis: the linear profile is a steady solution of the discrete
// equations (the mirror ghosts represent a linear profile exactly, and the viscous and
// convective terms of a parallel linear flow vanish), so it must stay to round-off.
TEST(LesBoundaryVerification, CouetteProfileIsSteady) {
  const double U = 2.0, H = 1.0, nu = 0.05;
  const Grid grid({grid::Axis::uniform(0, 1, 8), test::tg::axis(0.0, H, 16, true), grid::Axis::uniform(0, 0.5, 4)}, 1,
                  {true, false, true});
  flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::no_slip);
  box.face(1, 1).wall_velocity = {U, 0.0, 0.0};
  PlainSolver s(grid, box, params(nu, 1e-12));
  s.set_velocity([&](double, double y, double) { return U * y / H; }, [](double, double, double) { return 0.0; },
                 [](double, double, double) { return 0.0; });
  const double dt = s.max_stable_dt(0.4);
  for (int m = 0; m < 50; ++m) {
    const auto st = s.step(dt);
    check_divergence(st, 1e-12, U / 0.03, m);
  }
  const double eu = max_error<grid::FaceX>(s, s.fields().u, [&](double, double y, double) { return U * y / H; });
  const double ev = max_error<grid::FaceY>(s, s.fields().v, [](double, double, double) { return 0.0; });
  crosswind::test::report("les_couette_max_error", std::max(eu, ev));
  EXPECT_LT(eu, 1e-12 * U);
  EXPECT_LT(ev, 1e-12 * U);
}

// A uniform stream U along x from a Dirichlet inlet to a convective outflow, free-slip
// side faces: the stream itself is steady to round-off (inflow = outflow exactly), and a
// vortex (Gaussian streamfunction, radius 0.1 L) added to it leaves through the outflow:
// after the stream has crossed the box twice, the disturbance's kinetic energy is below
// 1 % of its initial value (a reflecting outlet would keep a standing disturbance), and
// the mass balance holds at every step.
TEST(LesBoundaryVerification, VortexLeavesThroughConvectiveOutflow) {
  const double U = 1.0, L = 1.0, nu = 1e-3, r0 = 0.1;
  const int n = 32;
  const Grid grid({grid::Axis::uniform(0, L, n), grid::Axis::uniform(0, L, n), grid::Axis::uniform(0, 2 * L / n, 2)}, 1,
                  {false, false, true});
  flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::free_slip);
  box.face(0, 0).kind = flow::FaceKind::dirichlet;
  box.face(0, 1).kind = flow::FaceKind::outflow;
  PlainSolver s(grid, box, params(nu, 1e-10), {}, {}, flow::UniformInflow::everywhere({U, 0.0, 0.0}));
  const double h = L / n;
  // ψ = a exp(−r²/r0²) around (0.4, 0.5); u = U + δψ/δy, v = −δψ/δx over one cell (divergence-free)
  auto psi = [&](double x, double y) {
    const double dx = x - 0.4, dy = y - 0.5;
    return 0.02 * std::exp(-(dx * dx + dy * dy) / (r0 * r0));
  };
  auto set = [&](double a) {
    s.set_velocity([&, a](double x, double y, double) { return U + a * (psi(x, y + h / 2) - psi(x, y - h / 2)) / h; },
                   [&, a](double x, double y, double) { return -a * (psi(x + h / 2, y) - psi(x - h / 2, y)) / h; },
                   [](double, double, double) { return 0.0; });
  };
  // The plain stream first.
  set(0.0);
  for (int m = 0; m < 10; ++m) {
    const auto st = s.step(0.4 * h / U);
    check_divergence(st, 1e-10, U / h, m);
  }
  const double e_stream = max_error<grid::FaceX>(s, s.fields().u, [&](double, double, double) { return U; });
  EXPECT_LT(e_stream, 1e-12);
  // Then with the vortex.
  set(1.0);
  const double e_uniform = 0.5 * U * U * L * L * 2 * L / n;
  const double e0 = s.kinetic_energy() - e_uniform;
  ASSERT_GT(e0, 0.0);
  const double dt = 0.4 * h / (1.5 * U);
  const int steps = static_cast<int>(std::ceil(2 * L / U / dt));
  double worst_balance = 0.0;
  for (int m = 0; m < steps; ++m) {
    const auto st = s.step(dt);
    check_divergence(st, 1e-10, U / h, m);
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    worst_balance = std::max(worst_balance, std::abs(s.boundary().net_outflow(Kokkos::DefaultExecutionSpace(),
                                                                             s.fields().u, s.fields().v, s.fields().w)));
  }
  // Disturbance energy: ½ Σ (u − U)² + v² over the staggered volumes (interior faces).
  const auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
  const auto hv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().v);
  double e1 = 0.0;
  for (int j = 1; j <= n; ++j)
    for (int i = 1; i <= n; ++i) {
      const double du = hu(i, j, 1) - U, dv = hv(i, j, 1);
      e1 += 0.5 * (du * du + dv * dv) * h * h * (2 * L / n);
    }
  std::printf("[les] vortex through the outflow: disturbance energy %.3e -> %.3e (ratio %.2e), worst |net flux| %.1e\n",
              e0, e1, e1 / e0, worst_balance);
  crosswind::test::report("les_outflow_energy_ratio", e1 / e0);
  EXPECT_LT(e1 / e0, 0.01);
  EXPECT_LT(worst_balance, 1e-12);
}

// The solver needs 2g cells along every axis (the halo of the face fields and the mirrored
// wall ghosts read that many interior points), although a grid itself may be thinner.
TEST(LesBoundaryVerification, RejectsAxesThinnerThanTwiceTheGhosts) {
  const Grid grid({grid::Axis::uniform(0, 1, 8), grid::Axis::uniform(0, 1, 8), grid::Axis::uniform(0, 1, 1)}, 1,
                  {false, false, true});
  const auto msg = test::error_of([&] { PlainSolver s(grid, flow::BoxBoundary::for_grid(grid), params(0.1, 1e-8)); });
  EXPECT_TRUE(test::contains(msg, "the z axis has 1 cells, fewer than twice the 1 ghost layers")) << msg;
}
