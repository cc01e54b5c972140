#pragma once
/// \file cylinder.hpp
/// \brief The finite circular cylinder with flat caps as a signed-distance body.

#include <crosswind/body/vec3.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

/// \brief A circular cylinder of radius `radius` along the unit vector `axis`, from
/// `centre − half_length·axis` to `centre + half_length·axis`, closed by flat caps. Exact
/// signed distance: with the radial excess dr = ρ − radius and the axial excess
/// da = |t| − half_length (t the coordinate along the axis, ρ the distance from it),
/// |max(dr, da, 0)|₂ + min(max(dr, da), 0).
struct Cylinder {
  Vec3 centre;               ///< centre of the axis segment [m]
  Vec3 axis{0.0, 0.0, 1.0};  ///< unit axis direction (normalised by the constructor)
  double radius = 0.0;       ///< radius [m] (> 0)
  double half_length = 0.0;  ///< half the length between the caps [m] (> 0)

  Cylinder() = default;
  /// \param axis_ any non-zero direction; stored normalised
  Cylinder(const Vec3& centre_, const Vec3& axis_, double radius_, double half_length_)
      : centre(centre_), axis(normalized(axis_)), radius(radius_), half_length(half_length_) {
    CROSSWIND_REQUIRE(norm(axis_) > 0.0, "body::Cylinder: the axis must be a non-zero vector");
    CROSSWIND_REQUIRE(radius > 0.0 && half_length > 0.0,
                      "body::Cylinder: radius and half length must be positive, got {} m and {} m", radius,
                      half_length);
  }

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    const Vec3 v = Vec3{x, y, z} - centre;
    const double t = dot(v, axis);
    const double rho = norm(v - t * axis);
    const double dr = rho - radius, da = math::abs(t) - half_length;
    const double or_ = math::max(dr, 0.0), oa = math::max(da, 0.0);
    return math::sqrt(or_ * or_ + oa * oa) + math::min(math::max(dr, da), 0.0);
  }
};

} // namespace crosswind::body
