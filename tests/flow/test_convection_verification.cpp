// Verification of the convective term: momentum conservation for every scheme (typed over
// the family), kinetic-energy conservation of Central2 and dissipation of Upwind1, and the
// order of convergence to the analytic (u·∇)u under refinement.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <crosswind/flow/convection.hpp>

#include <gtest/gtest.h>
#include <report.hpp>

#include "flow_test_support.hpp"

using namespace crosswind::flow::convection;
using namespace crosswind::test::flow;
using crosswind::grid::Axis;

namespace {

Grid periodic_grid(int n, bool stretched, int nz = -1) {
  auto axis = [&](int cells) {
    return stretched ? Axis::clustered(0.0, two_pi, cells, 2.0, 3.5, 3.0, 0.5) : Axis::uniform(0.0, two_pi, cells);
  };
  return Grid({axis(n), axis(n + 2), nz > 0 ? Axis::uniform(0.0, two_pi * nz / n, nz) : axis(n - 2)}, 2,
              {true, true, true});
}

struct Terms {
  FieldView Cu, Cv, Cw;
};

template <class S>
Terms convect(const Grid& grid, const Velocity& vel, const S& scheme) {
  using namespace crosswind::grid;
  Terms t{make_field<FaceX>(grid, "test::Cu"), make_field<FaceY>(grid, "test::Cv"),
          make_field<FaceZ>(grid, "test::Cw")};
  Kokkos::DefaultExecutionSpace exec;
  crosswind::flow::convective_term(exec, grid, scheme, vel.u, vel.v, vel.w, t.Cu, t.Cv, t.Cw);
  exec.fence();
  return t;
}

struct Balance {
  double momentum[3];   // Σ C_c vol
  double scale[3];      // Σ |C_c vol|
  double energy;        // Σ u_c C_c vol
  double energy_scale;  // Σ |u_c C_c vol|
};

Balance balance(const Grid& grid, const Velocity& vel, const Terms& t) {
  const HostMetrics m(grid);
  const HostField h[3] = {Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t.Cu),
                          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t.Cv),
                          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t.Cw)};
  const HostField q[3] = {Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vel.u),
                          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vel.v),
                          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vel.w)};
  Balance b{};
  for_each_unique_point(grid, m, [&](int c, int i, int j, int k, double vol, const double*) {
    const double mom = h[c](i, j, k) * vol, ke = q[c](i, j, k) * mom;
    b.momentum[c] += mom;
    b.scale[c] += std::abs(mom);
    b.energy += ke;
    b.energy_scale += std::abs(ke);
  });
  return b;
}

template <class S>
class ConvectionFamily : public ::testing::Test {};
using Schemes = ::testing::Types<Central2, Upwind1, Paper, KawamuraKuwahara3, PaperZoned>;
TYPED_TEST_SUITE(ConvectionFamily, Schemes);

TYPED_TEST(ConvectionFamily, MeetsTheContract) {
  static_assert(check_valid_convection_scheme<TypeParam>());
  static_assert(std::is_trivially_copyable_v<TypeParam>);
  SUCCEED();
}

TYPED_TEST(ConvectionFamily, ConservesMomentumOnAPeriodicBox) {
  for (const bool stretched : {false, true}) {
    const Grid grid = periodic_grid(12, stretched);
    const Velocity vel = divergence_free_field(grid);
    const Balance b = balance(grid, vel, convect(grid, vel, make_scheme<TypeParam>()));
    for (int c = 0; c < 3; ++c) {
      const double rel = std::abs(b.momentum[c]) / b.scale[c];
      crosswind::test::report(std::string(TypeParam::name) + (stretched ? "_stretched" : "_uniform") +
                                  "_momentum_residual_" + std::to_string(c),
                              rel);
      EXPECT_LT(rel, 1e-13) << "component " << c << (stretched ? " (stretched)" : " (uniform)");
    }
  }
}

