// The LES solver with Scalar = float: the periodic and the Dirichlet-wall Taylor–Green
// vortices converge at second order, every step stays divergence-free to float round-off,
// and the float solution agrees with the double one far below the discretisation error.
//
// Tolerances, from float round-off (ε = 2^-23 ≈ 1.2e-7):
//  - the pressure solve is asked for a relative residual of 1e-5, an order above the
//    attainable ~1e-6 (ConjugateGradient::residual_floor = 8 ε);
//  - the divergence D u = (u_{i+1} − u_i)/h of a velocity of size U holds round-off of a few
//    ε U / h per cell (each u rounded, their difference and the quotient rounded again,
//    three axes), so max |D u| is bounded by 10 × tol × max |D u*| (what the tolerance
//    refers to) plus a floor of 64 ε U/h ≈ 7.6e-6 U/h (the double tests' floor, 1e-13 U/h,
//    scaled the same way would be meaningless in float);
//  - the grids are 16, 32, 64 cells, on which the discretisation errors (≥ 1.6e-5 on the
//    finest) are ≥ 100 × the float floor of the velocity after the run, ε |u| ≈ 1e-7
//    (measured float-double differences 4e-8 to 7e-8), so the orders are those of the
//    scheme, not of round-off: they are asserted at the double tests' bounds;
//  - float against double on the same grid: the difference is round-off accumulated over
//    the steps plus the looser solve (1e-5 vs 1e-10); it must stay below 10 × that floor
//    (1e-6) and ≥ 50 × below the discretisation error of that grid.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include <report.hpp>
#include <test_support.hpp>

#include "taylor_green_setup.hpp"

using namespace crosswind;
namespace tg = crosswind::test::tg;

namespace {

constexpr double eps_f = std::numeric_limits<float>::epsilon();
constexpr double tol_f = 1e-5;
// The float floor of the velocity after a run: ε |u| with |u| ≤ 1 (measured float-double
// differences 4e-8 to 7e-8 on 32², AgreesWithDouble).
constexpr double velocity_floor = 1e-7;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The check after each float step (file comment); records the worst ratio to the bound.
// A periodic vortex's predictor is nearly divergence-free (|D u*| ~ 1e-5 U/h), so its
// relative residual can stall near 1e-5 in float (ConjugateGradient's file comment): there
// the solve may stop unconverged, and only the divergence bound is asserted.
auto float_check(double u_over_h, double& worst, bool require_converged = true) {
  return [u_over_h, &worst, require_converged](const flow::StepStatus& st, int step) {
    if (require_converged) {
      ASSERT_TRUE(st.poisson.converged) << "step " << step << ": residual " << st.poisson.relative_residual;
    }
    ASSERT_LT(st.poisson.iterations, 100) << "step " << step;
    const double bound = 10.0 * tol_f * st.max_divergence_predictor + 64.0 * eps_f * u_over_h;
    worst = std::max(worst, st.max_divergence / bound);
    ASSERT_LE(st.max_divergence, bound) << "step " << step << ": predictor divergence " << st.max_divergence_predictor;
  };
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

} // namespace

TEST(LesFloat, SolverIsFloat) {
  using S = tg::PeriodicSolver<float>;
  static_assert(std::is_same_v<S::fields_type::field_type::value_type, float>);
  static_assert(std::is_same_v<flow::LesSolver<flow::convection::Central2>::scalar_type, double>);
  static_assert(std::is_same_v<S::boundary_type::field_type::value_type, float>);
  S s(tg::periodic_box(16), tg::params(0.01, tol_f));
  EXPECT_EQ(sizeof(*s.fields().p.data()), 4u);
}

// ν = 0.1 to t = 0.5 (the double test's ν = 0.01 leaves an error of 7e-7 on 32², near
// float's floor): the error, ~2νt (h²/12) |u| from the discrete Laplacian, is ~3e-5 on 64²,
// ≥ 100 × the float floor; dt = 0.00625 keeps AB2's error (~(λ dt)² λ t, λ = 2ν) ≪ that and
// inside the viscous stability limit on 64² (8 ν dt / h² ≈ 0.5).
TEST(LesFloat, TaylorGreenPeriodicSpatialConvergence) {
  const auto t0 = std::chrono::steady_clock::now();
  const double nu = 0.1, dt = 0.00625;
  const int steps = 80;
  std::vector<double> err;
  double worst = 0.0;
  for (int n : {16, 32, 64}) {
    const auto s = tg::periodic_run<float>(n, nu, dt, steps, tol_f, float_check(n / tg::two_pi, worst, false));
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    EXPECT_NEAR(s.time(), 0.5, 1e-9);
    err.push_back(tg::taylor_green_errors(s, nu, false).velocity);
  }
  const double o1 = order(err[0], err[1]), o2 = order(err[1], err[2]);
  std::printf("[les-float] periodic TG L2 error: N=16 %.4e, N=32 %.4e, N=64 %.4e; orders %.3f, %.3f; "
              "max |div| / bound %.3f (%.2f s)\n",
              err[0], err[1], err[2], o1, o2, worst, seconds_since(t0));
  crosswind::test::report("les_float_tg_error_64", err[2]);
  crosswind::test::report("les_float_tg_order_16_32", o1);
  crosswind::test::report("les_float_tg_order_32_64", o2);
  crosswind::test::report("les_float_tg_divergence_over_bound", worst);
  EXPECT_GE(err[2], 100.0 * velocity_floor);  // the finest error is far above round-off (file comment)
  EXPECT_GE(o1, 1.9);
  EXPECT_GE(o2, 1.9);
}

TEST(LesFloat, TaylorGreenDirichletWalls) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<tg::Errors> e;
  double worst = 0.0;
  for (int n : {16, 32, 64}) {
    const auto s = tg::wall_run<float>(n, tol_f, float_check(n / 2.0, worst));
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    EXPECT_NEAR(s.time(), 0.5, 1e-12);
    e.push_back(tg::taylor_green_errors(s, 0.01, true));
  }
  const double ou1 = order(e[0].velocity, e[1].velocity), ou2 = order(e[1].velocity, e[2].velocity);
  const double op1 = order(e[0].pressure, e[1].pressure), op2 = order(e[1].pressure, e[2].pressure);
  std::printf("[les-float] TG with Dirichlet walls: velocity %.3e %.3e %.3e orders %.3f %.3f; pressure %.3e %.3e "
              "%.3e orders %.3f %.3f; max |div| / bound %.3f (%.1f s)\n",
              e[0].velocity, e[1].velocity, e[2].velocity, ou1, ou2, e[0].pressure, e[1].pressure, e[2].pressure, op1,
              op2, worst, seconds_since(t0));
  crosswind::test::report("les_float_tg_walls_velocity_order_32_64", ou2);
  crosswind::test::report("les_float_tg_walls_pressure_order_32_64", op2);
  crosswind::test::report("les_float_tg_walls_velocity_error_64", e[2].velocity);
  crosswind::test::report("les_float_tg_walls_pressure_error_64", e[2].pressure);
  EXPECT_GE(e[2].velocity, 100.0 * velocity_floor);
  // The bounds of the double test (test_les_boundaries.cpp): 1.9 between the two finest
  // grids, 1.75 between the coarse ones (the error's boundary layers are still forming).
  EXPECT_GE(ou2, 1.9);
  EXPECT_GE(op2, 1.9);
  EXPECT_GE(ou1, 1.75);
  EXPECT_GE(op1, 1.75);
}

