// Verification of the multigrid V-cycle and of the PCG solve built on it, as the flow
// solver uses them: the asymptotic residual reduction of the V-cycle as a stationary
// iteration on a uniform box and on a truck-like stretched grid (each with a Dirichlet
// outlet and all-Neumann, singular, with mean removal), and PCG iteration counts that do
// not grow from 32^3 to 128^3. The 256^3 rows of docs/validation.md's tables come from the
// disabled tests at the end (too slow for the suite on 2 cores):
//
//   build/bin/test_multigrid_convergence --gtest_also_run_disabled_tests --gtest_filter='*Table*'
//
// Only the public API of poisson/ is used.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "poisson_fixtures.hpp"
#include "report.hpp"

using namespace crosswind;
using namespace crosswind::test::poisson;
using poisson::BoundaryKind;
using poisson::PoissonBoundary;

namespace {

const Fn zero = [](double, double, double) { return 0.0; };

// The unit cube with n^3 equal cells, no periodic axis.
Grid uniform_grid(int n) {
  return Grid({grid::Axis::uniform(0, 1, n), grid::Axis::uniform(0, 1, n), grid::Axis::uniform(0, 1, n)}, 1,
              {false, false, false});
}

// The truck case's grid [m]: x along the road (60 m), y across (30 m), z up (15 m), each
// axis tanh-clustered by 8 around the truck (x in [20, 32], y in [13, 17], z in [0, 4]),
// as in test_poisson_verification.cpp; with n^3 cells the largest cell aspect ratio is
// about 20 at every n.
Grid truck_grid(int nx, int ny, int nz) {
  return Grid({grid::Axis::clustered(0, 60, nx, 20, 32, 8, 10.0), grid::Axis::clustered(0, 30, ny, 13, 17, 8, 5.0),
               grid::Axis::clustered(0, 15, nz, -1, 4, 8, 3.0)},
              1, {false, false, false});
}

// Neumann on every face (inflow, side and top walls, ground), Dirichlet on the outlet
// x = hi when `outlet`; all-Neumann otherwise (singular).
PoissonBoundary walls(bool outlet) {
  PoissonBoundary b;
  if (outlet) b.hi[0] = BoundaryKind::dirichlet;
  return b;
}

struct CycleFactors {
  std::vector<double> ratios;  // ||r_k|| / ||r_{k-1}||, k = 1 … cycles
  double mean_3_10 = 0.0;      // geometric mean of ratios 3 … 10
};

// The V-cycle as a stationary iteration x += V(b - L x) with b = 0 from a noise x, so
// that r = -L x is the residual of the error itself. Each cycle's ratio
// ||r_k|| / ||r_{k-1}|| (volume-weighted norms); x is rescaled after each cycle by
// 1 / ||r_k||, which leaves the ratios unchanged (the iteration is linear in x) and keeps
// the residual far above round-off (without it, ten cycles at 0.05 would take the
// residual to ~1e-13 of its start, where round-off in L x would spoil the ratios). On a
// singular problem every correction z is made mean-free, as the PCG does.
CycleFactors vcycle_factors(const Grid& grid, const PoissonBoundary& b, int cycles = 10, int cycle_index = 1,
                            poisson::Smoother smoother = poisson::Smoother::automatic) {
  const poisson::PoissonOperator<> op(grid, b);
  poisson::MultigridParams params;
  params.cycle_index = cycle_index;
  params.smoother = smoother;
  const poisson::MultigridPreconditioner<> mg(grid, b, params);
  const Kokkos::DefaultExecutionSpace exec;
  const auto rhs = sample(grid, zero), x = sample(grid, noise), r = sample(grid, zero), z = sample(grid, zero);
  CycleFactors out;
  op.residual(exec, rhs, x, r);
  double previous = op.norm(exec, r);
  for (int c = 0; c < cycles; ++c) {
    mg.apply(exec, r, z);
    if (b.singular()) op.remove_mean(exec, z);
    const double scale = 1.0 / previous;
    Kokkos::parallel_for(
        "crosswind::test::poisson::stationary_update", op.interior(exec),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { x(i, j, k) = scale * (x(i, j, k) + z(i, j, k)); });
    op.residual(exec, rhs, x, r);
    const double now = op.norm(exec, r);  // of the rescaled x: the ratio itself
    out.ratios.push_back(now);
    previous = now;
  }
  double log_sum = 0.0;
  for (int c = 2; c < std::min(cycles, 10); ++c) log_sum += std::log(out.ratios[static_cast<std::size_t>(c)]);
  out.mean_3_10 = std::exp(log_sum / (std::min(cycles, 10) - 2));
  return out;
}

void check_factor(const std::string& name, const Grid& grid, const PoissonBoundary& b, double limit, int cycles = 10,
                  poisson::Smoother smoother = poisson::Smoother::automatic) {
  const auto start = std::chrono::steady_clock::now();
  const CycleFactors f = vcycle_factors(grid, b, cycles, 1, smoother);
  std::printf("[multigrid] %s: ratio per V-cycle", name.c_str());
  for (const double q : f.ratios) std::printf(" %.4f", q);
  std::printf("; geometric mean of cycles 3-10 %.4f (limit %.2f, %.2f s)\n", f.mean_3_10, limit, seconds_since(start));
  crosswind::test::report(name + " V-cycle factor", f.mean_3_10);
  EXPECT_LE(f.mean_3_10, limit) << name;
}

struct PcgRun {
  int iterations = 0;
  double relative_residual = 0.0, seconds = 0.0;
  bool converged = false;
};

// PCG from phi = 0 on a noise right-hand side to 1e-8 relative (the solver's default).
PcgRun pcg(const Grid& grid, const PoissonBoundary& b) {
  const poisson::ConjugateGradient<> cg(grid, b);
  const auto rhs = sample(grid, noise), phi = sample(grid, zero);
  const auto start = std::chrono::steady_clock::now();
  const auto status = cg.solve(rhs, phi);
  return {status.iterations, status.relative_residual, seconds_since(start), status.converged};
}

// Iterations at n = 32, 64, 128 (and 256 when asked): each converged, and within ±2 of
// the 32^3 count.
void check_iterations(const std::string& family, Grid (*make)(int), const PoissonBoundary& b,
                      const std::vector<int>& sizes) {
  std::vector<int> iterations;
  for (const int n : sizes) {
    const Grid grid = make(n);
    const PcgRun run = pcg(grid, b);
    std::printf("[multigrid] PCG %s %d^3 to 1e-8: %d iterations, relative residual %.2e (%.2f s)\n", family.c_str(), n,
                run.iterations, run.relative_residual, run.seconds);
    crosswind::test::report("PCG " + family + " " + std::to_string(n) + "^3 iterations", run.iterations);
    EXPECT_TRUE(run.converged) << family << " " << n << "^3";
    iterations.push_back(run.iterations);
  }
  for (std::size_t m = 1; m < iterations.size(); ++m)
    EXPECT_LE(std::abs(iterations[m] - iterations[0]), 2)
        << family << ": " << iterations[m] << " iterations at " << sizes[m] << "^3, " << iterations[0] << " at "
        << sizes[0] << "^3";
}

Grid truck_cube(int n) { return truck_grid(n, n, n); }

} // namespace

