// Verification of the first LES time step (AB2 + SMAC, fully periodic box): spatial and
// temporal convergence on the 2-D Taylor–Green vortex (velocity, and velocity and
// pressure on a uniform and a smoothly stretched box) and a multi-mode flow, the
// divergence after every step, the viscous decay rate of the kinetic energy, and the
// kinetic-energy drift of inviscid Central2 with the time step.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/diffusion.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/flow/sgs/wale.hpp>
#include <report.hpp>
#include <test_support.hpp>

#include "taylor_green_setup.hpp"

using namespace crosswind;

namespace {

constexpr double two_pi = 6.283185307179586476925;
using Grid = grid::RectilinearGrid<>;
using Solver = flow::LesSolver<flow::convection::Central2, flow::sgs::NoModel>;
using HostField = Kokkos::View<double***, Kokkos::LayoutLeft, Kokkos::HostSpace>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

flow::LesParams params(double nu, double tol = 1e-10) {
  flow::LesParams p;
  p.nu = nu;
  p.poisson.relative_tolerance = tol;
  return p;
}

void set_taylor_green(Solver& s) {
  s.set_velocity([](double x, double y, double) { return std::sin(x) * std::cos(y); },
                 [](double x, double y, double) { return -std::cos(x) * std::sin(y); },
                 [](double, double, double) { return 0.0; });
}

// Multi-mode 2-D flow from a streamfunction, u = δψ/δy, v = −δψ/δx over one cell: exactly
// divergence-free on the uniform staggered grid.
double psi(double x, double y) {
  return 0.5 * (std::sin(x) * std::sin(y) + 0.5 * std::cos(2 * x + y + 0.3) + 0.3 * std::sin(x - 2 * y + 1.0));
}
void set_multimode(Solver& s, int n) {
  const double h = two_pi / n;
  s.set_velocity([h](double x, double y, double) { return (psi(x, y + h / 2) - psi(x, y - h / 2)) / h; },
                 [h](double x, double y, double) { return -(psi(x + h / 2, y) - psi(x - h / 2, y)) / h; },
                 [](double, double, double) { return 0.0; });
}

struct HostVelocity {
  HostField u, v, w;
};
HostVelocity host_velocity(const Solver& s) {
  return {Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u),
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().v),
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().w)};
}

// RMS over the interior faces (faces 0..n-1 of each axis) of the velocity difference.
double rms_difference(const Grid& grid, const HostVelocity& a, const HostVelocity& b) {
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  double s = 0.0;
  for (int k = g; k < g + nz; ++k)
    for (int j = g; j < g + ny; ++j)
      for (int i = g; i < g + nx; ++i) {
        const double du = a.u(i, j, k) - b.u(i, j, k), dv = a.v(i, j, k) - b.v(i, j, k),
                     dw = a.w(i, j, k) - b.w(i, j, k);
        s += du * du + dv * dv + dw * dw;
      }
  return std::sqrt(s / (static_cast<double>(nx) * ny * nz));
}

// RMS error of u, v against the Taylor–Green solution at time t.
double taylor_green_error(const Solver& s, double nu, double t) {
  const Grid& grid = s.grid();
  const auto h = host_velocity(s);
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  const double decay = std::exp(-2 * nu * t);
  double e = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double xn = grid.axis(0).node(i), xc = grid.axis(0).centre(i), yn = grid.axis(1).node(j),
                     yc = grid.axis(1).centre(j);
        const double du = h.u(i + g, j + g, k + g) - std::sin(xn) * std::cos(yc) * decay;
        const double dv = h.v(i + g, j + g, k + g) + std::cos(xc) * std::sin(yn) * decay;
        const double dw = h.w(i + g, j + g, k + g);
        e += du * du + dv * dv + dw * dw;
      }
  return std::sqrt(e / (static_cast<double>(nx) * ny * nz));
}

