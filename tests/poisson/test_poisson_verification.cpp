// Verification of the pressure Poisson solve: second-order convergence to manufactured
// solutions (periodic and Neumann/Dirichlet boxes, uniform and stretched grids), the
// residual reduction of one V-cycle, mesh-independent PCG iteration counts, and a
// divergence-free velocity after the projection.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "poisson_fixtures.hpp"

using namespace crosswind;
using namespace crosswind::test::poisson;
using poisson::BoundaryKind;
using poisson::PoissonBoundary;

namespace {

constexpr double pi = 3.14159265358979323846;

grid::Axis unit_axis(int n, bool stretched) {
  return stretched ? grid::Axis::clustered(0, 1, n, 0.4, 0.6, 3, 0.1) : grid::Axis::uniform(0, 1, n);
}

// RMS error of the PCG solution of L phi = (Laplacian of exact) at the centres.
double solve_error(int n, bool stretched, const PoissonBoundary& b, const std::array<bool, 3>& periodic,
                   const Fn& exact, const Fn& laplacian) {
  const Grid grid({unit_axis(n, stretched), unit_axis(n, stretched), unit_axis(n, stretched)}, 1, periodic);
  poisson::SolverParams params;
  params.relative_tolerance = 1e-11;
  const poisson::ConjugateGradient<> cg(grid, b, params);
  const auto rhs = sample(grid, laplacian), phi = sample(grid, [](double, double, double) { return 0.0; });
  const auto status = cg.solve(rhs, phi);
  EXPECT_TRUE(status.converged) << "n = " << n << ", residual " << status.relative_residual;
  return rms_difference(grid, phi, sample(grid, exact), b.singular());
}

void check_order(const char* name, bool stretched, const PoissonBoundary& b, const std::array<bool, 3>& periodic,
                 const Fn& exact, const Fn& laplacian) {
  const auto start = std::chrono::steady_clock::now();
  const double e16 = solve_error(16, stretched, b, periodic, exact, laplacian);
  const double e32 = solve_error(32, stretched, b, periodic, exact, laplacian);
  const double order = std::log2(e16 / e32);
  std::printf("[poisson] %s: rms error 16^3 %.3e, 32^3 %.3e, observed order %.3f (%.2f s)\n", name, e16, e32, order,
              seconds_since(start));
  EXPECT_GE(order, 1.9) << name;
}

// phi = sin(2 pi x) cos(2 pi y) sin(2 pi z) on the periodic unit cube.
const Fn periodic_exact = [](double x, double y, double z) {
  return std::sin(2 * pi * x) * std::cos(2 * pi * y) * std::sin(2 * pi * z);
};
const Fn periodic_laplacian = [](double x, double y, double z) { return -12 * pi * pi * periodic_exact(x, y, z); };

// phi = cos(pi x) sin(pi y) cos(pi z / 2): Neumann on both x faces and z = 0, Dirichlet on
// both y faces and z = 1.
PoissonBoundary box_boundary() {
  PoissonBoundary b;
  b.lo = {BoundaryKind::neumann, BoundaryKind::dirichlet, BoundaryKind::neumann};
  b.hi = {BoundaryKind::neumann, BoundaryKind::dirichlet, BoundaryKind::dirichlet};
  return b;
}
const Fn box_exact = [](double x, double y, double z) {
  return std::cos(pi * x) * std::sin(pi * y) * std::cos(0.5 * pi * z);
};
const Fn box_laplacian = [](double x, double y, double z) { return -2.25 * pi * pi * box_exact(x, y, z); };

// Stationary iteration phi += V(f - L phi) from phi = 0 on a noise rhs; returns the
// residual-norm ratio of each cycle.
std::vector<double> vcycle_ratios(const Grid& grid, const PoissonBoundary& b, int cycles,
                                  const poisson::MultigridParams& params = {}) {
  const poisson::PoissonOperator<> op(grid, b);
  const poisson::MultigridPreconditioner<> mg(grid, b, params);
  const Kokkos::DefaultExecutionSpace exec;
  const auto f = sample(grid, noise), phi = sample(grid, [](double, double, double) { return 0.0; });
  const auto r = sample(grid, noise), z = sample(grid, noise);
  if (b.singular()) op.remove_mean(exec, f);
  std::vector<double> ratios;
  op.residual(exec, f, phi, r);
  double previous = op.norm(exec, r);
  for (int c = 0; c < cycles; ++c) {
    mg.apply(exec, r, z);
    if (b.singular()) op.remove_mean(exec, z);
    Kokkos::parallel_for(
        "crosswind::test::poisson::stationary_update", op.interior(exec),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { phi(i, j, k) += z(i, j, k); });
    op.residual(exec, f, phi, r);
    const double now = op.norm(exec, r);
    ratios.push_back(now / previous);
    previous = now;
  }
  return ratios;
}

void report_ratios(const char* name, const std::vector<double>& ratios, double seconds, double limit) {
  std::printf("[poisson] %s: residual ratio per V-cycle", name);
  for (const double q : ratios) std::printf(" %.3f", q);
  std::printf(" (%.2f s)\n", seconds);
  for (std::size_t c = 0; c < ratios.size(); ++c) EXPECT_LE(ratios[c], limit) << name << ", cycle " << c + 1;
}

// Truck-like domain [m]: x along the road, y across, z up; cells clustered around the truck
// (x in [20, 32], y in [13, 17], z in [0, 4]) by a factor 8.
Grid truck_grid(int nx, int ny, int nz) {
  return Grid({grid::Axis::clustered(0, 60, nx, 20, 32, 8, 10.0), grid::Axis::clustered(0, 30, ny, 13, 17, 8, 5.0),
               grid::Axis::clustered(0, 15, nz, -1, 4, 8, 3.0)},
              1, {false, false, false});
}
PoissonBoundary truck_boundary() {
  PoissonBoundary b;  // Neumann: inflow, side and top walls, ground; Dirichlet: the outlet
  b.hi[0] = BoundaryKind::dirichlet;
  return b;
}

} // namespace

