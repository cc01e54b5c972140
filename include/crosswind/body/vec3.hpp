#pragma once
/// \file vec3.hpp
/// \brief The small 3-vector the signed-distance bodies compute with inside kernels.

#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

/// A point or direction in 3-D [m]; trivially copyable, usable on host and device.
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

KOKKOS_INLINE_FUNCTION Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
KOKKOS_INLINE_FUNCTION Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
KOKKOS_INLINE_FUNCTION Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
KOKKOS_INLINE_FUNCTION double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
KOKKOS_INLINE_FUNCTION Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
KOKKOS_INLINE_FUNCTION double norm(const Vec3& a) { return math::sqrt(dot(a, a)); }
/// `a / |a|`, or `a` itself when it is the zero vector.
KOKKOS_INLINE_FUNCTION Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0.0 ? Vec3{a.x / n, a.y / n, a.z / n} : a;
}

} // namespace crosswind::body
