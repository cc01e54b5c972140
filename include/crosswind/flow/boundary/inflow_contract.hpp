#pragma once
/// \file inflow_contract.hpp
/// \brief What the velocity of a Dirichlet (inflow) face must offer, and the C++17 checker
/// that says so at the user's type.
///
/// Contract. An inflow `F` (small, trivially copyable, captured by value in kernels) offers
///   `KOKKOS_INLINE_FUNCTION double velocity(int face, int component, double t, double x, double y, double z) const`
/// — velocity component `component` (0 u, 1 v, 2 w) [m/s] at time t [s] at the point
/// (x, y, z) [m] of face `face` (2·axis + side, box_boundary.hpp). It is called inside the
/// boundary kernels, once per boundary point and component, for every face whose kind is
/// `dirichlet`: at the face centres for the normal component, and at the points of the face
/// plane under the tangential components' ghost cells for the others. It is evaluated at
/// the time level the boundary values belong to (t^n when the ghosts for the explicit
/// terms are filled, t^{n+1} for the predictor's normal velocity), so the gust inflow can
/// move with the flow. One type serves all the Dirichlet faces of a box; `face` tells them
/// apart.
///
/// Members: `UniformInflow` (uniform_inflow.hpp).

#include <type_traits>
#include <utility>

namespace crosswind::flow {

namespace detail {

template <class T, class = void>
struct has_inflow_velocity : std::false_type {};
template <class T>
struct has_inflow_velocity<T, std::void_t<decltype(std::declval<const T&>().velocity(0, 0, 0.0, 0.0, 0.0, 0.0))>>
    : std::is_convertible<decltype(std::declval<const T&>().velocity(0, 0, 0.0, 0.0, 0.0, 0.0)), double> {};

} // namespace detail

/// \brief True when `T` meets the inflow contract.
template <class T>
inline constexpr bool is_inflow_v = detail::has_inflow_velocity<T>::value && std::is_trivially_copyable_v<T>;

/// \brief Fails to compile, with one message per missing member, unless `T` is an inflow.
template <class T>
constexpr bool check_valid_inflow() {
  static_assert(detail::has_inflow_velocity<T>::value,
                "inflow must have `double velocity(int face, int component, double t, double x, double y, double z) "
                "const`");
  static_assert(std::is_trivially_copyable_v<T>, "inflow must be trivially copyable (captured by value)");
  return true;
}

} // namespace crosswind::flow