// max |div u| after each step must stay below 10 x tolerance x scale, the scale being
// max(max |div u*|, 1e-3 U/h): the predictor divergence (the right-hand side the relative
// tolerance refers to), floored at a fraction of the grid's velocity-gradient scale U/h so
// that round-off (about 1e-16 U/h per term) never fails it.
void check_divergence(const flow::StepStatus& st, double tol, double u_over_h, long step) {
  ASSERT_TRUE(st.poisson.converged) << "step " << step << ": residual " << st.poisson.relative_residual;
  const double scale = std::max(st.max_divergence_predictor, 1e-3 * u_over_h);
  ASSERT_LE(st.max_divergence, 10.0 * tol * scale)
      << "step " << step << ": predictor divergence " << st.max_divergence_predictor;
}

// Runs to t_end with a fixed dt (the last step shortened to land on t_end); checks the
// divergence after every step. Returns the largest ratio max|div u| / max|div u*| seen.
double run(Solver& s, double dt, double t_end, double tol, double u_over_h) {
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int n = 0; n < steps; ++n) {
    const auto st = s.step(dt);
    check_divergence(st, tol, u_over_h, n);
    if (st.max_divergence_predictor > 0) worst = std::max(worst, st.max_divergence / st.max_divergence_predictor);
  }
  return worst;
}

// Four solutions on the same grid, each step sequence half the previous one: the order is
// log2(|u_4h - u_2h| / |u_2h - u_h|), once for the three largest and once for the three
// smallest steps (the spatial error cancels in the differences); both must be 2 ± 0.2.
void expect_second_order_in_time(const Grid& grid, const std::vector<HostVelocity>& sol, const std::string& name) {
  const double d1 = rms_difference(grid, sol[0], sol[1]), d2 = rms_difference(grid, sol[1], sol[2]),
               d3 = rms_difference(grid, sol[2], sol[3]);
  const double o1 = std::log2(d1 / d2), o2 = std::log2(d2 / d3);
  std::printf("[les] %s: successive differences %.4e, %.4e, %.4e; orders %.3f, %.3f\n", name.c_str(), d1, d2, d3, o1,
              o2);
  crosswind::test::report(name + "_order_1", o1);
  crosswind::test::report(name + "_order_2", o2);
  EXPECT_GE(o1, 1.8);
  EXPECT_LE(o1, 2.2);
  EXPECT_GE(o2, 1.8);
  EXPECT_LE(o2, 2.2);
}

// A positive, irregular eddy viscosity in every cell (ghosts by the periodic halo).
grid::Field<double, Grid::memory_space> variable_eddy_viscosity(const Grid& grid) {
  auto nu_t = grid::make_field<grid::Cell>(grid, "test::nu_t");
  auto h = Kokkos::create_mirror_view(nu_t);
  for (int k = 0; k < static_cast<int>(h.extent(2)); ++k)
    for (int j = 0; j < static_cast<int>(h.extent(1)); ++j)
      for (int i = 0; i < static_cast<int>(h.extent(0)); ++i)
        h(i, j, k) = 0.05 * (1.5 + std::sin(0.7 * i + 1.3 * j + 0.4 * k) * std::cos(0.3 * i * j + k));
  Kokkos::deep_copy(nu_t, h);
  grid::LocalHalo<> halo(grid);
  halo.exchange<grid::Cell>(Kokkos::DefaultExecutionSpace(), nu_t);
  return nu_t;
}

} // namespace

