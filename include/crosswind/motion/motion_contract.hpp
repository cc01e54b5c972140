#pragma once
/// \file motion_contract.hpp
/// \brief What a mesh-motion policy must offer: how the flow's grid and the body in it
/// follow the vehicle; and the C++17 checker that says so at the user's type.
///
/// Contract. A policy `M` (small, copyable) offers
///   - `FrameKinematics M::frame(const BodyKinematics& k) const`: where the grid frame is
///     over the ground and how it moves, and the body's yaw and yaw rate inside the grid,
///     when the vehicle's centre of gravity has the kinematics `k`;
///   - `static constexpr const char* name`.
/// The grid's origin is the point the frame follows; its axes are the ground's (X along the
/// track, Y left, Z up) turned about z by `frame_yaw` ψ_f, which turns at `frame_yaw_rate`
/// Ω (both 0 for FixedAttitude and MovingBody, whose axes stay parallel to the ground's).
/// (X, Y) and (Vx, Vy) are always in ground axes. The flow sees the frame's motion as the
/// inertial terms −a_O − 2Ω×u − Ω×(Ω×x) − Ω̇×x in frame axes, x from the grid origin
/// (paper eq 2 for the translation; flow::LesSolver::set_body_force, set_frame_rotation),
/// which the provider (aero/les.hpp) forms from successive frames, and the still air as
/// moving at R(ψ_f)ᵀ(−(Vx, Vy)) − Ω ẑ × x (flow/boundary/gust_inflow.hpp).
///
/// Members: `FixedAttitude` (fixed_attitude.hpp), `MovingBody` (moving_body.hpp),
/// `RotatingFrame` (rotating_frame.hpp).

#include <cmath>
#include <type_traits>
#include <utility>

#include <crosswind/core/exchange.hpp>

namespace crosswind::motion {

/// The grid frame over the ground and the body in it, at one instant.
struct FrameKinematics {
  double X = 0.0;         ///< ground X of the grid origin [m]
  double Y = 0.0;         ///< ground Y of the grid origin [m]
  double Vx = 0.0;        ///< ground velocity of the grid along X [m/s]
  double Vy = 0.0;        ///< along Y [m/s]
  double body_yaw = 0.0;  ///< the body's yaw in the grid, about z [rad], + anticlockwise from above
  double body_yaw_rate = 0.0;  ///< its rate [rad/s]
  double frame_yaw = 0.0;      ///< ψ_f: the grid axes' yaw over the ground, about z [rad], + anticlockwise from above
  double frame_yaw_rate = 0.0; ///< Ω = dψ_f/dt [rad/s]
};

/// The frame whose origin is the vehicle's centre of gravity, moving over the ground at
/// (Vx, Vy) = R(ψ) (U, V); axes parallel to the ground's until a policy turns them.
inline FrameKinematics following_cg(const BodyKinematics& k) {
  const double c = std::cos(k.psi), s = std::sin(k.psi);
  FrameKinematics f;
  f.X = k.X;
  f.Y = k.Y;
  f.Vx = c * k.U - s * k.V;
  f.Vy = s * k.U + c * k.V;
  return f;
}

namespace detail {

template <class T, class = void>
struct has_frame : std::false_type {};
template <class T>
struct has_frame<T, std::void_t<decltype(std::declval<const T&>().frame(std::declval<const BodyKinematics&>()))>>
    : std::is_same<decltype(std::declval<const T&>().frame(std::declval<const BodyKinematics&>())), FrameKinematics> {};

template <class T, class = void>
struct has_name : std::false_type {};
template <class T>
struct has_name<T, std::void_t<decltype(T::name)>> : std::is_same<std::remove_cv_t<decltype(T::name)>, const char*> {};

} // namespace detail

/// \brief True when `T` meets the mesh-motion contract.
template <class T>
inline constexpr bool is_mesh_motion_v = detail::has_frame<T>::value && detail::has_name<T>::value;

/// \brief Fails to compile, with one message per missing member, unless `T` is a mesh-motion policy.
template <class T>
constexpr bool check_valid_mesh_motion() {
  static_assert(detail::has_frame<T>::value,
                "mesh-motion policy must have `FrameKinematics frame(const BodyKinematics&) const`");
  static_assert(detail::has_name<T>::value, "mesh-motion policy must have `static constexpr const char* name`");
  return true;
}

} // namespace crosswind::motion
