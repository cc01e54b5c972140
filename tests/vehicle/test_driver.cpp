#include <crosswind/vehicle/driver/none.hpp>
#include <crosswind/vehicle/driver/yoshimoto.hpp>

#include <cmath>

#include <gtest/gtest.h>

using crosswind::vehicle::driver::DriverInput;
using crosswind::vehicle::driver::None;
using crosswind::vehicle::driver::Yoshimoto;
using crosswind::vehicle::driver::YoshimotoParams;

static_assert(crosswind::vehicle::driver::is_driver_model_v<None>);
static_assert(crosswind::vehicle::driver::is_driver_model_v<Yoshimoto>);

TEST(DriverNone, HoldsTheWheelWithNoForce) {
  None d;
  d.synchronize(DriverInput{1.0, 5.0, 1.0, 1.0});
  EXPECT_TRUE(d.holds_wheel());
  EXPECT_EQ(d.steering_force(), 0.0);
}

TEST(DriverYoshimoto, PredictsSecondOrderDeviation) {
  Yoshimoto d;  // Table 1: tau 2 s, H 3.9, Tr 0.6 s
  d.synchronize(DriverInput{0.0, 0.1, 0.2, 0.05});
  // eps = Y + tau Y' + tau^2/2 Y'' = 0.1 + 0.4 + 0.1 = 0.6 > 0.5: wakes at once.
  EXPECT_DOUBLE_EQ(d.predicted_deviation(), 0.6);
  EXPECT_TRUE(d.active());
  EXPECT_DOUBLE_EQ(d.steering_force(), -3.9 * 0.6);
  EXPECT_FALSE(d.holds_wheel());
}

// driver.max_force limits the sampled force, both ways; 0 leaves eq 8 as it is.
TEST(DriverYoshimoto, RimForceBound) {
  YoshimotoParams p;
  p.gain = 1000.0;
  p.max_force = 250.0;
  Yoshimoto bounded(p);
  bounded.synchronize(DriverInput{0.0, 0.1, 0.2, 0.05});  // eps = 0.6: -H eps = -600 N
  EXPECT_DOUBLE_EQ(bounded.steering_force(), -250.0);
  Yoshimoto other_way(p);
  other_way.synchronize(DriverInput{0.0, -0.1, -0.2, -0.05});
  EXPECT_DOUBLE_EQ(other_way.steering_force(), 250.0);
  p.max_force = 1000.0;  // above |H eps|: no effect
  Yoshimoto loose(p);
  loose.synchronize(DriverInput{0.0, 0.1, 0.2, 0.05});
  EXPECT_DOUBLE_EQ(loose.steering_force(), -600.0);
  p.max_force = 0.0;  // the paper's driver
  Yoshimoto paper(p);
  paper.synchronize(DriverInput{0.0, 0.1, 0.2, 0.05});
  EXPECT_DOUBLE_EQ(paper.steering_force(), -600.0);
  p.max_force = -1.0;
  EXPECT_THROW(Yoshimoto{p}, crosswind::Error);
}

TEST(DriverYoshimoto, ZeroBeforeThresholdThenSampledEveryReactionInterval) {
  YoshimotoParams p;
  p.reaction_interval = 0.6;
  Yoshimoto d(p);
  const double dt = 0.01;
  double last_force = 0.0;
  double last_change = -1.0;
  double activation = -1.0;
  int changes = 0;
  for (int n = 0; n <= 1000; ++n) {
    const double t = n * dt;
    // A deviation growing linearly in time: eps = 0.1 t + 2*0.1 = 0.1 t + 0.2 crosses 0.5 at t = 3.
    d.synchronize(DriverInput{t, 0.1 * t, 0.1, 0.0});
    if (!d.active()) {
      EXPECT_EQ(d.steering_force(), 0.0) << "force before the threshold at t = " << t;
      continue;
    }
    if (activation < 0.0) activation = t;
    if (d.steering_force() != last_force) {
      // Every change of the force happens at activation + k Tr, to the step (exact here).
      const double k = (t - activation) / p.reaction_interval;
      EXPECT_NEAR(k, std::round(k), 1e-9) << "change at t = " << t;
      if (last_change >= 0.0) {
        EXPECT_NEAR(t - last_change, p.reaction_interval, 1e-9);
      }
      last_change = t;
      last_force = d.steering_force();
      ++changes;
    }
  }
  EXPECT_NEAR(activation, 3.01, 1e-9);  // first step with eps > 0.5 strictly
  EXPECT_GE(changes, 11);               // (10 - 3.01)/0.6 -> 12 samples
}
