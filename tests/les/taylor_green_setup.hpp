#pragma once
// The Taylor–Green set-ups of the LES verification, for any scalar type of the solver: the
// periodic box with its RMS velocity error, and the box with Dirichlet faces from the exact
// solution with its velocity and pressure errors. Errors are computed in double on the host,
// whatever the solver's Scalar.

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/flow/taylor_green.hpp>

namespace crosswind::test::tg {

using Grid = grid::RectilinearGrid<>;
using Mem = Kokkos::DefaultExecutionSpace::memory_space;
constexpr double two_pi = 2 * math::pi;

using Inflow = flow::TaylorGreen;  // the exact vortex on every Dirichlet face

template <class Scalar>
using PeriodicSolver = flow::LesSolver<flow::convection::Central2, flow::sgs::NoModel, flow::UniformInflow, Mem, Scalar>;
template <class Scalar>
using WallSolver = flow::LesSolver<flow::convection::Central2, flow::sgs::NoModel, Inflow, Mem, Scalar>;

inline flow::LesParams params(double nu, double tol) {
  flow::LesParams p;
  p.nu = nu;
  p.poisson.relative_tolerance = tol;
  return p;
}

// An axis over [lo, lo + L] with n cells; stretched: x(s) = lo + L (s + a sin(2π s)/(2π)),
// a = 0.2, so the widths vary smoothly by a factor (1 + a)/(1 − a) = 1.5, and the widths at
// the two ends match (a periodic axis continues smoothly).
inline grid::Axis axis(double lo, double length, int n, bool stretched) {
  if (!stretched) return grid::Axis::uniform(lo, lo + length, n);
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    x[static_cast<std::size_t>(i)] = lo + length * (s + 0.2 * std::sin(2 * math::pi * s) / (2 * math::pi));
  }
  return grid::Axis::from_nodes(x);
}

// [0, 2π]² × 4 cells along z (dz = dx), periodic everywhere, one ghost layer; x and y
// stretched as `axis` says when asked.
inline Grid periodic_box(int n, bool stretched = false) {
  return Grid({axis(0, two_pi, n, stretched), axis(0, two_pi, n, stretched), grid::Axis::uniform(0, 4 * two_pi / n, 4)},
              1, {true, true, true});
}

// [0.4, 2.4] × [−0.3, 1.7] × 2 periodic cells along z: the vortex's fluxes through the
// faces do not vanish.
inline Grid wall_box(int n) {
  const double length = 2.0;
  return Grid({grid::Axis::uniform(0.4, 0.4 + length, n), grid::Axis::uniform(-0.3, -0.3 + length, n),
               grid::Axis::uniform(0.0, 2 * length / n, 2)},
              1, {false, false, true});
}

template <class Solver>
void set_taylor_green(Solver& s) {
  s.set_velocity([](double x, double y, double) { return std::sin(x) * std::cos(y); },
                 [](double x, double y, double) { return -std::cos(x) * std::sin(y); },
                 [](double, double, double) { return 0.0; });
}

// Velocity and pressure errors (RMS; p with its volume-weighted mean removed, on the cells)
// against the vortex at the solver's time, over the faces 0..n−1 (periodic: `all_faces`
// false) or 0..n (walls) of u and v in the first z layer (periodic: all layers, w included).
struct Errors {
  double velocity = 0.0, pressure = 0.0;
};

template <class Solver>
Errors taylor_green_errors(const Solver& s, double nu, bool walls) {
  const Grid& grid = s.grid();
  const double f = std::exp(-2 * nu * s.time());
  const auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
  const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().v);
  const auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().w);
  const auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().p);
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = walls ? 1 : grid.cells(2);
  const int ex = walls ? 1 : 0;  // the extra boundary face of a wall axis
  const auto& ax = grid.axis(0);
  const auto& ay = grid.axis(1);
  double eu = 0.0, count = 0.0;
  for (int k = g; k < g + nz; ++k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx + ex; ++i, count += 1) {
        const double du = u(i + g, j + g, k) - std::sin(ax.node(i)) * std::cos(ay.centre(j)) * f;
        eu += du * du;
      }
    for (int j = 0; j < ny + ex; ++j)
      for (int i = 0; i < nx; ++i, count += 1) {
        const double dv = v(i + g, j + g, k) + std::cos(ax.centre(i)) * std::sin(ay.node(j)) * f;
        const double dw = walls ? 0.0 : static_cast<double>(w(i + g, j + g, k));
        eu += dv * dv + dw * dw;
      }
  }
  auto exact_p = [&](int i, int j) { return 0.25 * (std::cos(2 * ax.centre(i)) + std::cos(2 * ay.centre(j))) * f * f; };
  double mean_num = 0.0, mean_exact = 0.0, vol = 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double a = ax.width(i) * ay.width(j);
      mean_num += a * p(i + g, j + g, g);
      mean_exact += a * exact_p(i, j);
      vol += a;
    }
  double ep = 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double d = (p(i + g, j + g, g) - mean_num / vol) - (exact_p(i, j) - mean_exact / vol);
      ep += d * d;
    }
  return {std::sqrt(eu / count), std::sqrt(ep / (static_cast<double>(nx) * ny))};
}

// Steps `steps` times by dt, calling check(status, step) after each; stops at a fatal failure.
template <class Solver>
void run(Solver& s, double dt, int steps, const std::function<void(const flow::StepStatus&, int)>& check) {
  for (int m = 0; m < steps; ++m) {
    check(s.step(dt), m);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// The periodic vortex, `steps` steps of dt.
template <class Scalar>
PeriodicSolver<Scalar> periodic_run(int n, double nu, double dt, int steps, double tol,
                                    const std::function<void(const flow::StepStatus&, int)>& check) {
  PeriodicSolver<Scalar> s(periodic_box(n), params(nu, tol));
  set_taylor_green(s);
  run(s, dt, steps, check);
  return s;
}

// The vortex with Dirichlet faces and its exact initial pressure, ν = 0.01, to t = 0.5 at
// dt ∝ h (CFL 0.2), so time and space errors both scale as h².
template <class Scalar>
WallSolver<Scalar> wall_run(int n, double tol, const std::function<void(const flow::StepStatus&, int)>& check) {
  const Grid grid = wall_box(n);
  WallSolver<Scalar> s(grid, flow::BoxBoundary::for_grid(grid, flow::FaceKind::dirichlet), params(0.01, tol), {}, {},
                       Inflow{0.01});
  set_taylor_green(s);
  s.set_pressure([](double x, double y, double) { return 0.25 * (std::cos(2 * x) + std::cos(2 * y)); });
  const int steps = static_cast<int>(std::ceil(0.5 / (0.2 * grid.axis(0).width(0))));
  run(s, 0.5 / steps, steps, check);
  return s;
}

} // namespace crosswind::test::tg
