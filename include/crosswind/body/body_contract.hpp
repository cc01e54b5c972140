#pragma once
/// \file body_contract.hpp
/// \brief What a signed-distance body must offer, and the C++17 checker that says so at the
/// user's type.
///
/// Contract. A body `B` (small, trivially copyable, captured by value in kernels) offers
///   `KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const`
/// — the signed distance [m] from the point (x, y, z) [m] to the body's surface: negative
/// inside, positive outside, zero on the surface. Primitives return the exact Euclidean
/// distance; combinators return it exactly where their comment says so and a bound
/// elsewhere (|distance| never exceeds the true distance, so a sphere of that radius around
/// the point never crosses the surface). The function is called inside kernels, once per
/// query point (the distance-field builder calls it at every cell centre, ghosts included),
/// and must not allocate, throw or read host memory. Coordinates are those of the frame the
/// body was built in; `RigidTransform` places a body in another frame.
///
/// Members: `Box`, `RoundedBox` (box.hpp), `Cylinder` (cylinder.hpp), `Sphere`
/// (sphere.hpp), `Union`, `Difference` (combinators.hpp), `RigidTransform`
/// (rigid_transform.hpp), `Truck` (truck.hpp), `SurfaceDistance` (surface_distance.hpp, the
/// query view of a `TriangleSurface`).

#include <type_traits>
#include <utility>

namespace crosswind::body {

namespace detail {

template <class T, class = void>
struct has_distance : std::false_type {};
template <class T>
struct has_distance<T, std::void_t<decltype(std::declval<const T&>().distance(0.0, 0.0, 0.0))>>
    : std::is_convertible<decltype(std::declval<const T&>().distance(0.0, 0.0, 0.0)), double> {};

} // namespace detail

/// \brief True when `T` meets the body contract.
template <class T>
inline constexpr bool is_body_v = detail::has_distance<T>::value && std::is_trivially_copyable_v<T>;

/// \brief Fails to compile, with one message per missing member, unless `T` is a body.
template <class T>
constexpr bool check_valid_body() {
  static_assert(detail::has_distance<T>::value, "body must have `double distance(double x, double y, double z) const`");
  static_assert(std::is_trivially_copyable_v<T>, "body must be trivially copyable (captured by value)");
  return true;
}

} // namespace crosswind::body
