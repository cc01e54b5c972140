// The mesh-motion policies against their contract (motion/motion_contract.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include <crosswind/motion.hpp>

namespace {
namespace cw = crosswind;

static_assert(cw::motion::is_mesh_motion_v<cw::motion::MovingBody>);
static_assert(cw::motion::is_mesh_motion_v<cw::motion::FixedAttitude>);
static_assert(cw::motion::is_mesh_motion_v<cw::motion::RotatingFrame>);
static_assert(!cw::motion::is_mesh_motion_v<int>);

// The grid follows the CG: its ground velocity is the body-axis (U, V) turned by ψ, and the
// body yaws in it with ψ and r.
TEST(MeshMotion, MovingBodyFollowsTheCentreOfGravity) {
  const cw::BodyKinematics k{1.5, 40.0, -0.7, 0.3, 25.0, 1.2, 0.05};
  const cw::motion::FrameKinematics f = cw::motion::MovingBody{}.frame(k);
  EXPECT_EQ(f.X, 40.0);
  EXPECT_EQ(f.Y, -0.7);
  EXPECT_NEAR(f.Vx, 25.0 * std::cos(0.3) - 1.2 * std::sin(0.3), 1e-14);
  EXPECT_NEAR(f.Vy, 25.0 * std::sin(0.3) + 1.2 * std::cos(0.3), 1e-14);
  EXPECT_NEAR(std::hypot(f.Vx, f.Vy), std::hypot(25.0, 1.2), 1e-12);  // a rotation keeps the speed
  EXPECT_EQ(f.body_yaw, 0.3);
  EXPECT_EQ(f.body_yaw_rate, 0.05);
  EXPECT_EQ(f.frame_yaw, 0.0);  // the grid axes stay parallel to the ground's
  EXPECT_EQ(f.frame_yaw_rate, 0.0);
}

// The grid follows the CG and turns with the truck: the same origin and ground velocity as
// MovingBody, the yaw moved from the body to the frame.
TEST(MeshMotion, RotatingFrameTurnsTheGridWithTheBody) {
  const cw::BodyKinematics k{1.5, 40.0, -0.7, 0.3, 25.0, 1.2, 0.05};
  const cw::motion::FrameKinematics f = cw::motion::RotatingFrame{}.frame(k);
  const cw::motion::FrameKinematics m = cw::motion::MovingBody{}.frame(k);
  EXPECT_EQ(f.X, m.X);
  EXPECT_EQ(f.Y, m.Y);
  EXPECT_EQ(f.Vx, m.Vx);
  EXPECT_EQ(f.Vy, m.Vy);
  EXPECT_EQ(f.frame_yaw, 0.3);
  EXPECT_EQ(f.frame_yaw_rate, 0.05);
  EXPECT_EQ(f.body_yaw, 0.0);  // the body is fixed in the grid
  EXPECT_EQ(f.body_yaw_rate, 0.0);
  // In frame axes the CG moves at the body-axis (U, V).
  const double c = std::cos(f.frame_yaw), s = std::sin(f.frame_yaw);
  EXPECT_NEAR(c * f.Vx + s * f.Vy, 25.0, 1e-12);
  EXPECT_NEAR(-s * f.Vx + c * f.Vy, 1.2, 1e-12);
}

// One-way: whatever the vehicle does, the flow sees it straight on the track at U_0.
TEST(MeshMotion, FixedAttitudeIgnoresTheVehiclesMotion) {
  const cw::motion::FixedAttitude m(10.0, 25.1);
  const cw::motion::FrameKinematics f = m.frame(cw::BodyKinematics{2.0, 99.0, 3.0, 0.4, 20.0, 2.0, 0.3});
  EXPECT_DOUBLE_EQ(f.X, 10.0 + 25.1 * 2.0);
  EXPECT_EQ(f.Y, 0.0);
  EXPECT_EQ(f.Vx, 25.1);
  EXPECT_EQ(f.Vy, 0.0);
  EXPECT_EQ(f.body_yaw, 0.0);
  EXPECT_EQ(f.body_yaw_rate, 0.0);
  EXPECT_EQ(f.frame_yaw, 0.0);
  EXPECT_EQ(f.frame_yaw_rate, 0.0);
  EXPECT_THROW(cw::motion::FixedAttitude(0.0, -1.0), cw::Error);
}
} // namespace