TEST(PoissonConvergence, PeriodicBoxUniform) {
  check_order("periodic uniform", false, PoissonBoundary{{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic},
                                                         {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic}},
              {true, true, true}, periodic_exact, periodic_laplacian);
}
TEST(PoissonConvergence, PeriodicBoxStretched) {
  check_order("periodic stretched", true, PoissonBoundary{{BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic},
                                                          {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic}},
              {true, true, true}, periodic_exact, periodic_laplacian);
}
TEST(PoissonConvergence, NeumannDirichletBoxUniform) {
  check_order("Neumann/Dirichlet uniform", false, box_boundary(), {false, false, false}, box_exact, box_laplacian);
}
TEST(PoissonConvergence, NeumannDirichletBoxStretched) {
  check_order("Neumann/Dirichlet stretched", true, box_boundary(), {false, false, false}, box_exact, box_laplacian);
}

TEST(PoissonMultigrid, VCycleReductionOnAUniformBox) {
  // Neumann walls, a Dirichlet outlet at x = 1, periodic in y.
  const Grid grid({grid::Axis::uniform(0, 1, 64), grid::Axis::uniform(0, 1, 64), grid::Axis::uniform(0, 1, 64)}, 1,
                  {false, true, false});
  PoissonBoundary b = PoissonBoundary::for_grid(grid);
  b.hi[0] = BoundaryKind::dirichlet;
  poisson::MultigridParams params;
  params.smoother = poisson::Smoother::line;
  const auto start = std::chrono::steady_clock::now();
  const auto ratios = vcycle_ratios(grid, b, 6, params);
  report_ratios("line smoother, uniform 64^3", ratios, seconds_since(start), 0.15);
}

