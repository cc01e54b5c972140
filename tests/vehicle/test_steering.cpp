#include <crosswind/vehicle/steering/paper_steering.hpp>

#include <cmath>

#include <gtest/gtest.h>

using crosswind::vehicle::steering::PaperSteering;

static_assert(crosswind::vehicle::steering::is_steering_system_v<PaperSteering>);

TEST(PaperSteering, SolvesTheImplicitFrontWheelAngle) {
  const PaperSteering s;
  const double K = s.params().stiffness, n = s.params().ratio_inverse;
  // A nonlinear aligning torque like a tire's: T = -k sin(3 (delta - beta)) with beta the
  // wheel-velocity angle; the solution must satisfy eq 10 to the solver tolerance.
  const double beta = 0.01, k = 4.0e3;
  auto torque = [&](double d) { return -k * std::sin(3.0 * (d - beta)); };
  const double A = 0.5;
  const double delta = s.front_wheel_angle(A, torque, 0.0);
  EXPECT_NEAR(delta - n * A - torque(delta) / K, 0.0, 1e-14);
  // The compliance takes the wheels towards the velocity direction: between beta and nA.
  EXPECT_LT(delta, n * A);
  EXPECT_GT(delta, beta);
}

TEST(PaperSteering, RigidWhenThereIsNoTorque) {
  const PaperSteering s;
  EXPECT_DOUBLE_EQ(s.front_wheel_angle(0.31, [](double) { return 0.0; }, 0.0), 0.31 * s.params().ratio_inverse);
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
