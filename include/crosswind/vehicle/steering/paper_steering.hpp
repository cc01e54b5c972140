#pragma once
/// \file paper_steering.hpp
/// \brief The paper's steering system: a column with inertia, damping and torsional
/// compliance between the steering wheel and the front wheels (eqs 9, 10; Table 1).

#include <cmath>

#include <crosswind/core/error.hpp>
#include <crosswind/vehicle/steering/steering_contract.hpp>

namespace crosswind::vehicle::steering {

/// Table 1 of the paper.
struct PaperSteeringParams {
  double wheel_radius = 0.24;   ///< steering-wheel radius r [m]
  double ratio_inverse = 1.0 / 31.0; ///< n, the inverse of the steering ratio [-] (Table 1: 0.032 = 1/31)
  double inertia = 57.0;        ///< equivalent inertia I [N m s^2/rad]
  double damping = 4.2e3;       ///< equivalent damping C [N m s/rad]
  double stiffness = 9.7e4;     ///< equivalent elastic coefficient K_st [N m/rad]
  double tolerance = 1e-13;     ///< convergence of the implicit δ solve [rad]

  void validate() const {
    CROSSWIND_REQUIRE(wheel_radius > 0.0, "steering.wheel_radius must be positive, got {} m", wheel_radius);
    CROSSWIND_REQUIRE(ratio_inverse > 0.0, "steering.ratio_inverse must be positive, got {}", ratio_inverse);
    CROSSWIND_REQUIRE(inertia > 0.0, "steering.inertia must be positive, got {}", inertia);
    CROSSWIND_REQUIRE(damping >= 0.0, "steering.damping must be >= 0, got {}", damping);
    CROSSWIND_REQUIRE(stiffness > 0.0, "steering.stiffness must be positive, got {}", stiffness);
    CROSSWIND_REQUIRE(tolerance > 0.0, "steering.tolerance must be positive, got {}", tolerance);
  }
};

/// \brief Eq 9: n I A'' + n C A' + K_st (n A − δ) = F_d r / n, with eq 10:
/// δ = 2 T_SA / K_st + n A, where 2 T_SA is the summed aligning torque of the front tires.
class PaperSteering {
public:
  static constexpr const char* name = "paper";

  PaperSteering() = default;
  explicit PaperSteering(const PaperSteeringParams& p) : p_(p) { p_.validate(); }

  /// Solves δ − n A − T(δ)/K_st = 0 by a secant iteration started at `guess` (the previous
  /// solution, or the rigid value n A).
  /// g'(δ) = 1 − T'(δ)/K_st ≥ 1 because the aligning torque falls as δ (and the front slip)
  /// grows in the tire's working range, so the root is unique and the iteration converges
  /// in a handful of steps; a failure to converge is reported, never hidden.
  template <class FrontTorque>
  double front_wheel_angle(double A, FrontTorque&& front_torque, double guess) const {
    const double rigid = p_.ratio_inverse * A;
    auto residual = [&](double delta) { return delta - rigid - front_torque(delta) / p_.stiffness; };
    double d0 = guess;
    double g0 = residual(d0);
    double d1 = d0 - g0; // first secant point: a Newton step with g' ≈ 1
    for (int it = 0; it < 60; ++it) {
      if (std::abs(d1 - d0) <= p_.tolerance) return d1;
      const double g1 = residual(d1);
      if (g1 == 0.0 || g1 == g0) return d1;
      const double d2 = d1 - g1 * (d1 - d0) / (g1 - g0);
      d0 = d1;
      g0 = g1;
      d1 = d2;
    }
    CROSSWIND_REQUIRE(false, "steering: the implicit front-wheel angle (eq 10) did not converge at A = {} rad", A);
    return d1;
  }

  /// Eq 9 solved for d²A/dt²; K_st (n A − δ) = −T by eq 10.
  double wheel_acceleration(double /*A*/, double dA, double Fd, double front_torque) const {
    const double n = p_.ratio_inverse;
    return (Fd * p_.wheel_radius / n + front_torque - n * p_.damping * dA) / (n * p_.inertia);
  }

  const PaperSteeringParams& params() const { return p_; }

private:
  PaperSteeringParams p_{};
};

} // namespace crosswind::vehicle::steering