TEST(PoissonMultigrid, AutomaticSmootherOnAUniformBoxIsThePointSmoother) {
  // The default smoother finds no anisotropy on a uniform grid and smooths every level with
  // red-black point Gauss-Seidel: the same cycle as Smoother::point, so the same factors,
  // under the point smoother's limit (measured 0.036 ... 0.155 over six cycles).
  const Grid grid({grid::Axis::uniform(0, 1, 64), grid::Axis::uniform(0, 1, 64), grid::Axis::uniform(0, 1, 64)}, 1,
                  {false, true, false});
  PoissonBoundary b = PoissonBoundary::for_grid(grid);
  b.hi[0] = BoundaryKind::dirichlet;
  const poisson::MultigridPreconditioner<> automatic(grid, b);
  for (int l = 0; l < automatic.levels(); ++l) {
    const auto line = automatic.level_line_axes(l);
    EXPECT_FALSE(line[0] || line[1] || line[2]) << "level " << l;
  }
  poisson::MultigridParams point;
  point.smoother = poisson::Smoother::point;
  const auto start = std::chrono::steady_clock::now();
  const auto ratios = vcycle_ratios(grid, b, 6);
  const auto point_ratios = vcycle_ratios(grid, b, 6, point);
  for (std::size_t c = 0; c < ratios.size(); ++c) EXPECT_EQ(ratios[c], point_ratios[c]) << "cycle " << c + 1;
  report_ratios("automatic smoother, uniform 64^3", ratios, seconds_since(start), 0.2);
}

TEST(PoissonMultigrid, VCycleReductionOnAPeriodicBox) {
  const Grid grid({grid::Axis::uniform(0, 1, 32), grid::Axis::uniform(0, 1, 32), grid::Axis::uniform(0, 1, 32)}, 1,
                  {true, true, true});
  poisson::MultigridParams params;
  params.smoother = poisson::Smoother::line;
  const auto start = std::chrono::steady_clock::now();
  const auto ratios = vcycle_ratios(grid, PoissonBoundary::for_grid(grid), 6, params);
  report_ratios("line smoother, periodic uniform 32^3", ratios, seconds_since(start), 0.15);
}

TEST(PoissonMultigrid, PointSmootherOnAPeriodicBox) {
  // The red-black point smoother, for isotropic grids: measured 0.036 ... 0.158 per cycle
  // over six cycles on 32^3 (0.155 on 64^3).
  const Grid grid({grid::Axis::uniform(0, 1, 32), grid::Axis::uniform(0, 1, 32), grid::Axis::uniform(0, 1, 32)}, 1,
                  {true, true, true});
  poisson::MultigridParams params;
  params.smoother = poisson::Smoother::point;
  const auto start = std::chrono::steady_clock::now();
  const auto ratios = vcycle_ratios(grid, PoissonBoundary::for_grid(grid), 6, params);
  report_ratios("point smoother, periodic uniform 32^3", ratios, seconds_since(start), 0.2);
}

TEST(PoissonMultigrid, VCycleReductionOnATruckGrid) {
  const Grid grid = truck_grid(64, 32, 32);
  const double aspect = max_aspect_ratio(grid);
  std::printf("[poisson] truck grid 64x32x32: growth x %.3f, y %.3f, z %.3f; max cell aspect ratio %.1f\n",
              grid.axis(0).max_growth(), grid.axis(1).max_growth(), grid.axis(2).max_growth(), aspect);
  EXPECT_GE(aspect, 8.0);
  // The default smoother: every axis is clustered, so on the finest level each one is
  // somewhere the strongly coupled one and gets line solves.
  const poisson::MultigridPreconditioner<> automatic(grid, truck_boundary());
  const auto line = automatic.level_line_axes(0);
  EXPECT_TRUE(line[0] && line[1] && line[2]);
  const auto start = std::chrono::steady_clock::now();
  const auto ratios = vcycle_ratios(grid, truck_boundary(), 6);
  report_ratios("truck 64x32x32", ratios, seconds_since(start), 0.3);
}

