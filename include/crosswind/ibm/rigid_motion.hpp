#pragma once
/// \file rigid_motion.hpp
/// \brief Where a rigid body is and how it moves: its placement in the grid frame and the
/// velocity of its points.
///
/// The body is defined in its own frame; `placement` puts its origin at `translation` and
/// turns it by yaw, pitch, roll (body/rigid_transform.hpp). A point x of the body moves at
///   u_b(x) = V + ω × (x − t),
/// V the velocity of the body frame's origin t, ω the angular velocity, both in the grid
/// frame [m/s, rad/s]. For the truck, t is the point on the road under the nose and
/// ω = (0, 0, r) with r the yaw rate.

#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/body/vec3.hpp>

namespace crosswind::ibm {

using body::Vec3;

/// The pose and rigid velocity of a body at one instant.
struct RigidMotion {
  body::RigidPlacement placement{};  ///< where the body frame sits in the grid frame
  Vec3 velocity{};                   ///< V: of the body frame's origin [m/s]
  Vec3 angular_velocity{};           ///< ω [rad/s]
};

/// u_b(x) = V + ω × (x − t) for the grid-frame point x; device-callable.
struct RigidVelocity {
  Vec3 origin, velocity, angular_velocity;

  RigidVelocity() = default;
  explicit RigidVelocity(const RigidMotion& m)
      : origin(m.placement.translation), velocity(m.velocity), angular_velocity(m.angular_velocity) {}

  KOKKOS_INLINE_FUNCTION Vec3 at(const Vec3& x) const { return velocity + cross(angular_velocity, x - origin); }
  /// Component c (0, 1, 2) of u_b(x).
  KOKKOS_INLINE_FUNCTION double component(int c, const Vec3& x) const {
    const Vec3 u = at(x);
    return c == 0 ? u.x : (c == 1 ? u.y : u.z);
  }
};

} // namespace crosswind::ibm
