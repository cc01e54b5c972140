#include <crosswind/vehicle/axle_loads.hpp>

#include <gtest/gtest.h>

using namespace crosswind::vehicle;

TEST(AxleLoads, StaticPitchBalanceWithEqualisedTandem) {
  const TruckParams p;
  const auto w = static_axle_loads(p);
  const double weight = p.mass * p.gravity;
  EXPECT_NEAR(w[0] + w[1] + w[2], weight, 1e-9 * weight);
  EXPECT_DOUBLE_EQ(w[1], w[2]);
  // Moment balance about the CG: front ahead, tandem behind.
  EXPECT_NEAR(w[0] * p.l_front - w[1] * p.l_middle - w[2] * p.l_rear, 0.0, 1e-9 * weight);
}

TEST(AxleLoads, RollTransferBalancesTheRollMoment) {
  const TruckParams p;
  const auto w = static_axle_loads(p);
  const double ay = 1.5, Fw = 2.0e4;
  const auto f = axle_load(p, w, ay, Fw);
  const double track[3] = {p.track_front, p.track_middle, p.track_rear};
  double moment = 0.0, total = 0.0;
  for (int i = 0; i < 3; ++i) {
    moment += 0.5 * track[i] * (f[2 * i] - f[2 * i + 1]);
    total += f[2 * i] + f[2 * i + 1];
    EXPECT_DOUBLE_EQ(f[2 * i] + f[2 * i + 1], w[i]);
  }
  EXPECT_NEAR(total, p.mass * p.gravity, 1e-9 * total);
  // Left minus right times half track equals h_w Fw - h_cg m ay (moment about the ground line).
  EXPECT_NEAR(moment, p.aero_height * Fw - p.cg_height * p.mass * ay, 1e-9 * std::abs(moment));
  // Turning left (ay > 0) alone loads the right tires.
  const auto g = axle_load(p, w, ay, 0.0);
  EXPECT_LT(g[0], g[1]);
}