// Constant viscosity on a divergence-free field: the viscous term is nu times the
// Laplacian; for Taylor–Green on a uniform grid the discrete Laplacian of sin x cos y is
// -2 (2(1 - cos h)/h²) sin x cos y exactly.
TEST(LesViscousTerm, TaylorGreenIsDiscreteLaplacian) {
  const int n = 16;
  const Grid grid = test::tg::periodic_box(n);
  Solver s(grid, params(0.01));
  set_taylor_green(s);
  auto nu_t = grid::make_field<grid::Cell>(grid, "test::nu_t");
  auto Du = grid::make_field<grid::FaceX>(grid, "test::Du"), Dv = grid::make_field<grid::FaceY>(grid, "test::Dv"),
       Dw = grid::make_field<grid::FaceZ>(grid, "test::Dw");
  const double nu = 0.3;
  flow::viscous_term(Kokkos::DefaultExecutionSpace(), grid, nu, nu_t, s.fields().u, s.fields().v, s.fields().w, Du, Dv,
                     Dw);
  Kokkos::fence();
  auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
  auto hD = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Du);
  auto hDw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Dw);
  const double h = two_pi / n, lambda = 2 * (2 * (1 - std::cos(h)) / (h * h));
  double worst = 0.0, worst_w = 0.0;
  for (int k = 1; k <= 4; ++k)
    for (int j = 1; j <= n; ++j)
      for (int i = 1; i <= n + 1; ++i) {
        worst = std::max(worst, std::abs(hD(i, j, k) + nu * lambda * hu(i, j, k)));
        worst_w = std::max(worst_w, std::abs(hDw(i, j, k)));
      }
  crosswind::test::report("les_viscous_tg_max_error", worst);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_w, 1e-14);
}

// The viscous term with a variable eddy viscosity against the stress divergence written out
// here on the host (issue 24's mutation check: an edge viscosity of twice the four cells'
// mean passed every test, conservation included): for u on its x-face,
//   D_u = Δ_x(2 ν_c ∂_x u) + Δ_y(ν_e (∂_y u + ∂_x v)) + Δ_z(ν_e (∂_z u + ∂_x w)),
// ν_c = ν + ν_t of the cell, ν_e = ν + the mean ν_t of the four cells around the edge
// (diffusion.hpp); likewise for v. Round-off: 1e-12 of the term's largest value.
TEST(LesViscousTerm, VariableViscosityAgainstTheStressFormula) {
  const int n = 16;
  const Grid grid = test::tg::periodic_box(n);
  Solver s(grid, params(0.01));
  set_multimode(s, n);
  const auto nu_t = variable_eddy_viscosity(grid);
  const double nu = 0.01;
  auto Du = grid::make_field<grid::FaceX>(grid, "test::Du"), Dv = grid::make_field<grid::FaceY>(grid, "test::Dv"),
       Dw = grid::make_field<grid::FaceZ>(grid, "test::Dw");
  flow::viscous_term(Kokkos::DefaultExecutionSpace(), grid, nu, nu_t, s.fields().u, s.fields().v, s.fields().w, Du, Dv,
                     Dw);
  Kokkos::fence();
  const auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
  const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().v);
  const auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().w);
  const auto nt = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nu_t);
  const auto du = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Du);
  const auto dv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Dv);
  const double hx = grid.axis(0).width(0), hy = grid.axis(1).width(0), hz = grid.axis(2).width(0);
  // Edge viscosity between the cells (i-1 or i along a) x (j-1 or j along b).
  auto edge = [&](int i, int j, int k, int a, int b) {
    int I[3] = {i, j, k};
    double sum = 0.0;
    for (int m = -1; m <= 0; ++m)
      for (int l = -1; l <= 0; ++l) {
        int J[3] = {I[0], I[1], I[2]};
        J[a] += m;
        J[b] += l;
        sum += nt(J[0], J[1], J[2]);
      }
    return nu + 0.25 * sum;
  };
  const int g = grid.ghosts();
  double worst_u = 0.0, worst_v = 0.0, scale = 0.0;
  for (int k = g; k < g + grid.cells(2); ++k)
    for (int j = g; j < g + grid.cells(1); ++j)
      for (int i = g; i < g + grid.cells(0); ++i) {
        // u on x-face i: stresses at cells i-1, i (xx), xy-edges at y-nodes j, j+1, xz-edges at z-nodes k, k+1.
        auto txx = [&](int c) { return 2 * (nu + nt(c, j, k)) * (u(c + 1, j, k) - u(c, j, k)) / hx; };
        auto txy = [&](int e) { return edge(i, e, k, 0, 1) * ((u(i, e, k) - u(i, e - 1, k)) / hy + (v(i, e, k) - v(i - 1, e, k)) / hx); };
        auto txz = [&](int e) { return edge(i, j, e, 0, 2) * ((u(i, j, e) - u(i, j, e - 1)) / hz + (w(i, j, e) - w(i - 1, j, e)) / hx); };
        const double ref_u = (txx(i) - txx(i - 1)) / hx + (txy(j + 1) - txy(j)) / hy + (txz(k + 1) - txz(k)) / hz;
        // v on y-face j: the same with x and y exchanged.
        auto tyy = [&](int c) { return 2 * (nu + nt(i, c, k)) * (v(i, c + 1, k) - v(i, c, k)) / hy; };
        auto tyx = [&](int e) { return edge(e, j, k, 0, 1) * ((v(e, j, k) - v(e - 1, j, k)) / hx + (u(e, j, k) - u(e, j - 1, k)) / hy); };
        auto tyz = [&](int e) { return edge(i, j, e, 1, 2) * ((v(i, j, e) - v(i, j, e - 1)) / hz + (w(i, j, e) - w(i, j - 1, e)) / hy); };
        const double ref_v = (tyy(j) - tyy(j - 1)) / hy + (tyx(i + 1) - tyx(i)) / hx + (tyz(k + 1) - tyz(k)) / hz;
        worst_u = std::max(worst_u, std::abs(du(i, j, k) - ref_u));
        worst_v = std::max(worst_v, std::abs(dv(i, j, k) - ref_v));
        scale = std::max({scale, std::abs(ref_u), std::abs(ref_v)});
      }
  std::printf("[les] viscous term with variable nu_t against the stress formula: max error u %.3e, v %.3e of %.3e\n",
              worst_u, worst_v, scale);
  crosswind::test::report("les_viscous_variable_nu_t_error", std::max(worst_u, worst_v) / scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LE(worst_u, 1e-12 * scale);
  EXPECT_LE(worst_v, 1e-12 * scale);
}

