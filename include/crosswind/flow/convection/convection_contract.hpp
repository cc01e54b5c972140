#pragma once
/// \file convection_contract.hpp
/// \brief What a convection (flux) scheme must offer, the face stencil it reads, and the
/// C++17 checker that says so at the user's type rather than deep inside a kernel.
///
/// A scheme gives the value q_f of a transported velocity component at one face of a
/// staggered control volume from the values of that component at four consecutive points
/// along the flux direction. The convective term (convective_term.hpp) multiplies q_f by the
/// mass-consistent advecting velocity a of that face and takes the divergence of a·q_f.
///
/// Contract. A scheme `S` (small, trivially copyable, captured by value in kernels) offers
///   - `static constexpr int stencil_half_width`: the ghost layers it needs (>= 1). A scheme
///     of half-width 1 reads only `q[1]`, `q[2]` (and `x[1]`, `x[2]`, `t`); the kernel then fills
///     `q[0]`, `q[3]` with copies of their neighbours and never touches the second ghost layer;
///   - `static constexpr const char* name`: the case-file value that selects it;
///   - `KOKKOS_FORCEINLINE_FUNCTION double face_value(const FaceStencil<double>& s) const`
///     (a template over the scalar type in every member here). Force-inlined: the kernel
///     calls it for six faces per point inside a vectorised loop, and a call the compiler
///     declines to inline (GCC 12 did, for KawamuraKuwahara3) makes that loop scalar, 7x
///     slower at 128^3.
///
/// Signature choice. The brief suggested `face_value(a, q, x, xf)`; the stencil is passed as
/// one small struct instead, because a zoned scheme also needs the face's position in space
/// (which the one-dimensional arguments do not carry), and a struct lets a later scheme read
/// more (e.g. a limiter's extra point) without changing every member's signature.

#include <type_traits>
#include <utility>

#include <Kokkos_Core.hpp>

namespace crosswind::flow::convection {

/// \brief The data a scheme sees at one control-volume face.
/// Points 0..3 are the transported quantity's points i−1, i, i+1, i+2 along the flux
/// direction; the face lies between points 1 and 2.
template <class Scalar>
struct FaceStencil {
  Scalar a;            ///< advecting (face-normal) velocity at the face [m/s]
  Scalar q[4];         ///< transported quantity at points i−1, i, i+1, i+2 [m/s]
  Scalar x[4];         ///< their coordinates along the flux direction [m]
  Scalar xf;           ///< face coordinate along the flux direction, x[1] < xf < x[2] [m]
  Scalar t;            ///< (xf − x[1]) / (x[2] − x[1]), from the grid's precomputed metrics
  Scalar position[3];  ///< the face centre in space (x, y, z) [m], for zoned schemes
};

namespace detail {

template <class T, class = void>
struct has_stencil_half_width : std::false_type {};
template <class T>
struct has_stencil_half_width<T, std::void_t<decltype(T::stencil_half_width)>>
    : std::bool_constant<std::is_same_v<std::remove_cv_t<decltype(T::stencil_half_width)>, int>> {};

template <class T, class = void>
struct has_name : std::false_type {};
template <class T>
struct has_name<T, std::void_t<decltype(T::name)>> : std::is_same<std::remove_cv_t<decltype(T::name)>, const char*> {};

template <class T, class = void>
struct has_face_value : std::false_type {};
template <class T>
struct has_face_value<T, std::void_t<decltype(std::declval<const T&>().face_value(
                             std::declval<const FaceStencil<double>&>()))>>
    : std::is_convertible<decltype(std::declval<const T&>().face_value(std::declval<const FaceStencil<double>&>())),
                          double> {};

template <class T>
constexpr bool positive_width() {
  if constexpr (has_stencil_half_width<T>::value)
    return T::stencil_half_width >= 1;
  else
    return false;
}

} // namespace detail

/// \brief True when `T` meets the convection-scheme contract.
template <class T>
inline constexpr bool is_convection_scheme_v = detail::has_stencil_half_width<T>::value && detail::has_name<T>::value &&
                                               detail::has_face_value<T>::value &&
                                               std::is_trivially_copyable_v<T> && detail::positive_width<T>();

/// \brief Fails to compile, with one message per missing member, unless `T` is a convection scheme.
template <class T>
constexpr bool check_valid_convection_scheme() {
  static_assert(detail::has_stencil_half_width<T>::value,
                "convection scheme must have `static constexpr int stencil_half_width`");
  static_assert(detail::positive_width<T>() || !detail::has_stencil_half_width<T>::value,
                "convection scheme's stencil_half_width must be >= 1");
  static_assert(detail::has_name<T>::value, "convection scheme must have `static constexpr const char* name`");
  static_assert(detail::has_face_value<T>::value,
                "convection scheme must have `double face_value(const FaceStencil<double>&) const`");
  static_assert(std::is_trivially_copyable_v<T>, "convection scheme must be trivially copyable (captured by value)");
  return true;
}

} // namespace crosswind::flow::convection
