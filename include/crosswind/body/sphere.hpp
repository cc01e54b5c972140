#pragma once
/// \file sphere.hpp
/// \brief The sphere as a signed-distance body.

#include <crosswind/body/vec3.hpp>
#include <crosswind/core/error.hpp>

namespace crosswind::body {

/// \brief A sphere; exact signed distance |p − centre| − radius.
struct Sphere {
  Vec3 centre;          ///< centre [m]
  double radius = 0.0;  ///< radius [m] (> 0)

  Sphere() = default;
  Sphere(const Vec3& centre_, double radius_) : centre(centre_), radius(radius_) {
    CROSSWIND_REQUIRE(radius > 0.0, "body::Sphere: the radius must be positive, got {} m", radius);
  }

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    return norm(Vec3{x, y, z} - centre) - radius;
  }
};

} // namespace crosswind::body