// The line smoother (zebra lines along all three axes) on the uniform cube.
TEST(MultigridConvergence, VCycleFactorUniformOutlet) {
  check_factor("line smoother, uniform 64^3, Neumann + Dirichlet outlet", uniform_grid(64), walls(true), 0.15, 10,
               poisson::Smoother::line);
}

TEST(MultigridConvergence, VCycleFactorUniformAllNeumann) {
  check_factor("line smoother, uniform 64^3, all Neumann", uniform_grid(64), walls(false), 0.15, 10,
               poisson::Smoother::line);
}

// The default smoother on the uniform cube is red-black point Gauss-Seidel on every level
// (no anisotropy): a cheaper cycle with a weaker factor, held to the point smoother's
// limit of test_poisson_verification.cpp.
TEST(MultigridConvergence, VCycleFactorUniformAutomatic) {
  check_factor("automatic smoother, uniform 64^3, Neumann + Dirichlet outlet", uniform_grid(64), walls(true), 0.2);
}

TEST(MultigridConvergence, VCycleFactorTruckGridOutlet) {
  const Grid grid = truck_cube(64);
  const double aspect = max_aspect_ratio(grid);
  std::printf("[multigrid] truck grid 64^3: growth x %.3f, y %.3f, z %.3f; max cell aspect ratio %.1f\n",
              grid.axis(0).max_growth(), grid.axis(1).max_growth(), grid.axis(2).max_growth(), aspect);
  EXPECT_GE(aspect, 8.0);  // the grid is as anisotropic as the truck case's
  check_factor("truck 64^3, Neumann + Dirichlet outlet", grid, walls(true), 0.3);
}

