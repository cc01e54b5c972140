#include <crosswind/vehicle/steering/paper_steering.hpp>

#include <cmath>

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
  const double Fd = 10.0, T = -200.0, dA = 0.3, A = 2.0;
  // Away from the stops the column twist K (nA - delta) is -T (eq 10 into eq 9).
  const double delta = s.wheel_angle(A, T);
  const double expected = (Fd * p.wheel_radius / n + T - n * p.damping * dA) / (n * p.inertia);
  EXPECT_DOUBLE_EQ(s.wheel_acceleration(A, dA, Fd, delta, T), expected);
}

TEST(PaperSteering, EndStopsHoldTheWheelsAndTheColumn) {
  const PaperSteering s;
  const auto& p = s.params();
  const double A = 2.0 * p.lock / p.ratio_inverse;  // the steering wheel turned past the lock
  EXPECT_EQ(s.wheel_angle(A, 0.0), p.lock);
  EXPECT_EQ(s.wheel_angle(-A, 0.0), -p.lock);
  // The twisted column pushes the steering wheel back towards the stop.
  EXPECT_LT(s.wheel_acceleration(A, 0.0, 0.0, p.lock, 0.0), 0.0);
}

TEST(PaperSteering, RejectsNonPositiveStiffness) {
  crosswind::vehicle::steering::PaperSteeringParams p;
  p.stiffness = 0.0;
  EXPECT_THROW(PaperSteering{p}, crosswind::Error);
}
