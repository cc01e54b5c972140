#pragma once
/// \file aero_contract.hpp
/// \brief What an aero-force provider must offer, and the C++17 checker that says so at
/// the user's type rather than deep inside the coupled time loop.
///
/// Contract. A provider `P` offers
///   - `AeroLoads P::evaluate(const BodyKinematics& k) const`: the side force, the yaw
///     moment about the CG and the wind data they came from, as a pure function of `k`
///     (including `k.t`). It is called at every RK4 stage of the vehicle integration, so
///     it must be cheap and must not allocate;
///   - `static constexpr const char* name`: the value of the case-file key that selects it.
/// Providers that hold flow state (the LES) return the loads held from their last
/// synchronize; that is still a pure function as far as the vehicle can tell.

#include <type_traits>
#include <utility>

#include <crosswind/core/exchange.hpp>

namespace crosswind::aero {

namespace detail {

template <class T, class = void>
struct has_evaluate : std::false_type {};
template <class T>
struct has_evaluate<T, std::void_t<decltype(std::declval<const T&>().evaluate(std::declval<const BodyKinematics&>()))>>
    : std::is_same<decltype(std::declval<const T&>().evaluate(std::declval<const BodyKinematics&>())), AeroLoads> {};

template <class T, class = void>
struct has_name : std::false_type {};
template <class T>
struct has_name<T, std::void_t<decltype(T::name)>>
    : std::is_same<std::remove_cv_t<decltype(T::name)>, const char*> {};

} // namespace detail

/// \brief True when `T` meets the aero-force provider contract.
template <class T>
inline constexpr bool is_aero_provider_v = detail::has_evaluate<T>::value && detail::has_name<T>::value;

/// \brief Fails to compile, with one message per missing member, unless `T` is an aero-force provider.
template <class T>
constexpr bool check_valid_aero_provider() {
  static_assert(detail::has_evaluate<T>::value,
                "aero provider must have `AeroLoads evaluate(const BodyKinematics&) const`");
  static_assert(detail::has_name<T>::value, "aero provider must have `static constexpr const char* name`");
  return true;
}

} // namespace crosswind::aero