TEST(MultigridConvergence, VCycleFactorTruckGridAllNeumann) {
  check_factor("truck 64^3, all Neumann", truck_cube(64), walls(false), 0.3);
}

// The W-cycle (cycle_index = 2) on the truck grid: two visits of each coarse level square
// the error of the coarse levels whose cells are long along one axis and short along the
// two others, which no line direction smooths (multigrid.hpp). Measured 0.032, 0.044,
// 0.049, 0.050 from 32^3 to 256^3 (V-cycle 0.098, 0.200, 0.244, 0.295); asserted at 32^3
// and 64^3 with the uniform cube's limit, 0.15 (mesh-independent as the cube's is).
TEST(MultigridConvergence, WCycleFactorTruckGridIsMeshIndependent) {
  for (int n : {32, 64}) {
    const CycleFactors w = vcycle_factors(truck_cube(n), walls(true), 10, 2);
    const CycleFactors v = vcycle_factors(truck_cube(n), walls(true), 10, 1);
    std::printf("[multigrid] truck %d^3, outlet: W-cycle %.4f, V-cycle %.4f (cycles 3-10)\n", n, w.mean_3_10, v.mean_3_10);
    crosswind::test::report("truck " + std::to_string(n) + "^3 W-cycle factor", w.mean_3_10);
    EXPECT_LE(w.mean_3_10, 0.15);
    EXPECT_LT(w.mean_3_10, 0.5 * v.mean_3_10);
  }
}

TEST(MultigridConvergence, PcgIterationsUniform) {
  check_iterations("uniform, outlet", uniform_grid, walls(true), {32, 64, 128});
}

TEST(MultigridConvergence, PcgIterationsTruckGrid) {
  check_iterations("truck, outlet", truck_cube, walls(true), {32, 64, 128});
}

TEST(MultigridConvergence, PcgIterationsTruckGridAllNeumann) {
  check_iterations("truck, all Neumann", truck_cube, walls(false), {32, 64, 128});
}

// The table of docs/validation.md, 32^3 … 256^3 (about a minute per family on 2 cores).
TEST(MultigridConvergence, DISABLED_IterationTable) {
  check_iterations("uniform, outlet", uniform_grid, walls(true), {32, 64, 128, 256});
  check_iterations("truck, outlet", truck_cube, walls(true), {32, 64, 128, 256});
  check_iterations("truck, all Neumann", truck_cube, walls(false), {32, 64, 128, 256});
}

// How the V-cycle factor of the tests above changes with the grid, over 30 cycles to show
// the asymptotic ratio too (docs/validation.md; about 6 minutes on 2 cores).
TEST(MultigridConvergence, DISABLED_FactorTable) {
  for (const int n : {32, 64, 128, 256}) {
    const std::string size = std::to_string(n) + "^3";
    check_factor("uniform " + size + ", Neumann + Dirichlet outlet", uniform_grid(n), walls(true), 0.15, 30);
    check_factor("truck " + size + ", Neumann + Dirichlet outlet", truck_cube(n), walls(true), 0.3, 30);
  }
}