// With a variable eddy viscosity every stress is computed identically from both sides of
// its face, so the volume integral of each viscous term telescopes to zero (momentum
// conservation) on a periodic box.
TEST(LesViscousTerm, VariableViscosityConservesMomentum) {
  const int n = 16;
  const Grid grid = test::tg::periodic_box(n);
  Solver s(grid, params(0.01));
  set_multimode(s, n);
  const auto nu_t = variable_eddy_viscosity(grid);
  auto Du = grid::make_field<grid::FaceX>(grid, "test::Du"), Dv = grid::make_field<grid::FaceY>(grid, "test::Dv"),
       Dw = grid::make_field<grid::FaceZ>(grid, "test::Dw");
  flow::viscous_term(Kokkos::DefaultExecutionSpace(), grid, 0.01, nu_t, s.fields().u, s.fields().v, s.fields().w, Du,
                     Dv, Dw);
  Kokkos::fence();
  const HostVelocity d{Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Du),
                       Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Dv),
                       Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Dw)};
  double sum[3] = {0, 0, 0}, mag = 0.0;
  for (int k = 1; k <= 4; ++k)
    for (int j = 1; j <= n; ++j)
      for (int i = 1; i <= n; ++i) {
        sum[0] += d.u(i, j, k);
        sum[1] += d.v(i, j, k);
        sum[2] += d.w(i, j, k);
        mag += std::abs(d.u(i, j, k)) + std::abs(d.v(i, j, k));
      }
  crosswind::test::report("les_viscous_momentum_residual", std::abs(sum[0]) + std::abs(sum[1]) + std::abs(sum[2]));
  EXPECT_GT(mag, 1.0);
  for (double v : sum) EXPECT_LT(std::abs(v), 1e-12 * mag);
}