TEST(ConvectionEnergy, Central2ConservesKineticEnergyOnAUniformGrid) {
  const Grid grid = periodic_grid(16, false);
  const Velocity vel = divergence_free_field(grid);
  const Balance b = balance(grid, vel, convect(grid, vel, Central2{}));
  const double rel = b.energy / b.energy_scale;
  crosswind::test::report("central2_uniform_energy_relative", rel);
  EXPECT_LT(std::abs(rel), 1e-13);
  // On the stretched grid the balance has a residual, bounded. Σ u_c C_c vol is the sum over
  // the faces of area·A·q_f·(q_lo − q_hi); with q_f = ½(q_lo + q_hi) + (t − ½)(q_hi − q_lo)
  // (Central2, t the interpolation weight) and staggered volumes free of divergence that is
  // −Σ (t − ½) area A (q_hi − q_lo)², over the transverse faces only (t = ½ on the others),
  // while Upwind1's is ½ Σ area |A| (q_hi − q_lo)² over all faces. Hence
  // |E_central2| <= 2 τ E_upwind1, τ = max |t − ½| = max |Δ_s − Δ_{s+1}| / (2 (Δ_s + Δ_{s+1}))
  // over neighbouring cells, the periodic pair included. (The staggered divergence term
  // ½ Σ q² (net advecting flux) that both would carry otherwise is checked to vanish in
  // test_convection_stretched.cpp.)
  const Grid sgrid = periodic_grid(16, true);
  const Velocity svel = divergence_free_field(sgrid);
  const Balance sb = balance(sgrid, svel, convect(sgrid, svel, Central2{}));
  const Balance sup = balance(sgrid, svel, convect(sgrid, svel, Upwind1{}));
  double tau = 0.0;
  for (int d = 0; d < 3; ++d) {
    const Axis& a = sgrid.axis(d);
    for (int s = 0; s < a.cells(); ++s) {
      const double lo = a.width(s), hi = a.width((s + 1) % a.cells());
      tau = std::max(tau, std::abs(lo - hi) / (2.0 * (lo + hi)));
    }
  }
  crosswind::test::report("central2_stretched_energy_relative", sb.energy / sb.energy_scale);
  crosswind::test::report("central2_stretched_energy_over_bound", sb.energy / (2.0 * tau * sup.energy));
  EXPECT_GT(sup.energy, 0.0);
  EXPECT_LE(std::abs(sb.energy), 2.0 * tau * sup.energy + 1e-13 * sb.energy_scale);
}

TEST(ConvectionEnergy, Upwind1AndKawamuraKuwaharaDissipate) {
  // The convective contribution to d(KE)/dt is −Σ u_c C_c vol; reported relative to Σ|u_c C_c vol|.
  const Grid grid = periodic_grid(16, false);
  const Velocity vel = divergence_free_field(grid);
  const Balance up = balance(grid, vel, convect(grid, vel, Upwind1{}));
  const Balance kk = balance(grid, vel, convect(grid, vel, KawamuraKuwahara3{}));
  const Balance bl = balance(grid, vel, convect(grid, vel, Paper{}));
  crosswind::test::report("upwind1_uniform_ke_rate_relative", -up.energy / up.energy_scale);
  crosswind::test::report("kk3_uniform_ke_rate_relative", -kk.energy / kk.energy_scale);
  crosswind::test::report("blended5_uniform_ke_rate_relative", -bl.energy / bl.energy_scale);
  EXPECT_LT(-up.energy / up.energy_scale, -1e-3);
  EXPECT_LT(-kk.energy, 0.0);
  EXPECT_LT(-bl.energy, 0.0);
  EXPECT_NEAR(bl.energy / up.energy, 0.05, 1e-10);  // Central2 contributes nothing
}

