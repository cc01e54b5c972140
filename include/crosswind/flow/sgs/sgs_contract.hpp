#pragma once
/// \file sgs_contract.hpp
/// \brief What a sub-grid-scale (SGS) model must offer, the cell state it reads, and the
/// C++17 checker that says so at the user's type.
///
/// Contract. A model `M` (small, trivially copyable, captured by value in kernels) offers
///   - `static constexpr const char* name`: the case-file value that selects it;
///   - `static constexpr bool needs_wall_distance`: whether eddy_viscosity() must be given a
///     wall-distance field (CellState::wall_distance is otherwise +infinity-like, 1e30 m);
///   - `KOKKOS_FORCEINLINE_FUNCTION double nu_t(const CellState<double>& s) const`: the eddy
///     viscosity [m²/s] at one cell centre (a template over the scalar type in every member).
///
/// A wall-damping policy `D` for Smagorinsky offers `needs_wall_distance` and
/// `double factor(const CellState<double>&) const` in [0, 1].

#include <type_traits>
#include <utility>

#include <Kokkos_Core.hpp>

namespace crosswind::flow::sgs {

/// \brief The resolved state at one cell centre, as the eddy-viscosity kernel computes it.
template <class Scalar>
struct CellState {
  Scalar grad[3][3];      ///< velocity gradient g_ij = ∂u_i/∂x_j [1/s]
  Scalar velocity[3];     ///< cell-centre velocity (mean of the two faces per component) [m/s]
  Scalar delta;           ///< filter width Δ = (Δx Δy Δz)^(1/3) [m]
  Scalar wall_distance;   ///< distance to the nearest no-slip wall [m] (1e30 when not given)
};

/// S_ij S_ij with S_ij = ½(g_ij + g_ji) [1/s²]; |S| = sqrt(2 S_ij S_ij).
template <class Scalar>
KOKKOS_FORCEINLINE_FUNCTION Scalar strain_rate_squared(const CellState<Scalar>& s) {
  Scalar ss = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Scalar sij = Scalar(0.5) * (s.grad[i][j] + s.grad[j][i]);
      ss += sij * sij;
    }
  return ss;  // S_ij S_ij
}

namespace detail {

template <class T, class = void>
struct has_name : std::false_type {};
template <class T>
struct has_name<T, std::void_t<decltype(T::name)>> : std::is_same<std::remove_cv_t<decltype(T::name)>, const char*> {};

template <class T, class = void>
struct has_needs_wall_distance : std::false_type {};
template <class T>
struct has_needs_wall_distance<T, std::void_t<decltype(T::needs_wall_distance)>>
    : std::is_same<std::remove_cv_t<decltype(T::needs_wall_distance)>, bool> {};

template <class T, class = void>
struct has_nu_t : std::false_type {};
template <class T>
struct has_nu_t<T, std::void_t<decltype(std::declval<const T&>().nu_t(std::declval<const CellState<double>&>()))>>
    : std::is_convertible<decltype(std::declval<const T&>().nu_t(std::declval<const CellState<double>&>())), double> {
};

template <class T, class = void>
struct has_factor : std::false_type {};
template <class T>
struct has_factor<T, std::void_t<decltype(std::declval<const T&>().factor(std::declval<const CellState<double>&>()))>>
    : std::is_convertible<decltype(std::declval<const T&>().factor(std::declval<const CellState<double>&>())),
                          double> {};

} // namespace detail

/// \brief True when `T` meets the SGS-model contract.
template <class T>
inline constexpr bool is_sgs_model_v = detail::has_name<T>::value && detail::has_needs_wall_distance<T>::value &&
                                       detail::has_nu_t<T>::value && std::is_trivially_copyable_v<T>;

/// \brief Fails to compile, with one message per missing member, unless `T` is an SGS model.
template <class T>
constexpr bool check_valid_sgs_model() {
  static_assert(detail::has_name<T>::value, "SGS model must have `static constexpr const char* name`");
  static_assert(detail::has_needs_wall_distance<T>::value,
                "SGS model must have `static constexpr bool needs_wall_distance`");
  static_assert(detail::has_nu_t<T>::value, "SGS model must have `double nu_t(const CellState<double>&) const`");
  static_assert(std::is_trivially_copyable_v<T>, "SGS model must be trivially copyable (captured by value)");
  return true;
}

/// \brief True when `T` meets the wall-damping contract of Smagorinsky.
template <class T>
inline constexpr bool is_wall_damping_v =
    detail::has_needs_wall_distance<T>::value && detail::has_factor<T>::value && std::is_trivially_copyable_v<T>;

/// \brief Fails to compile, with one message per missing member, unless `T` is a wall damping.
template <class T>
constexpr bool check_valid_wall_damping() {
  static_assert(detail::has_needs_wall_distance<T>::value,
                "wall damping must have `static constexpr bool needs_wall_distance`");
  static_assert(detail::has_factor<T>::value, "wall damping must have `double factor(const CellState<double>&) const`");
  static_assert(std::is_trivially_copyable_v<T>, "wall damping must be trivially copyable (captured by value)");
  return true;
}

} // namespace crosswind::flow::sgs
