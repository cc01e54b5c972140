#pragma once
/// \file driver_contract.hpp
/// \brief What a driver policy of PlanarVehicle must provide.
///
/// A driver D sees the vehicle once per vehicle step, at the start of the step, never
/// inside the RK4 stages (a human reacts in discrete samples):
///  - `void D::synchronize(const DriverInput&)` — observe the vehicle at the step start;
///  - `double D::steering_force() const` — the rim force F_d [N] held over the step,
///    + turns the steering wheel (and the front wheels) to the left;
///  - `bool D::holds_wheel() const` — true if the steering-wheel angle is held fixed
///    (eq 9 is then not integrated);
///  - `static constexpr const char* name`.

#include <type_traits>
#include <utility>

namespace crosswind::vehicle::driver {

/// What the driver observes: the CG's lateral position over the ground and its first two
/// time derivatives (the ingredients of eq 8), at time t.
struct DriverInput {
  double t = 0.0;     ///< [s]
  double Y = 0.0;     ///< lateral position of the CG, + left [m]
  double dY = 0.0;    ///< dY/dt [m/s]
  double ddY = 0.0;   ///< d²Y/dt² [m/s²]
};

namespace detail {
template <class D, class = void>
struct has_synchronize : std::false_type {};
template <class D>
struct has_synchronize<D, std::void_t<decltype(std::declval<D&>().synchronize(std::declval<const DriverInput&>()))>>
    : std::true_type {};
template <class D, class = void>
struct has_steering_force : std::false_type {};
template <class D>
struct has_steering_force<D, std::void_t<decltype(std::declval<const D&>().steering_force())>>
    : std::is_convertible<decltype(std::declval<const D&>().steering_force()), double> {};
template <class D, class = void>
struct has_holds_wheel : std::false_type {};
template <class D>
struct has_holds_wheel<D, std::void_t<decltype(std::declval<const D&>().holds_wheel())>> : std::true_type {};
template <class D, class = void>
struct has_name : std::false_type {};
template <class D>
struct has_name<D, std::void_t<decltype(D::name)>> : std::true_type {};
} // namespace detail

template <class D>
inline constexpr bool is_driver_model_v = detail::has_synchronize<D>::value && detail::has_steering_force<D>::value &&
                                          detail::has_holds_wheel<D>::value && detail::has_name<D>::value;

template <class D>
constexpr void check_valid_driver_model() {
  static_assert(detail::has_synchronize<D>::value, "driver model must provide void synchronize(const DriverInput&)");
  static_assert(detail::has_steering_force<D>::value, "driver model must provide double steering_force() const");
  static_assert(detail::has_holds_wheel<D>::value, "driver model must provide bool holds_wheel() const");
  static_assert(detail::has_name<D>::value, "driver model must provide static constexpr const char* name");
}

} // namespace crosswind::vehicle::driver