TEST(LesVerification, TaylorGreenSpatialConvergence) {
  const auto t0 = std::chrono::steady_clock::now();
  const double nu = 0.01, t_end = 0.5, dt = 0.025, tol = 1e-10;
  std::vector<double> err;
  for (int n : {16, 32, 64}) {
    const Grid grid = test::tg::periodic_box(n);
    Solver s(grid, params(nu, tol));
    set_taylor_green(s);
    run(s, dt, t_end, tol, 1.0 / (two_pi / n));
    EXPECT_NEAR(s.time(), t_end, 1e-12);
    err.push_back(taylor_green_error(s, nu, s.time()));
  }
  const double o1 = std::log2(err[0] / err[1]), o2 = std::log2(err[1] / err[2]);
  std::printf("[les] Taylor-Green L2 error at t=%.2f: N=16 %.4e, N=32 %.4e, N=64 %.4e; orders %.3f, %.3f (%.2f s)\n",
              t_end, err[0], err[1], err[2], o1, o2, seconds_since(t0));
  crosswind::test::report("les_tg_error_16", err[0]);
  crosswind::test::report("les_tg_error_32", err[1]);
  crosswind::test::report("les_tg_error_64", err[2]);
  crosswind::test::report("les_tg_order_16_32", o1);
  crosswind::test::report("les_tg_order_32_64", o2);
  EXPECT_GE(o1, 1.9);
  EXPECT_GE(o2, 1.9);
}

// The periodic vortex with velocity and pressure errors, on the uniform box and on one
// stretched smoothly along x and y (widths varying by 1.5, taylor_green_setup.hpp), from
// the exact initial pressure, ν = 0.01, to t = 0.5 at dt ∝ h (CFL 0.2 on the smallest
// cell), so time and space errors both scale as h². Periodic: no boundary layers of the
// error, so both pairs of grids must show the order.
namespace {
void taylor_green_periodic_convergence(bool stretched, const char* tag) {
  const double nu = 0.01, t_end = 0.5, tol = 1e-10;
  std::vector<test::tg::Errors> e;
  for (int n : {16, 32, 64}) {
    const Grid grid = test::tg::periodic_box(n, stretched);
    test::tg::PeriodicSolver<double> s(grid, params(nu, tol));
    test::tg::set_taylor_green(s);
    s.set_pressure([](double x, double y, double) { return 0.25 * (std::cos(2 * x) + std::cos(2 * y)); });
    double h_min = 1e30;
    for (int i = 0; i < n; ++i) h_min = std::min(h_min, grid.axis(0).width(i));
    const int steps = static_cast<int>(std::ceil(t_end / (0.2 * h_min)));
    for (int m = 0; m < steps; ++m) {
      check_divergence(s.step(t_end / steps), tol, 1.0 / h_min, m);
      ASSERT_FALSE(::testing::Test::HasFatalFailure());
    }
    EXPECT_NEAR(s.time(), t_end, 1e-12);
    e.push_back(test::tg::taylor_green_errors(s, nu, false));
  }
  const double ou1 = std::log2(e[0].velocity / e[1].velocity), ou2 = std::log2(e[1].velocity / e[2].velocity);
  const double op1 = std::log2(e[0].pressure / e[1].pressure), op2 = std::log2(e[1].pressure / e[2].pressure);
  std::printf("[les] periodic TG (%s): velocity %.3e %.3e %.3e orders %.3f %.3f; pressure %.3e %.3e %.3e orders %.3f %.3f\n",
              tag, e[0].velocity, e[1].velocity, e[2].velocity, ou1, ou2, e[0].pressure, e[1].pressure, e[2].pressure,
              op1, op2);
  const std::string prefix = std::string("les_tg_periodic_") + tag;
  crosswind::test::report(prefix + "_velocity_order_16_32", ou1);
  crosswind::test::report(prefix + "_velocity_order_32_64", ou2);
  crosswind::test::report(prefix + "_pressure_order_16_32", op1);
  crosswind::test::report(prefix + "_pressure_order_32_64", op2);
  EXPECT_GE(ou1, 1.9);
  EXPECT_GE(ou2, 1.9);
  EXPECT_GE(op1, 1.9);
  EXPECT_GE(op2, 1.9);
}
} // namespace

