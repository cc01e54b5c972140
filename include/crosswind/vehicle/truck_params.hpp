#pragma once
/// \file truck_params.hpp
/// \brief Mass, geometry and heights of the planar three-axle truck (eqs 5-7).
///
/// The paper gives only the mass (9 000 kg) and the overall size (12.0 x 2.49 x 3.8 m);
/// every other value is our choice for such a rigid truck, argued in docs/theory.md, and
/// every one of them is a case-file key (table [vehicle]).

#include <crosswind/core/error.hpp>

namespace crosswind::vehicle {

/// Parameters of the truck body. Distances along x are measured from the CG.
struct TruckParams {
  double mass = 9000.0;        ///< total mass m [kg] (paper: 9 000 kg, unladen)
  double yaw_inertia = 9.0e4;  ///< I_z about the CG [kg m^2]
  double l_front = 2.9;        ///< CG to front axle l_f [m] (front axle ahead of the CG)
  double l_middle = 3.0;       ///< CG to middle axle l_m [m] (behind the CG)
  double l_rear = 4.2;         ///< CG to rear axle l_r [m] (behind the CG)
  double track_front = 2.05;   ///< wheel track d_f [m]
  double track_middle = 1.85;  ///< wheel track d_m [m]
  double track_rear = 1.85;    ///< wheel track d_r [m]
  double cg_height = 1.1;      ///< height of the CG above the ground [m] (roll balance)
  double aero_height = 2.0;    ///< height at which the aerodynamic side force acts [m] (roll balance)
  double gravity = 9.81;       ///< [m/s^2]
  bool aligning_torque_in_yaw = false; ///< add the tires' aligning torques to eq 7 (the paper does not)

  /// Wheelbase from the front axle to the centre of the rear tandem [m].
  double wheelbase() const { return l_front + 0.5 * (l_middle + l_rear); }

  /// Throws crosswind::Error naming the case-file key of the first bad value.
  void validate() const {
    CROSSWIND_REQUIRE(mass > 0.0, "vehicle.mass must be positive, got {} kg", mass);
    CROSSWIND_REQUIRE(yaw_inertia > 0.0, "vehicle.yaw_inertia must be positive, got {} kg m^2", yaw_inertia);
    CROSSWIND_REQUIRE(l_front > 0.0, "vehicle.l_front must be positive, got {} m", l_front);
    CROSSWIND_REQUIRE(l_middle > 0.0, "vehicle.l_middle must be positive, got {} m", l_middle);
    CROSSWIND_REQUIRE(l_rear > l_middle, "vehicle.l_rear ({} m) must exceed vehicle.l_middle ({} m)", l_rear, l_middle);
    CROSSWIND_REQUIRE(track_front > 0.0, "vehicle.track_front must be positive, got {} m", track_front);
    CROSSWIND_REQUIRE(track_middle > 0.0, "vehicle.track_middle must be positive, got {} m", track_middle);
    CROSSWIND_REQUIRE(track_rear > 0.0, "vehicle.track_rear must be positive, got {} m", track_rear);
    CROSSWIND_REQUIRE(cg_height >= 0.0, "vehicle.cg_height must be >= 0, got {} m", cg_height);
    CROSSWIND_REQUIRE(aero_height >= 0.0, "vehicle.aero_height must be >= 0, got {} m", aero_height);
    CROSSWIND_REQUIRE(gravity > 0.0, "vehicle.gravity must be positive, got {} m/s^2", gravity);
  }
};

} // namespace crosswind::vehicle
