// Verification of the eddy-viscosity kernel on fields whose gradients are exact on the
// staggered grid: pure shear (Smagorinsky, its Van Driest damping, WALE = 0) and a rotating
// strain (WALE > 0).
#include <cmath>
#include <functional>

#include <crosswind/flow/sgs.hpp>

#include <gtest/gtest.h>
#include <report.hpp>

#include "flow_test_support.hpp"

using namespace crosswind::flow::sgs;
using namespace crosswind::test::flow;
using crosswind::grid::Axis;

namespace {

using Fn = std::function<double(double, double, double)>;

// Sets every point of u, v, w, ghosts included, from the functions at the point's position.
Velocity everywhere(const Grid& grid, const Fn& fu, const Fn& fv, const Fn& fw) {
  Velocity vel = make_velocity(grid);
  const HostMetrics m(grid);
  const FieldView f[3] = {vel.u, vel.v, vel.w};
  const Fn* fn[3] = {&fu, &fv, &fw};
  for (int c = 0; c < 3; ++c) {
    auto h = Kokkos::create_mirror_view(f[c]);
    for (int k = 0; k < static_cast<int>(h.extent(2)); ++k)
      for (int j = 0; j < static_cast<int>(h.extent(1)); ++j)
        for (int i = 0; i < static_cast<int>(h.extent(0)); ++i) {
          const int idx[3] = {i, j, k};
          double p[3];
          for (int d = 0; d < 3; ++d) p[d] = d == c ? m.nodes[d](idx[d]) : m.centres[d](idx[d]);
          h(i, j, k) = (*fn[c])(p[0], p[1], p[2]);
        }
    Kokkos::deep_copy(f[c], h);
  }
  return vel;
}

Grid box_grid() {
  return Grid({Axis::uniform(0.0, 1.0, 8), Axis::clustered(0.0, 0.2, 20, 0.0, 0.05, 3.0, 0.03),
               Axis::uniform(0.0, 0.5, 6)},
              1, {true, false, true});
}

// Runs the kernel and calls check(nu_t, i, j, k) on every interior cell (array indices).
template <class Model, class Check>
void for_each_nu_t(const Grid& grid, const Model& model, const Velocity& vel, const FieldView* wall, Check&& check) {
  auto nu_t = crosswind::grid::make_field<crosswind::grid::Cell>(grid, "test::nu_t");
  Kokkos::deep_copy(nu_t, 7.0);
  Kokkos::DefaultExecutionSpace exec;
  if constexpr (Model::needs_wall_distance)
    eddy_viscosity(exec, grid, model, vel.u, vel.v, vel.w, *wall, nu_t);
  else
    eddy_viscosity(exec, grid, model, vel.u, vel.v, vel.w, nu_t);
  exec.fence();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nu_t);
  const int g = grid.ghosts();
  for (int k = g; k < g + grid.cells(2); ++k)
    for (int j = g; j < g + grid.cells(1); ++j)
      for (int i = g; i < g + grid.cells(0); ++i) check(h(i, j, k), i, j, k);
}

constexpr double S = 1.0;  // shear rate [1/s]
const Fn zero = [](double, double, double) { return 0.0; };
const Fn shear_u = [](double, double y, double) { return S * y; };

} // namespace

TEST(EddyViscosity, NoModelGivesZero) {
  const Grid grid = box_grid();
  const Velocity vel = everywhere(grid, shear_u, zero, zero);
  for_each_nu_t(grid, NoModel{}, vel, nullptr, [](double nu, int, int, int) { ASSERT_EQ(nu, 0.0); });
}