TEST(LesVerification, TaylorGreenPeriodicVelocityAndPressureUniform) { taylor_green_periodic_convergence(false, "uniform"); }
TEST(LesVerification, TaylorGreenPeriodicVelocityAndPressureStretched) {
  taylor_green_periodic_convergence(true, "stretched");
}

// AB2 (forward-Euler start, whose O(dt²) local error is global O(dt²) too): with the
// solutions u_dt at dt = 0.04, 0.02, 0.01, 0.005 on the same grid (spatial error cancels),
// the order is log2(|u_4h - u_2h| / |u_2h - u_h|), once for the three largest and once
// for the three smallest steps (no separate reference run needed).
TEST(LesVerification, TemporalOrderAB2) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 32;
  const double nu = 0.01, t_end = 0.2, tol = 1e-12, u_over_h = 1.5 / (two_pi / n);
  const Grid grid = test::tg::periodic_box(n);
  auto solve = [&](double dt) {
    Solver s(grid, params(nu, tol));
    set_multimode(s, n);
    run(s, dt, t_end, tol, u_over_h);
    EXPECT_NEAR(s.time(), t_end, 1e-12);
    return host_velocity(s);
  };
  std::vector<HostVelocity> sol;
  for (double dt : {0.04, 0.02, 0.01, 0.005}) sol.push_back(solve(dt));
  expect_second_order_in_time(grid, sol, "les_ab2");
  std::printf("[les] AB2 on dt = 0.04, 0.02, 0.01, 0.005 (%.2f s)\n", seconds_since(t0));
}

// Variable-step AB2: R^{n+1} weights 1 + r and r with r = dt_n / (2 dt_{n-1}). The steps
// alternate h and 1.5 h (a ratio of 1.5 both ways, as a CFL-adaptive step never changes
// that fast), from h = 0.04 to 0.005 over the same t = 0.2; every step of the sequence is
// halved together, so the ratios stay the same and the scheme's global error is O(h²).
// With the weights of a fixed step (r = 1/2) the error on such a sequence is O(h): the
// order would read about 1. Bounds as for the fixed step, 1.8-2.2.
TEST(LesVerification, TemporalOrderAB2OnVariableSteps) {
  const int n = 32;
  const double nu = 0.01, t_end = 0.2, tol = 1e-12, u_over_h = 1.5 / (two_pi / n);
  const Grid grid = test::tg::periodic_box(n);
  auto solve = [&](int pairs) {
    Solver s(grid, params(nu, tol));
    set_multimode(s, n);
    const double h = t_end / (2.5 * pairs);
    for (int k = 0; k < 2 * pairs; ++k) {
      const auto st = s.step(k % 2 == 0 ? h : 1.5 * h);
      check_divergence(st, tol, u_over_h, k);
    }
    EXPECT_NEAR(s.time(), t_end, 1e-12);
    return host_velocity(s);
  };
  std::vector<HostVelocity> sol;
  for (int pairs : {2, 4, 8, 16}) sol.push_back(solve(pairs));
  expect_second_order_in_time(grid, sol, "les_ab2_variable");
}

// Kinetic energy of Taylor–Green decays as exp(-4 nu t); the measured rate
// -ln(E/E0)/t must match 4 nu within 0.5 %.
TEST(LesVerification, TaylorGreenEnergyDecay) {
  const int n = 32;
  const double nu = 0.01, t_end = 1.0, dt = 0.02, tol = 1e-10;
  const Grid grid = test::tg::periodic_box(n);
  Solver s(grid, params(nu, tol));
  set_taylor_green(s);
  const double e0 = s.kinetic_energy();
  run(s, dt, t_end, tol, 1.0 / (two_pi / n));
  const double e1 = s.kinetic_energy();
  const double rate = -std::log(e1 / e0) / s.time(), exact = 4 * nu;
  const double ratio_err = std::abs(e1 / e0 - std::exp(-exact * s.time())) / std::exp(-exact * s.time());
  std::printf("[les] TG energy decay rate %.6e vs 4 nu = %.6e (relative %.3e); E/E0 error %.3e\n", rate, exact,
              rate / exact - 1, ratio_err);
  crosswind::test::report("les_tg_decay_rate_relative_error", rate / exact - 1);
  EXPECT_LT(std::abs(rate / exact - 1), 5e-3);
  EXPECT_LT(ratio_err, 5e-3);
}

