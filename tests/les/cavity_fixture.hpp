#pragma once
// Shared by the cavity tests: the lid-driven cavity against the centreline tables of Ghia, Ghia & Shin (1982): the unit
// square with the lid y = 1 moving at u = 1, resting no-slip walls elsewhere, one periodic
// layer of cells along z (2 cells), Central2, no SGS model, run to a steady state.
//
// Tolerance: 0.02 of the lid speed, the issue's; it is about the spread between published
// second-order solutions at 128² and Ghia's 129² multigrid solution at Re = 1000 (Ghia's
// own grid converges at second order to within about 1 % there), and well above the
// steady-state residual we stop at (|du/dt| below 1e-4 per unit time, a change of less than
// 1e-4 of the lid speed per time unit).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/io/csv.hpp>
#include <report.hpp>


namespace crosswind::test::cavity {

using namespace crosswind;
using Grid = grid::RectilinearGrid<>;
using Solver = flow::LesSolver<flow::convection::Central2>;

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Linear interpolation of (xs, ys) at x (xs increasing).
inline double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - xs.begin()), 1, xs.size() - 1);
  const double s = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return (1 - s) * ys[i - 1] + s * ys[i];
}

struct CavityResult {
  double max_dev_u = 0.0, max_dev_v = 0.0, time = 0.0, rate = 0.0;
  long steps = 0;
};

inline CavityResult run_cavity(int re, int n, double t_max) {
  const Grid grid({grid::Axis::uniform(0, 1, n), grid::Axis::uniform(0, 1, n), grid::Axis::uniform(0, 2.0 / n, 2)}, 1,
                  {false, false, true});
  flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::no_slip);
  box.face(1, 1).wall_velocity = {1.0, 0.0, 0.0};
  flow::LesParams params;
  params.nu = 1.0 / re;
  params.poisson.relative_tolerance = 1e-8;
  Solver s(grid, box, params);
  auto zero = [](double, double, double) { return 0.0; };
  s.set_velocity(zero, zero, zero);
  const int g = grid.ghosts(), mid = n / 2, k = g;
  using Host = Kokkos::View<double***, Kokkos::LayoutLeft, Kokkos::HostSpace>;
  Host previous("previous_u", s.fields().u.extent(0), s.fields().u.extent(1), s.fields().u.extent(2));
  Kokkos::deep_copy(previous, s.fields().u);
  CavityResult r;
  double last_check = 0.0;
  while (s.time() < t_max) {
    const auto st = s.step(std::min(s.max_stable_dt(0.5), 0.05));
    EXPECT_TRUE(st.poisson.converged) << "t = " << s.time();
    if (s.time() - last_check >= 1.0) {  // steady-state check once per time unit
      auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
      double change = 0.0;
      for (int j = g; j < g + n; ++j)
        for (int i = g; i <= g + n; ++i) change = std::max(change, std::abs(u(i, j, k) - previous(i, j, k)));
      r.rate = change / (s.time() - last_check);
      Kokkos::deep_copy(previous, u);
      last_check = s.time();
      if (r.rate < 1e-4) break;
    }
  }
  r.time = s.time();
  r.steps = s.steps();
  const auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
  const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().v);
  // u on the vertical centreline x = 1/2 (face mid) at the cell centres, with the wall values
  std::vector<double> ys{0.0}, us{0.0}, xs{0.0}, vs{0.0};
  for (int j = 0; j < n; ++j) {
    ys.push_back(grid.axis(1).centre(j));
    us.push_back(u(g + mid, g + j, k));
    xs.push_back(grid.axis(0).centre(j));
    vs.push_back(v(g + j, g + mid, k));
  }
  ys.push_back(1.0);
  us.push_back(1.0);
  xs.push_back(1.0);
  vs.push_back(0.0);
  const std::string dir = CROSSWIND_TEST_DATA_DIR "/reference/";
  const auto tu = io::CsvTable::read(dir + "ghia1982_u_vertical_centreline.csv");
  const auto tv = io::CsvTable::read(dir + "ghia1982_v_horizontal_centreline.csv");
  const auto& gy = tu.column("y");
  const auto& gu = tu.column("u_Re" + std::to_string(re));
  const auto& gx = tv.column("x");
  const auto& gv = tv.column("v_Re" + std::to_string(re));
  for (std::size_t i = 0; i < gy.size(); ++i)
    r.max_dev_u = std::max(r.max_dev_u, std::abs(interpolate(ys, us, gy[i]) - gu[i]));
  for (std::size_t i = 0; i < gx.size(); ++i)
    r.max_dev_v = std::max(r.max_dev_v, std::abs(interpolate(xs, vs, gx[i]) - gv[i]));
  return r;
}

inline void check_cavity(int re, int n, double t_max) {
  const auto t0 = std::chrono::steady_clock::now();
  const CavityResult r = run_cavity(re, n, t_max);
  std::printf("[les] cavity Re=%d %d²: steady at t=%.1f (%ld steps, max |du/dt| %.2e); max deviation from Ghia: "
              "u %.4f, v %.4f (%.1f s)\n",
              re, n, r.time, r.steps, r.rate, r.max_dev_u, r.max_dev_v, seconds_since(t0));
  const std::string tag = "les_cavity_re" + std::to_string(re);
  crosswind::test::report(tag + "_max_dev_u", r.max_dev_u);
  crosswind::test::report(tag + "_max_dev_v", r.max_dev_v);
  EXPECT_LT(r.rate, 1e-4) << "not steady by t = " << t_max;
  EXPECT_LE(r.max_dev_u, 0.02);
  EXPECT_LE(r.max_dev_v, 0.02);
}

} // namespace crosswind::test::cavity
