// The Yoshimoto driver inside the vehicle: no force before the threshold, then a force
// that changes only at the sample instants, exactly T_r apart; and the implicit front
// wheel angle satisfies eq 10 at every evaluation.
#include "vehicle_fixtures.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <report.hpp>

namespace cw = crosswind;

TEST(DriverInVehicle, ForceIsZeroThenPiecewiseConstantWithReactionInterval) {
  const cw::aero::QuasiSteady aero(cw::aero::QuasiSteadyParams{}, cw::wind::CrosswindBand{});
  auto truck = cw::test::make_truck<cw::vehicle::tire::MagicFormula>(cw::vehicle::VehicleState{},
                                                                     cw::vehicle::driver::Yoshimoto{});
  const double dt = 5.0e-4, Tr = cw::vehicle::driver::YoshimotoParams{}.reaction_interval;
  double last = 0.0, last_change_t = -1.0;
  int changes = 0;
  for (int n = 0; n < 40000; ++n) {  // 20 s
    const double t = truck.time();
    truck.step(dt, aero);
    const auto& d = truck.driver();
    const double f = d.steering_force();
    if (!d.active()) {
      ASSERT_EQ(f, 0.0);
      ASSERT_LE(std::abs(d.predicted_deviation()), d.params().threshold);
      continue;
    }
    if (f != last) {
      // The force was sampled at the start of this step, time t.
      if (last_change_t >= 0.0) {
        EXPECT_NEAR(t - last_change_t, Tr, 1e-9);
      } else {
        EXPECT_NEAR(t, d.activation_time(), 1e-12);
      }
      last_change_t = t;
      last = f;
      ++changes;
    }
  }
  ASSERT_TRUE(truck.driver().active()) << "the gust must wake the driver";
  crosswind::test::report("driver.activation_time", truck.driver().activation_time());
  crosswind::test::report("driver.force_changes_in_20s", changes);
  EXPECT_GT(changes, 5);
}

TEST(DriverInVehicle, FrontWheelAngleSatisfiesEq10) {
  const cw::aero::QuasiSteady aero(cw::aero::QuasiSteadyParams{}, cw::wind::CrosswindBand{});
  cw::vehicle::VehicleState s0;
  s0.A = 0.3;
  s0.V = 0.2;
  s0.r = 0.03;
  auto truck = cw::test::make_truck<cw::vehicle::tire::MagicFormula>(s0, cw::vehicle::driver::Yoshimoto{});
  const auto e = truck.evaluate(truck.state(), 0.0, aero);
  const auto& sp = truck.steering().params();
  EXPECT_NEAR(e.delta, sp.ratio_inverse * s0.A + (e.Mz[0] + e.Mz[1]) / sp.stiffness, 1e-13);
  EXPECT_NE(e.delta, sp.ratio_inverse * s0.A);  // the compliance does act
}

TEST(DriverInVehicle, EvaluatingForOutputLeavesTheTrajectoryAlone) {
  // The implicit solve warm-starts from the previous one; an evaluation made for output
  // must not move that start, or the output interval would change the trajectory.
  const cw::aero::QuasiSteady aero(cw::aero::QuasiSteadyParams{}, cw::wind::CrosswindBand{});
  auto quiet = cw::test::make_truck<cw::vehicle::tire::MagicFormula>(cw::vehicle::VehicleState{},
                                                                     cw::vehicle::driver::Yoshimoto{});
  auto observed = quiet;
  for (int n = 0; n < 20000; ++n) {  // 5 s through the gust's entry
    quiet.step(2.5e-4, aero);
    observed.step(2.5e-4, aero);
    if (n % 7 == 0) observed.evaluate(observed.state(), observed.time(), aero);
  }
  for (int i = 0; i < cw::vehicle::VehicleState::size; ++i) EXPECT_EQ(quiet.state()[i], observed.state()[i]);
}
