#pragma once
/// \file linear.hpp
/// \brief `Linear`: lateral force proportional to slip with a load-dependent cornering
/// stiffness, aligning torque from a load-dependent pneumatic trail.
///
///   C(Fz)   = Fz·(c1 − c2·Fz)                                   [N/rad]
///   t_p(Fz) = max(0, t0 + t1·(Fz − Fz_n) + t2·(Fz − Fz_n)²)      [m]
///   Fy      = C(Fz)·alpha,   Mz = −t_p(Fz)·Fy
///
/// The defaults are least-squares fits to the PAC2002 truck tire data set of
/// `pac2002_params.hpp` over 0..FNOMIN (docs/theory.md, section "Tires", shows the
/// derivation). The model is odd in alpha, so it needs no mirroring for the right side.

#include <string>

#include <crosswind/core/error.hpp>
#include <crosswind/vehicle/tire/tire_contract.hpp>

namespace crosswind::vehicle::tire {

/// \brief Parameters of the `Linear` tire model (defaults: fit to the 315/80 R22.5 PAC2002 set).
struct LinearParams {
  /// Cornering stiffness per unit load at zero load [1/rad]: C(Fz) = Fz·(c1 − c2·Fz).
  double c1 = 6.36432;
  /// Load degression of the cornering stiffness [1/(N·rad)]; C peaks at Fz = c1/(2·c2).
  double c2 = 1.92677e-5;
  /// Pneumatic trail at `nominal_load` [m] (PAC2002 trail at alpha = 0, Fz = FNOMIN).
  double trail = 0.0467469;
  /// Linear load dependence of the trail about `nominal_load` [m/N]; 0 for a constant trail.
  double trail_load_slope = 9.44000e-7;
  /// Quadratic load dependence of the trail about `nominal_load` [m/N²]; 0 for a constant trail.
  double trail_load_curvature = -1.11811e-11;
  /// Load about which the trail is expanded [N] (PAC2002 FNOMIN).
  double nominal_load = 35000.0;
};

/// \brief Linear tire: Fy = C(Fz)·alpha, Mz = −t_p(Fz)·Fy. See the file documentation.
class Linear {
public:
  static constexpr const char* name = "linear";

  /// \brief The model with the default (PAC2002-fitted) parameters.
  Linear() : Linear(LinearParams{}) {}

  /// \brief The model with the given parameters.
  /// \param params c1 > 0, c2 >= 0, trail >= 0, nominal_load > 0 (checked, throws crosswind::Error).
  explicit Linear(const LinearParams& params) : p_(params) {
    CROSSWIND_REQUIRE(p_.c1 > 0, "tire.linear.c1 must be positive, got {} 1/rad", p_.c1);
    CROSSWIND_REQUIRE(p_.c2 >= 0, "tire.linear.c2 must not be negative, got {} 1/(N rad)", p_.c2);
    CROSSWIND_REQUIRE(p_.trail >= 0, "tire.linear.trail must not be negative, got {} m", p_.trail);
    CROSSWIND_REQUIRE(p_.nominal_load > 0, "tire.linear.nominal_load must be positive, got {} N", p_.nominal_load);
  }

  const LinearParams& params() const noexcept { return p_; }

  /// \brief Cornering stiffness C(Fz) = dFy/dalpha [N/rad]; 0 for a lifted wheel.
  ///
  /// Beyond Fz = c1/c2 the quadratic would turn negative; it is held at 0 there, as a tire
  /// never pushes towards the slip side.
  double cornering_stiffness(double Fz) const noexcept {
    if (!(Fz > 0)) return 0.0;
    const double c = Fz * (p_.c1 - p_.c2 * Fz);
    return c > 0 ? c : 0.0;
  }

  /// \brief Pneumatic trail t_p(Fz) [m] (>= 0).
  double pneumatic_trail(double Fz) const noexcept {
    const double d = Fz - p_.nominal_load;
    const double t = p_.trail + d * (p_.trail_load_slope + d * p_.trail_load_curvature);
    return t > 0 ? t : 0.0;
  }

  /// \brief Lateral force and aligning torque (contract in tire_contract.hpp).
  /// \param Fz vertical load [N]; \param alpha slip angle [rad]; \param side unused (the model is odd in alpha).
  TireForces evaluate(double Fz, double alpha, Side /*side*/) const noexcept {
    if (!(Fz > 0)) return {};
    const double Fy = cornering_stiffness(Fz) * alpha;
    return {Fy, -pneumatic_trail(Fz) * Fy};
  }

private:
  LinearParams p_;
};

} // namespace crosswind::vehicle::tire
