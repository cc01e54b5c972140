#pragma once
/// \file tire_contract.hpp
/// \brief The contract of the tire-model policy family and its C++17 checker.
///
/// A tire model `T` turns the vertical load and the slip angle of one wheel into the
/// lateral force and the aligning torque at that wheel. The vehicle calls it for each of its
/// six tires at every RK4 stage (about 10^7 calls per simulated 20 s), so `evaluate` must be
/// cheap, pure and allocation-free.
///
/// Frames: vehicle x forward, y left, z up (ISO 8855-like); the wheel axes are the vehicle
/// axes turned by the steer angle about z. A model `T` provides
///
/// \code
///   TireForces T::evaluate(double Fz, double alpha, Side side) const noexcept;
///   static constexpr const char* name;   // "linear", "magic_formula", "table"
/// \endcode
///
/// - `Fz`: vertical load [N]. `Fz <= 0` means the wheel is lifted: the result is {0, 0}.
/// - `alpha`: slip angle [rad], positive when the wheel's heading points anticlockwise (to
///   the left, seen from above) of its velocity over the ground. With the wheel velocity
///   (u, v) in wheel axes, alpha = -atan2(v, u): the opposite sign of the ISO slip angle.
/// - `side`: the side of the vehicle the tire is mounted on. Right tires are the mirror
///   images of left ones: Fy_R(alpha) = -Fy_L(-alpha), Mz_R(alpha) = -Mz_L(-alpha), so an
///   axle with equal loads at zero slip has zero net force and torque exactly (ply steer
///   and conicity of the two tires cancel).
/// - `Fy`: lateral force [N] along the wheel's lateral axis, positive to the left. In the
///   linear range Fy ≈ C(Fz)·alpha with C > 0.
/// - `Mz`: aligning torque [N·m] about the vertical axis (z up), positive anticlockwise. In
///   the linear range Mz ≈ -t_p·Fy: it turns the wheel towards its velocity.
///
/// `T` is copyable; `evaluate` is a pure host-side function of its arguments and the model's
/// parameters and allocates nothing. Models may also provide
/// `double cornering_stiffness(double Fz) const noexcept` (dFy/dalpha at alpha = 0 [N/rad]),
/// which the linear bicycle-model checks use; it is not part of the required contract.

#include <type_traits>
#include <utility>

namespace crosswind::vehicle::tire {

/// \brief Mounting side of a tire on the vehicle (y > 0 is left).
enum class Side { left, right };

/// \brief What a tire model returns: the tire's lateral force and aligning torque.
struct TireForces {
  double Fy = 0; ///< lateral force along the wheel's y axis, + to the left [N]
  double Mz = 0; ///< aligning torque about z (up), + anticlockwise [N·m]
};

/// \brief +1 for a left tire, -1 for a right tire: the factor that mirrors a left-tire model.
constexpr double mirror_sign(Side side) noexcept { return side == Side::left ? 1.0 : -1.0; }

namespace detail {

template <class T, class = void>
struct has_evaluate : std::false_type {};
template <class T>
struct has_evaluate<T, std::void_t<decltype(std::declval<const T&>().evaluate(0.0, 0.0, Side::left))>>
    : std::is_same<decltype(std::declval<const T&>().evaluate(0.0, 0.0, Side::left)), TireForces> {};

template <class T, class = void>
struct has_noexcept_evaluate : std::false_type {};
template <class T>
struct has_noexcept_evaluate<T, std::enable_if_t<has_evaluate<T>::value>>
    : std::bool_constant<noexcept(std::declval<const T&>().evaluate(0.0, 0.0, Side::left))> {};

template <class T, class = void>
struct has_name : std::false_type {};
template <class T>
struct has_name<T, std::void_t<decltype(T::name)>>
    : std::bool_constant<std::is_convertible_v<decltype(T::name), const char*> &&
                         !std::is_member_object_pointer_v<decltype(&T::name)>> {};

} // namespace detail

/// \brief True when `T` meets the tire-model contract (see the file documentation).
template <class T>
inline constexpr bool is_tire_model_v = detail::has_evaluate<T>::value && detail::has_noexcept_evaluate<T>::value &&
                                        detail::has_name<T>::value && std::is_copy_constructible_v<T> &&
                                        std::is_copy_assignable_v<T>;

/// \brief Fails compilation at the user's type, naming the member that is missing.
///
/// Vehicle templates call this first, so a wrong policy is reported here rather than deep
/// inside the vehicle's right-hand side.
template <class T>
constexpr void check_valid_tire_model() {
  static_assert(detail::has_evaluate<T>::value,
                "tire model must provide TireForces evaluate(double Fz, double alpha, Side) const");
  static_assert(detail::has_noexcept_evaluate<T>::value,
                "tire model's evaluate(double Fz, double alpha, Side) must be noexcept");
  static_assert(detail::has_name<T>::value,
                "tire model must provide static constexpr const char* name (\"linear\", \"magic_formula\", ...)");
  static_assert(std::is_copy_constructible_v<T> && std::is_copy_assignable_v<T>,
                "tire model must be copyable (copy constructor and copy assignment)");
}

} // namespace crosswind::vehicle::tire
