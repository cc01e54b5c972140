#pragma once
/// \file exchange.hpp
/// \brief The small structs that cross between components (vehicle, aero-force provider,
/// flow solver, driver), after the synchronize/advance contract of Chrono's vehicle module.
///
/// Frames. Ground frame (X, Y): X along the straight track, Y to the left, Z up; the track
/// is Y = 0. Body frame: x forward, y to the left, z up, origin at the centre of gravity.
/// The yaw angle ψ turns the body frame from the ground frame, positive anticlockwise seen
/// from above (nose towards +Y).

namespace crosswind {

/// Planar kinematics of the vehicle's centre of gravity at time t.
struct BodyKinematics {
  double t = 0.0;   ///< time [s]
  double X = 0.0;   ///< ground position of the CG along the track [m]
  double Y = 0.0;   ///< ground position of the CG across the track, + to the left [m]
  double psi = 0.0; ///< yaw angle [rad], + anticlockwise from above
  double U = 0.0;   ///< longitudinal velocity in the body frame [m/s]
  double V = 0.0;   ///< lateral velocity in the body frame, + to the left [m/s]
  double r = 0.0;   ///< yaw rate dψ/dt [rad/s]
};

/// Aerodynamic loads on the vehicle in the body frame, with the wind data they came from.
struct AeroLoads {
  double Fw = 0.0;   ///< lateral (body y) force [N], + to the left (eq 6)
  double Mw = 0.0;   ///< yaw moment about the CG, about body z [N m], + anticlockwise (eq 7)
  double beta = 0.0; ///< aerodynamic yaw angle β_w of the relative wind [rad], + when the air moves towards +y
  double VR = 0.0;   ///< magnitude of the relative air velocity V_R [m/s]
  double Vcw = 0.0;  ///< crosswind at the CG, ground Y component [m/s]
};

} // namespace crosswind
