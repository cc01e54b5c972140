// Linear tires, no driver, a small constant steering-wheel angle, no air: the steady yaw
// rate and lateral velocity equal those of the linear three-axle bicycle model with the
// steering column's compliance (docs/theory.md, "Linear three-axle bicycle model").
#include "vehicle_fixtures.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <report.hpp>

namespace cw = crosswind;

TEST(BicycleModel, SteadyCorneringMatchesLinearThreeAxleModel) {
  const cw::vehicle::TruckParams p;
  const cw::vehicle::tire::Linear tire;
  const cw::vehicle::steering::PaperSteering steering;
  const double n = steering.params().ratio_inverse, K = steering.params().stiffness;
  const double delta_sw = 0.002;  // front-wheel angle of the held steering wheel [rad]

  cw::vehicle::VehicleState s0;
  s0.A = delta_sw / n;
  auto truck = cw::test::make_truck<cw::vehicle::tire::Linear>(s0);
  truck.advance(30.0, 1.0e-3, cw::test::StillAir{});
  const auto& s = truck.state();

  // Axle cornering stiffnesses at the static loads; the front one in series with the column.
  const auto w = cw::vehicle::static_axle_loads(p);
  const double C1 = 2.0 * tire.cornering_stiffness(0.5 * w[0]);
  const double C2 = 2.0 * tire.cornering_stiffness(0.5 * w[1]);
  const double C3 = 2.0 * tire.cornering_stiffness(0.5 * w[2]);
  const double C1e = C1 / (1.0 + C1 * tire.pneumatic_trail(0.5 * w[0]) / K);
  const double l1 = p.l_front, l2 = p.l_middle, l3 = p.l_rear, m = p.mass, U = s.U;
  Eigen::Matrix2d M;
  M << -(C1e + C2 + C3) / U, -(C1e * l1 - C2 * l2 - C3 * l3) / U - m * U,
      -(C1e * l1 - C2 * l2 - C3 * l3) / U, -(C1e * l1 * l1 + C2 * l2 * l2 + C3 * l3 * l3) / U;
  const Eigen::Vector2d rhs(-C1e * delta_sw, -l1 * C1e * delta_sw);
  const Eigen::Vector2d Vr = M.colPivHouseholderQr().solve(rhs);

  // 1 %: the linear model neglects the slip angles' arctangent, the track width in the
  // slip velocities and the load transfer (each well below 0.1 % at this a_y, ~0.2 m/s^2).
  crosswind::test::report("bicycle.yaw_rate_simulated", s.r);
  crosswind::test::report("bicycle.yaw_rate_linear_model", Vr(1));
  crosswind::test::report("bicycle.lateral_velocity_simulated", s.V);
  crosswind::test::report("bicycle.lateral_velocity_linear_model", Vr(0));
  EXPECT_NEAR(s.r, Vr(1), 0.01 * std::abs(Vr(1)));
  EXPECT_NEAR(s.V, Vr(0), 0.01 * std::abs(Vr(0)));
  // And it really is steady: the transient (time constants below 1 s) has died out. What
  // is left is the slow speed loss of eq 5 (-Fy sin(delta)/m with no drive force), about
  // 1e-5 of U per second, which the yaw rate follows: allow 1e-4 per second.
  const double r_before = s.r;
  truck.advance(1.0, 1.0e-3, cw::test::StillAir{});
  EXPECT_NEAR(truck.state().r, r_before, 1e-4 * std::abs(r_before));
}