TEST(PoissonConjugateGradient, IterationsDoNotGrowWithTheGrid) {
  PoissonBoundary b;
  b.hi[0] = BoundaryKind::dirichlet;
  b.lo[1] = b.hi[1] = BoundaryKind::periodic;
  std::vector<int> iterations;
  for (const int n : {16, 32, 64}) {
    const Grid grid({grid::Axis::uniform(0, 1, n), grid::Axis::uniform(0, 1, n), grid::Axis::uniform(0, 1, n)}, 1,
                    {false, true, false});
    const poisson::ConjugateGradient<> cg(grid, b);
    const auto rhs = sample(grid, noise), phi = sample(grid, [](double, double, double) { return 0.0; });
    const auto start = std::chrono::steady_clock::now();
    const auto status = cg.solve(rhs, phi);
    std::printf("[poisson] PCG %d^3 to %.0e: %d iterations, relative residual %.2e (%.2f s)\n", n,
                cg.params().relative_tolerance, status.iterations, status.relative_residual, seconds_since(start));
    EXPECT_TRUE(status.converged);
    iterations.push_back(status.iterations);
  }
  const auto [lo, hi] = std::minmax_element(iterations.begin(), iterations.end());
  EXPECT_LE(*hi - *lo, 4);
}

TEST(PoissonConjugateGradient, TruckGridIterations) {
  const Grid grid = truck_grid(64, 32, 32);
  const poisson::ConjugateGradient<> cg(grid, truck_boundary());
  const auto rhs = sample(grid, noise), phi = sample(grid, [](double, double, double) { return 0.0; });
  const auto start = std::chrono::steady_clock::now();
  const auto status = cg.solve(rhs, phi);
  std::printf("[poisson] PCG truck 64x32x32 to 1e-8: %d iterations, relative residual %.2e (%.2f s)\n",
              status.iterations, status.relative_residual, seconds_since(start));
  EXPECT_TRUE(status.converged);
  EXPECT_LE(status.iterations, 15);
}

namespace {

// Solves L phi = D u*, corrects u = u* - G phi and checks
//   max_cells |D u| <= 10 tol rms_V(D u*).
void check_projection(const char* name, const Grid& grid, const PoissonBoundary& b) {
  const Kokkos::DefaultExecutionSpace exec;
  const poisson::Projection<> projection(grid, b);
  const poisson::ConjugateGradient<> cg(grid, b);
  auto u = grid::make_field<grid::FaceX>(grid, "test::u"), v = grid::make_field<grid::FaceY>(grid, "test::v"),
       w = grid::make_field<grid::FaceZ>(grid, "test::w");
  for (auto* f : {&u, &v, &w}) {
    auto h = Kokkos::create_mirror_view(*f);
    for (std::size_t k = 0; k < h.extent(2); ++k)
      for (std::size_t j = 0; j < h.extent(1); ++j)
        for (std::size_t i = 0; i < h.extent(0); ++i) h(i, j, k) = noise(0.1 * i + (f == &u), 0.2 * j + (f == &v), 0.3 * k);
    Kokkos::deep_copy(*f, h);
  }
  const grid::LocalHalo<> halo(grid);
  halo.exchange<grid::FaceX>(exec, u);
  halo.exchange<grid::FaceY>(exec, v);
  halo.exchange<grid::FaceZ>(exec, w);
  const auto div = sample(grid, noise), phi = sample(grid, [](double, double, double) { return 0.0; });
  projection.divergence(exec, u, v, w, div);
  const auto zero = sample(grid, [](double, double, double) { return 0.0; });
  const double scale = rms_difference(grid, div, zero, false);
  const auto status = cg.solve(exec, div, phi);
  projection.correct(exec, phi, 1.0, u, v, w);
  projection.divergence(exec, u, v, w, div);
  const double worst = max_abs(grid, div), tol = cg.params().relative_tolerance;
  std::printf("[poisson] projection %s: rms div u* %.3e, %d PCG iterations, max |div u| %.3e = %.2f tol rms\n", name,
              scale, status.iterations, worst, worst / (tol * scale));
  EXPECT_TRUE(status.converged);
  EXPECT_LE(worst, 10 * tol * scale) << name;
}

} // namespace

TEST(PoissonProjection, PeriodicBoxIsDivergenceFree) {
  const Grid grid({unit_axis(32, true), unit_axis(32, true), unit_axis(32, false)}, 2, {true, true, true});
  check_projection("periodic stretched 32^3", grid, PoissonBoundary::for_grid(grid));
}
TEST(PoissonProjection, TruckGridIsDivergenceFree) {
  check_projection("truck 64x32x32", truck_grid(64, 32, 32), truck_boundary());
}