TEST(EddyViscosity, SmagorinskyOfPureShearIsCsDeltaSquaredTimesS) {
  const Grid grid = box_grid();
  const HostMetrics m(grid);
  const Velocity vel = everywhere(grid, shear_u, zero, zero);
  double worst = 0.0;
  for_each_nu_t(grid, Smagorinsky<>{}, vel, nullptr, [&](double nu, int i, int j, int k) {
    const double delta = std::cbrt(m.widths[0](i) * m.widths[1](j) * m.widths[2](k));
    const double expected = 0.15 * 0.15 * delta * delta * S;
    worst = std::max(worst, std::abs(nu - expected) / expected);
  });
  crosswind::test::report("smagorinsky_shear_relative_error", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(EddyViscosity, VanDriestDampsAsOneMinusExpOfYPlus) {
  const Grid grid = box_grid();
  const HostMetrics m(grid);
  const Velocity vel = everywhere(grid, shear_u, zero, zero);
  auto wall = crosswind::grid::make_field<crosswind::grid::Cell>(grid, "test::wall_distance");
  auto hw = Kokkos::create_mirror_view(wall);
  for (int k = 0; k < static_cast<int>(hw.extent(2)); ++k)
    for (int j = 0; j < static_cast<int>(hw.extent(1)); ++j)
      for (int i = 0; i < static_cast<int>(hw.extent(0)); ++i) hw(i, j, k) = m.centres[1](j);  // wall at y = 0
  Kokkos::deep_copy(wall, hw);
  Smagorinsky<VanDriest> model;
  model.damping.params.nu = 1e-3;  // y+ = y sqrt(S/ν) <= 6.3: viscous sublayer, u_τ = sqrt(ν S) exactly
  double worst = 0.0, first_cell = 0.0;
  for_each_nu_t(grid, model, vel, &wall, [&](double nu, int i, int j, int k) {
    const double delta = std::cbrt(m.widths[0](i) * m.widths[1](j) * m.widths[2](k));
    const double yplus = m.centres[1](j) * std::sqrt(S / 1e-3);
    const double fd = 1.0 - std::exp(-yplus / 26.0);
    const double expected = std::pow(0.15 * fd * delta, 2) * S;
    worst = std::max(worst, std::abs(nu - expected) / expected);
    if (j == grid.ghosts()) first_cell = nu / (0.15 * 0.15 * delta * delta * S);
  });
  crosswind::test::report("van_driest_relative_error", worst);
  crosswind::test::report("van_driest_first_cell_ratio", first_cell);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(first_cell, 1e-3);
}

TEST(EddyViscosity, DefaultSpaceOverloadsMatch) {
  const Grid grid = box_grid();
  const Velocity vel = everywhere(grid, shear_u, zero, zero);
  auto a = crosswind::grid::make_field<crosswind::grid::Cell>(grid, "test::nu_a");
  auto b = crosswind::grid::make_field<crosswind::grid::Cell>(grid, "test::nu_b");
  eddy_viscosity(grid, Smagorinsky<>{}, vel.u, vel.v, vel.w, a);
  // a (ν_t values, ~1e-4) used as a tiny wall distance: strongly damped.
  eddy_viscosity(grid, Smagorinsky<VanDriest>{}, vel.u, vel.v, vel.w, a, b);
  Kokkos::fence();
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  const int g = grid.ghosts();
  EXPECT_GT(ha(g, g + 3, g), 0.0);
  EXPECT_GT(hb(g, g + 3, g), 0.0);
  EXPECT_LT(hb(g, g + 3, g), ha(g, g + 3, g));
}

TEST(EddyViscosity, WaleVanishesForPureShear) {
  const Grid grid = box_grid();
  const Velocity vel = everywhere(grid, shear_u, zero, zero);
  for_each_nu_t(grid, Wale{}, vel, nullptr, [](double nu, int, int, int) { ASSERT_NEAR(nu, 0.0, 1e-20); });
}

TEST(EddyViscosity, WaleIsPositiveForARotatingStrain) {
  // u = ε x − Ω y, v = Ω x − ε y: g² = (ε² − Ω²) diag(1, 1, 0), S^d S^d = ⅔ (ε² − Ω²)², S S = 2ε².
  constexpr double eps = 1.0, omega = 2.0;
  const Grid grid = box_grid();
  const HostMetrics m(grid);
  const Velocity vel = everywhere(
      grid, [](double x, double y, double) { return eps * x - omega * y; },
      [](double x, double y, double) { return omega * x - eps * y; }, zero);
  const double sdsd = 2.0 / 3.0 * std::pow(eps * eps - omega * omega, 2), ss = 2.0 * eps * eps;
  const double shape = std::pow(sdsd, 1.5) / (std::pow(ss, 2.5) + std::pow(sdsd, 1.25));
  double worst = 0.0;
  for_each_nu_t(grid, Wale{}, vel, nullptr, [&](double nu, int i, int j, int k) {
    const double delta = std::cbrt(m.widths[0](i) * m.widths[1](j) * m.widths[2](k));
    const double expected = 0.25 * delta * delta * shape;
    ASSERT_GT(nu, 0.0);
    worst = std::max(worst, std::abs(nu - expected) / expected);
  });
  crosswind::test::report("wale_rotating_strain_relative_error", worst);
  EXPECT_LT(worst, 1e-10);
}