// Float and double on the same grid (N = 32, periodic and walls): the RMS velocity
// difference is round-off plus the looser float solve, far below the discretisation error.
TEST(LesFloat, AgreesWithDouble) {
  double worst = 0.0;
  auto none = [](const flow::StepStatus& st, int step) {
    ASSERT_TRUE(st.poisson.converged) << "step " << step;
  };
  auto difference = [](const auto& a, const auto& b) {
    const auto au = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.fields().u);
    const auto bu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.fields().u);
    const auto av = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.fields().v);
    const auto bv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.fields().v);
    const int g = a.grid().ghosts();
    double s = 0.0, count = 0.0;
    for (int k = g; k < g + a.grid().cells(2); ++k)
      for (int j = g; j < g + a.grid().cells(1); ++j)
        for (int i = g; i < g + a.grid().cells(0); ++i, count += 1) {
          const double du = au(i, j, k) - bu(i, j, k), dv = av(i, j, k) - bv(i, j, k);
          s += du * du + dv * dv;
        }
    return std::sqrt(s / count);
  };
  const int n = 32;
  {
    const auto f = tg::periodic_run<float>(n, 0.1, 0.00625, 80, tol_f, float_check(n / tg::two_pi, worst, false));
    const auto d = tg::periodic_run<double>(n, 0.1, 0.00625, 80, 1e-10, none);
    const double diff = difference(f, d), err = tg::taylor_green_errors(d, 0.1, false).velocity;
    std::printf("[les-float] periodic N=32: |u_float - u_double| %.3e, discretisation error %.3e\n", diff, err);
    crosswind::test::report("les_float_vs_double_periodic", diff);
    EXPECT_LT(diff, 10.0 * velocity_floor);
    EXPECT_LT(50.0 * diff, err);
  }
  {
    const auto f = tg::wall_run<float>(n, tol_f, float_check(n / 2.0, worst));
    const auto d = tg::wall_run<double>(n, 1e-10, none);
    const double diff = difference(f, d), err = tg::taylor_green_errors(d, 0.01, true).velocity;
    std::printf("[les-float] walls N=32: |u_float - u_double| %.3e, discretisation error %.3e\n", diff, err);
    crosswind::test::report("les_float_vs_double_walls", diff);
    EXPECT_LT(diff, 10.0 * velocity_floor);
    EXPECT_LT(50.0 * diff, err);
  }
}

// The solve's stopping rule in float: asked for 1e-9 (below the attainable), it stops at
// the floor and says it did not converge, instead of iterating to max_iterations.
TEST(LesFloat, PoissonStopsAtTheFloatFloor) {
  using S = tg::PeriodicSolver<float>;
  flow::LesParams p = tg::params(0.01, 1e-9);
  p.poisson.max_iterations = 200;
  S s(tg::periodic_box(32), p);
  s.set_velocity([](double x, double y, double z) { return std::sin(x) * std::cos(y) + 0.1 * std::cos(3 * z); },
                 [](double x, double y, double) { return std::cos(2 * x + y); },
                 [](double x, double, double z) { return std::sin(x + z); });
  const auto st = s.step(0.01);
  std::printf("[les-float] solve asked for 1e-9: %d iterations, relative residual %.3e, converged %d\n",
              st.poisson.iterations, st.poisson.relative_residual, st.poisson.converged ? 1 : 0);
  crosswind::test::report("les_float_poisson_floor_iterations", st.poisson.iterations);
  EXPECT_LT(st.poisson.iterations, p.poisson.max_iterations);
  if (st.poisson.relative_residual > 1e-9) {
    EXPECT_FALSE(st.poisson.converged);
    using Cg = poisson::ConjugateGradient<tg::Mem, float>;
    EXPECT_LE(st.poisson.relative_residual, Cg::residual_floor);
  }
}
