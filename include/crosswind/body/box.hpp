#pragma once
/// \file box.hpp
/// \brief Axis-aligned boxes as signed-distance bodies: `Box` with sharp edges and
/// `RoundedBox` with its edges and corners rounded by a radius.

#include <crosswind/body/vec3.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

namespace detail {
/// Exact signed distance of the origin-centred box with half extents `h` at the point `p`
/// (Quílez's form): outside, the length of the positive part of q = |p| − h; inside, the
/// largest (least negative) component of q.
KOKKOS_INLINE_FUNCTION double box_distance(const Vec3& p, const Vec3& h) {
  const Vec3 q{math::abs(p.x) - h.x, math::abs(p.y) - h.y, math::abs(p.z) - h.z};
  const Vec3 outside{math::max(q.x, 0.0), math::max(q.y, 0.0), math::max(q.z, 0.0)};
  return norm(outside) + math::min(math::max(q.x, math::max(q.y, q.z)), 0.0);
}
} // namespace detail

/// \brief An axis-aligned box; exact signed distance.
struct Box {
  Vec3 centre;  ///< centre [m]
  Vec3 half;    ///< half extents along x, y, z [m] (> 0)

  Box() = default;
  /// \param centre the box's centre [m]
  /// \param half   half extents [m], each > 0
  Box(const Vec3& centre_, const Vec3& half_) : centre(centre_), half(half_) {
    CROSSWIND_REQUIRE(half.x > 0.0 && half.y > 0.0 && half.z > 0.0,
                      "body::Box: half extents must be positive, got ({}, {}, {}) m", half.x, half.y, half.z);
  }
  /// The box between the corners `lo` and `hi` (hi > lo on every axis).
  static Box from_corners(const Vec3& lo, const Vec3& hi) { return Box(0.5 * (lo + hi), 0.5 * (hi - lo)); }

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    return detail::box_distance(Vec3{x, y, z} - centre, half);
  }
};

/// \brief An axis-aligned box whose twelve edges are rounded to cylinders and eight corners
/// to spheres of radius `radius`; the outer extents are `half` (the flat faces are
/// `half − radius` from the edges). Exact signed distance: the distance to the inner box
/// shrunk by `radius`, minus `radius`.
struct RoundedBox {
  Vec3 centre;          ///< centre [m]
  Vec3 half;            ///< outer half extents [m] (> radius)
  double radius = 0.0;  ///< edge and corner radius [m] (0 <= radius <= min(half))

  RoundedBox() = default;
  RoundedBox(const Vec3& centre_, const Vec3& half_, double radius_) : centre(centre_), half(half_), radius(radius_) {
    CROSSWIND_REQUIRE(half.x > 0.0 && half.y > 0.0 && half.z > 0.0,
                      "body::RoundedBox: half extents must be positive, got ({}, {}, {}) m", half.x, half.y, half.z);
    CROSSWIND_REQUIRE(radius >= 0.0 && radius <= half.x && radius <= half.y && radius <= half.z,
                      "body::RoundedBox: the edge radius {} m must lie between 0 and the smallest half extent", radius);
  }
  static RoundedBox from_corners(const Vec3& lo, const Vec3& hi, double radius) {
    return RoundedBox(0.5 * (lo + hi), 0.5 * (hi - lo), radius);
  }

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    const Vec3 inner{half.x - radius, half.y - radius, half.z - radius};
    return detail::box_distance(Vec3{x, y, z} - centre, inner) - radius;
  }
};

} // namespace crosswind::body