// nu = 0, Central2 on a uniform grid: the semi-discrete energy is conserved (skew-symmetric
// convection, orthogonal projection). AB2 on an oscillatory mode has |G|² = 1 + O((w dt)⁴)
// per step, O(dt³) over a fixed time; the forward-Euler start step adds (w dt)² once, so
// the drift is O(dt²) asymptotically (between 2 and 3 pre-asymptotically).
TEST(LesVerification, InviscidEnergyDriftShrinksWithDt) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 32;
  const double t_end = 0.4, tol = 1e-12, u_over_h = 1.5 / (two_pi / n);
  const Grid grid = test::tg::periodic_box(n);
  std::vector<double> drift;
  for (double dt : {0.04, 0.02, 0.01}) {
    Solver s(grid, params(0.0, tol));
    set_multimode(s, n);
    const double e0 = s.kinetic_energy();
    run(s, dt, t_end, tol, u_over_h);
    drift.push_back(std::abs(s.kinetic_energy() - e0) / e0);
  }
  const double o1 = std::log2(drift[0] / drift[1]), o2 = std::log2(drift[1] / drift[2]);
  std::printf("[les] inviscid relative energy drift over t=0.4: dt=0.04 %.4e, 0.02 %.4e, 0.01 %.4e; rates %.3f, %.3f "
              "(%.2f s)\n",
              drift[0], drift[1], drift[2], o1, o2, seconds_since(t0));
  crosswind::test::report("les_inviscid_drift_rate_1", o1);
  crosswind::test::report("les_inviscid_drift_rate_2", o2);
  EXPECT_GE(o1, 1.8);
  EXPECT_GE(o2, 1.8);
}

// The SGS hook: with WALE the eddy viscosity is positive and finite, and the step still
// projects to a divergence-free field; the CFL helper accounts for nu + max nu_t.
TEST(LesSolverSmoke, WaleStepsStayDivergenceFree) {
  const int n = 16;
  const Grid grid = test::tg::periodic_box(n);
  flow::LesSolver<flow::convection::Central2, flow::sgs::Wale> s(grid, params(1e-3));
  const double h = two_pi / n;
  s.set_velocity([h](double x, double y, double) { return (psi(x, y + h / 2) - psi(x, y - h / 2)) / h; },
                 [h](double x, double y, double) { return -(psi(x + h / 2, y) - psi(x - h / 2, y)) / h; },
                 [](double, double, double) { return 0.0; });
  const double dt = s.max_stable_dt(0.3);
  EXPECT_GT(dt, 0.0);
  EXPECT_LT(dt, 0.3 * h);
  for (int k = 0; k < 5; ++k) {
    const auto st = s.step(dt);
    check_divergence(st, 1e-10, 1.5 / h, k);
  }
  auto nu_t = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().nu_t);
  double mx = 0.0;
  for (int k = 1; k <= 4; ++k)
    for (int j = 1; j <= n; ++j)
      for (int i = 1; i <= n; ++i) {
        EXPECT_TRUE(std::isfinite(nu_t(i, j, k)) && nu_t(i, j, k) >= 0.0);
        mx = std::max(mx, nu_t(i, j, k));
      }
  crosswind::test::report("les_wale_max_nu_t", mx);
  EXPECT_GT(mx, 0.0);
  EXPECT_NEAR(s.time(), 5 * dt, 1e-12);
}
