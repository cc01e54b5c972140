#pragma once
/// \file steering_contract.hpp
/// \brief What a steering-system policy of PlanarVehicle must provide.
///
/// A steering system S links the steering-wheel angle A, the driver's rim force F_d and the
/// aligning torque of the front tires to the front-wheel angle δ:
///  - `template <class F> double S::front_wheel_angle(double A, F&& front_torque, double guess) const`
///    returns δ [rad] solving δ = n A + T(δ)/K_st, where `front_torque(δ)` is the summed
///    aligning torque of the two front tires [N m] (the paper's 2 T_SA) at that δ, starting
///    from `guess`. The relation is implicit through the front slip angle and must be
///    solved, not lagged.
///  - `double S::wheel_acceleration(double A, double dA, double Fd, double front_torque) const`
///    returns d²A/dt² [rad/s²] (eq 9, with K_st (nA − δ) = −T from eq 10).
///  - `static constexpr const char* name`.

#include <type_traits>
#include <utility>

namespace crosswind::vehicle::steering {

namespace detail {
struct ConstantTorque {
  double operator()(double) const { return 0.0; }
};
template <class S, class = void>
struct has_front_wheel_angle : std::false_type {};
template <class S>
struct has_front_wheel_angle<S, std::void_t<decltype(std::declval<const S&>().front_wheel_angle(
                                    0.0, std::declval<ConstantTorque>(), 0.0))>>
    : std::is_convertible<decltype(std::declval<const S&>().front_wheel_angle(0.0, std::declval<ConstantTorque>(), 0.0)),
                          double> {};
template <class S, class = void>
struct has_wheel_acceleration : std::false_type {};
template <class S>
struct has_wheel_acceleration<S, std::void_t<decltype(std::declval<const S&>().wheel_acceleration(0.0, 0.0, 0.0, 0.0))>>
    : std::true_type {};
template <class S, class = void>
struct has_name : std::false_type {};
template <class S>
struct has_name<S, std::void_t<decltype(S::name)>> : std::true_type {};
} // namespace detail

template <class S>
inline constexpr bool is_steering_system_v = detail::has_front_wheel_angle<S>::value &&
                                             detail::has_wheel_acceleration<S>::value && detail::has_name<S>::value;

template <class S>
constexpr void check_valid_steering_system() {
  static_assert(detail::has_front_wheel_angle<S>::value,
                "steering system must provide double front_wheel_angle(double A, F&& front_torque, double guess) const");
  static_assert(detail::has_wheel_acceleration<S>::value,
                "steering system must provide double wheel_acceleration(double A, double dA, double Fd, double T) const");
  static_assert(detail::has_name<S>::value, "steering system must provide static constexpr const char* name");
}

} // namespace crosswind::vehicle::steering
