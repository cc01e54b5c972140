#include <crosswind/vehicle/steering/paper_steering.hpp>

#include <gtest/gtest.h>

using crosswind::vehicle::steering::PaperSteering;

static_assert(crosswind::vehicle::steering::is_steering_system_v<PaperSteering>);

TEST(PaperSteering, WheelAngleIsEq10) {
  const PaperSteering s;
  const double K = s.params().stiffness, n = s.params().ratio_inverse;
  EXPECT_DOUBLE_EQ(s.wheel_angle(0.31, 0.0), 0.31 * n);            // rigid without torque
  EXPECT_DOUBLE_EQ(s.wheel_angle(0.31, -970.0), 0.31 * n - 970.0 / K);  // compliance
}

TEST(PaperSteering, WheelAccelerationIsEq9) {
  const PaperSteering s;
  const auto& p = s.params();
  const double n = p.ratio_inverse;
  const double Fd = 10.0, T = -200.0, dA = 0.3;
  const double expected = (Fd * p.wheel_radius / n + T - n * p.damping * dA) / (n * p.inertia);
  EXPECT_DOUBLE_EQ(s.wheel_acceleration(0.0, dA, Fd, T), expected);
}

TEST(PaperSteering, RejectsNonPositiveStiffness) {
  crosswind::vehicle::steering::PaperSteeringParams p;
  p.stiffness = 0.0;
  EXPECT_THROW(PaperSteering{p}, crosswind::Error);
}
