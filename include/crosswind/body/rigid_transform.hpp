#pragma once
/// \file rigid_transform.hpp
/// \brief A body placed in another frame by a rotation and a translation.
///
/// The body is defined in its own frame (coordinates p_b); in the frame of the query
/// (coordinates p) it sits at p = R p_b + t, with R = R_z(yaw) R_y(pitch) R_x(roll) — the
/// aerospace Z-Y-X sequence: roll about x, then pitch about y, then yaw about z, all
/// positive anticlockwise looking down the axis (yaw positive turns x towards y, the sign
/// of ψ in docs/theory.md). The distance is evaluated by applying the inverse to the query
/// point, p_b = Rᵀ (p − t); rotations and translations preserve distances, so the result is
/// exact wherever the body's own distance is.

#include <crosswind/body/body_contract.hpp>
#include <crosswind/body/vec3.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

/// \brief A rigid placement: translation and yaw/pitch/roll [m, rad].
struct RigidPlacement {
  Vec3 translation;    ///< t: where the body frame's origin sits [m]
  double yaw = 0.0;    ///< ψ about z [rad]
  double pitch = 0.0;  ///< θ about y [rad]
  double roll = 0.0;   ///< φ about x [rad]
};

/// \brief `body` placed by a `RigidPlacement`; exact where the body is.
template <class B>
struct RigidTransform {
  static_assert(check_valid_body<B>());
  B body;                                 ///< the body, in its own frame
  Vec3 translation;                       ///< t [m]
  double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R, row-major (body frame → query frame)

  RigidTransform() = default;
  /// Builds R from the angles (on the host).
  RigidTransform(const B& body_, const RigidPlacement& placement) : body(body_), translation(placement.translation) {
    const double cy = math::cos(placement.yaw), sy = math::sin(placement.yaw);
    const double cp = math::cos(placement.pitch), sp = math::sin(placement.pitch);
    const double cr = math::cos(placement.roll), sr = math::sin(placement.roll);
    const double m[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
                         sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
                         -sp,     cp * sr,                cp * cr};
    for (int i = 0; i < 9; ++i) r[i] = m[i];
  }

  /// The query-frame point of the body-frame point `pb`: R pb + t.
  KOKKOS_INLINE_FUNCTION Vec3 to_query_frame(const Vec3& pb) const {
    return Vec3{r[0] * pb.x + r[1] * pb.y + r[2] * pb.z, r[3] * pb.x + r[4] * pb.y + r[5] * pb.z,
                r[6] * pb.x + r[7] * pb.y + r[8] * pb.z} +
           translation;
  }
  /// The body-frame point of the query-frame point `p`: Rᵀ (p − t).
  KOKKOS_INLINE_FUNCTION Vec3 to_body_frame(const Vec3& p) const {
    const Vec3 d = p - translation;
    return Vec3{r[0] * d.x + r[3] * d.y + r[6] * d.z, r[1] * d.x + r[4] * d.y + r[7] * d.z,
                r[2] * d.x + r[5] * d.y + r[8] * d.z};
  }

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    const Vec3 pb = to_body_frame(Vec3{x, y, z});
    return body.distance(pb.x, pb.y, pb.z);
  }
};

/// `body` placed by `placement`.
template <class B>
RigidTransform<B> make_rigid_transform(const B& body, const RigidPlacement& placement) {
  return RigidTransform<B>(body, placement);
}

} // namespace crosswind::body
