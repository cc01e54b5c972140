// RK4 is fourth order on the full vehicle equations: tires, implicit steering, load
// transfer, free steering wheel (eq 9), quasi-steady aerodynamics in a uniform crosswind.
#include "vehicle_fixtures.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <report.hpp>

namespace cw = crosswind;
using cw::test::make_truck;

namespace {

template <class Tire>
cw::vehicle::VehicleState integrate(double dt, double duration) {
  // A uniform crosswind from t = 0 (the vehicle deep inside a very wide band), so the
  // right-hand side is smooth and no edge of the gust spoils the order.
  cw::wind::CrosswindBandParams g;
  g.x_start = -1.0e4;
  g.width = 1.0e5;
  g.peak_speed = 10.0;
  const cw::aero::QuasiSteady aero(cw::aero::QuasiSteadyParams{}, cw::wind::CrosswindBand(g));
  cw::vehicle::driver::YoshimotoParams never;  // the driver never wakes: F_d = 0, wheel free
  never.threshold = 1.0e9;
  cw::vehicle::VehicleState s0;
  s0.V = 0.3;
  s0.r = 0.02;
  s0.A = 0.05;
  auto truck = make_truck<Tire>(s0, cw::vehicle::driver::Yoshimoto(never));
  truck.advance(duration, dt, aero);
  return truck.state();
}

double distance(const cw::vehicle::VehicleState& a, const cw::vehicle::VehicleState& b) {
  // Errors in position, angle and rates, each scaled by a typical magnitude so none dominates.
  const double scale[8] = {1.0, 0.1, 0.01, 0.01, 0.1, 0.01, 0.01, 0.1};
  double e = 0.0;
  for (int i = 0; i < 8; ++i) e = std::max(e, std::abs(a[i] - b[i]) / scale[i]);
  return e;
}

template <class Tire>
class Rk4Order : public ::testing::Test {};
using Tires = ::testing::Types<cw::vehicle::tire::Linear, cw::vehicle::tire::MagicFormula>;
TYPED_TEST_SUITE(Rk4Order, Tires);

} // namespace

TYPED_TEST(Rk4Order, ErrorFallsSixteenfoldPerHalving) {
  const double T = 1.0;
  const auto reference = integrate<TypeParam>(2.5e-4, T);
  const double e1 = distance(integrate<TypeParam>(8.0e-3, T), reference);
  const double e2 = distance(integrate<TypeParam>(4.0e-3, T), reference);
  const double e3 = distance(integrate<TypeParam>(2.0e-3, T), reference);
  const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  const std::string tire = TypeParam::name;
  crosswind::test::report("rk4." + tire + ".error_dt_8e-3", e1);
  crosswind::test::report("rk4." + tire + ".error_dt_2e-3", e3);
  crosswind::test::report("rk4." + tire + ".order_8e-3_4e-3", order12);
  crosswind::test::report("rk4." + tire + ".order_4e-3_2e-3", order23);
  // The reference is 8x finer than the finest run, so its own error is 8^4 = 4096x
  // smaller: the observed order must be 4 within 0.3 (asymptotic range check).
  EXPECT_NEAR(order12, 4.0, 0.3) << "errors " << e1 << " " << e2 << " " << e3;
  EXPECT_NEAR(order23, 4.0, 0.3) << "errors " << e1 << " " << e2 << " " << e3;
  // The implicit a_y / delta solve stops at 1e-11 relative residuals, which moves the 1 s
  // state by ~1e-11 at most; the errors measured must stay well above that floor.
  EXPECT_GT(e3, 3e-11) << "errors too small to measure an order: " << e1 << " " << e2 << " " << e3;
}