TEST(ConvectionZoned, AllInsideIsInnerAndAllOutsideIsOuter) {
  const Grid grid = periodic_grid(12, true);
  const Velocity vel = divergence_free_field(grid);
  Box all, none;
  for (int d = 0; d < 3; ++d) all.lo[d] = -100.0, all.hi[d] = 100.0, none.lo[d] = 50.0, none.hi[d] = 60.0;
  auto host = [](const FieldView& f) { return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f); };
  const Terms inner = convect(grid, vel, KawamuraKuwahara3{}), outer = convect(grid, vel, Paper{});
  const Terms zin = convect(grid, vel, PaperZoned(all)), zout = convect(grid, vel, PaperZoned(none));
  const FieldView a[3] = {inner.Cu, inner.Cv, inner.Cw}, b[3] = {outer.Cu, outer.Cv, outer.Cw},
                  za[3] = {zin.Cu, zin.Cv, zin.Cw}, zb[3] = {zout.Cu, zout.Cv, zout.Cw};
  for (int c = 0; c < 3; ++c) {
    const auto ha = host(a[c]), hb = host(b[c]), hza = host(za[c]), hzb = host(zb[c]);
    for (std::size_t n = 0; n < ha.span(); ++n) {
      ASSERT_EQ(hza.data()[n], ha.data()[n]);
      ASSERT_EQ(hzb.data()[n], hb.data()[n]);
    }
  }
}

// u = U0 + sin x cos y, v = V0 − cos x sin y, w = 0: divergence-free, periodic.
constexpr double U0 = 0.5, V0 = 0.3;
std::array<double, 3> tg(double x, double y, double) {
  return {U0 + std::sin(x) * std::cos(y), V0 - std::cos(x) * std::sin(y), 0.0};
}
std::array<double, 3> tg_convection(double x, double y) {
  const double u = U0 + std::sin(x) * std::cos(y), v = V0 - std::cos(x) * std::sin(y);
  const double ux = std::cos(x) * std::cos(y), uy = -std::sin(x) * std::sin(y);
  const double vx = std::sin(x) * std::sin(y), vy = -std::cos(x) * std::cos(y);
  return {u * ux + v * uy, u * vx + v * vy, 0.0};
}

template <class S>
double max_error(int n, const S& scheme, bool stretched = false) {
  auto axis = [&] {
    return stretched ? Axis::clustered(0.0, two_pi, n, 2.0, 3.5, 3.0, 0.8) : Axis::uniform(0.0, two_pi, n);
  };
  const Grid grid({axis(), axis(), Axis::uniform(0.0, 4.0 * two_pi / n, 4)}, 2, {true, true, true});
  const Velocity vel = sampled_field(grid, tg);
  const Terms t = convect(grid, vel, scheme);
  const HostMetrics m(grid);
  const HostField h[2] = {Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t.Cu),
                          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t.Cv)};
  double err = 0.0;
  for_each_unique_point(grid, m, [&](int c, int i, int j, int k, double, const double* pos) {
    if (c < 2) err = std::max(err, std::abs(h[c](i, j, k) - tg_convection(pos[0], pos[1])[c]));
  });
  return err;
}

template <class S>
std::vector<double> orders(const std::string& tag, const S& scheme, bool stretched = false) {
  const double e16 = max_error(16, scheme, stretched), e32 = max_error(32, scheme, stretched),
               e64 = max_error(64, scheme, stretched);
  crosswind::test::report(tag + "_error_16", e16);
  crosswind::test::report(tag + "_error_32", e32);
  crosswind::test::report(tag + "_error_64", e64);
  const std::vector<double> p = {std::log2(e16 / e32), std::log2(e32 / e64)};
  crosswind::test::report(tag + "_order_16_32", p[0]);
  crosswind::test::report(tag + "_order_32_64", p[1]);
  return p;
}

TEST(ConvectionOrder, Central2IsSecondOrder) {
  const auto p = orders("central2", Central2{});
  EXPECT_NEAR(p[1], 2.0, 0.1);
}
TEST(ConvectionOrder, Upwind1IsFirstOrder) {
  const auto p = orders("upwind1", Upwind1{});
  EXPECT_NEAR(p[1], 1.0, 0.15);
}
TEST(ConvectionOrder, KawamuraKuwaharaIsAtLeastSecondOrder) {
  const auto p = orders("kk3", KawamuraKuwahara3{});
  EXPECT_GT(p[1], 1.9);
}

TEST(ConvectionOrder, SecondOrderHoldsOnASmoothlyStretchedGrid) {
  // tanh clustering with a fixed 3:1 ratio: a smooth mapping, refined by halving.
  EXPECT_GT(orders("central2_stretched", Central2{}, true)[1], 1.8);
  EXPECT_GT(orders("kk3_stretched", KawamuraKuwahara3{}, true)[1], 1.8);
}

} // namespace
