#pragma once
/// \file relative_wind.hpp
/// \brief The air velocity relative to a point of the vehicle, in body axes, and its
/// magnitude V_R and aerodynamic yaw angle β — the one place every provider gets them from.
///
/// Frames as in exchange.hpp. The wind is (0, Vcw) in the ground frame; the body axes are
/// the ground axes turned by ψ, so the wind has body components (Vcw·sinψ, Vcw·cosψ). A
/// point at body x = s on the centre line moves with (U, V + s·r) in body axes. Hence
///   a_x = Vcw·sinψ − U,   a_y = Vcw·cosψ − (V + s·r),
///   V_R = |a|,   β = atan2(a_y, −a_x),
/// so β > 0 when the air moves towards +y, and β = +45° for ψ = 0, V = 0, Vcw = U > 0.

#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::aero {

/// \brief Relative air velocity at one point of the body.
struct RelativeWind {
  double ax = 0.0;   ///< body-x component of the air velocity relative to the point [m/s]
  double ay = 0.0;   ///< body-y component, + to the left [m/s]
  double VR = 0.0;   ///< magnitude V_R [m/s]
  double beta = 0.0; ///< aerodynamic yaw angle β [rad], + when the air moves towards +y
};

/// \brief Relative wind at a point of the body.
///
/// Takes sinψ and cosψ rather than ψ because the strip-theory provider evaluates it for
/// every slice at one heading.
/// \param Vcw ground-Y wind velocity at the point's ground position [m/s]
/// \param sin_psi sine of the yaw angle ψ [-]
/// \param cos_psi cosine of the yaw angle ψ [-]
/// \param U longitudinal velocity of the point in body axes [m/s]
/// \param V_point lateral velocity of the point in body axes, V + s·r at body x = s [m/s]
KOKKOS_INLINE_FUNCTION RelativeWind relative_wind(double Vcw, double sin_psi, double cos_psi, double U,
                                                  double V_point) {
  RelativeWind w;
  w.ax = Vcw * sin_psi - U;
  w.ay = Vcw * cos_psi - V_point;
  w.VR = math::hypot(w.ax, w.ay);
  // Taking the sign outside atan2 makes β(−a_y) = −β(a_y) exact, so mirrored runs mirror
  // bit for bit whatever the libm.
  const double b = math::atan2(math::abs(w.ay), -w.ax);
  w.beta = w.ay < 0.0 ? -b : b;
  return w;
}

} // namespace crosswind::aero
