#pragma once
/// \file quasi_steady.hpp
/// \brief Quasi-steady aerodynamics (paper eqs 11–14): the loads of the steady yaw sweep
/// at the instantaneous relative wind seen at the centre of gravity.
///
///   Fw = ½ ρ S V_R² Cs(β),   Mw_ref = σ ½ ρ S L V_R² Cym(β),   Mw = Mw_ref + x_ref·Fw,
/// with β in degrees inside the polynomials, σ = moment_sign and x_ref = x_moment_ref.

#include <cmath>

#include <crosswind/aero/aero_contract.hpp>
#include <crosswind/aero/odd_polynomial.hpp>
#include <crosswind/aero/relative_wind.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::aero {

/// \brief Parameters shared by the quasi-steady providers (case-file table [aero]).
struct QuasiSteadyParams {
  double rho = 1.2;              ///< air density [kg/m³] (aero.rho)
  double S = 8.5;                ///< frontal area, reference area of eqs 11, 12 [m²] (aero.frontal_area)
  double L = 6.5;                ///< reference length of eq 12, the wheelbase [m] (aero.reference_length)
  OddPolynomial Cs = OddPolynomial::paper_side_force();  ///< side-force coefficient, β in deg (aero.cs)
  OddPolynomial Cym = OddPolynomial::paper_yaw_moment(); ///< yaw-moment coefficient, β in deg (aero.cym)
  /// Sign σ of eq 12 in our axes [-] (aero.moment_sign): +1, the literal reading, makes a
  /// positive Cym turn the nose towards +y (downwind when the wind blows to +y); −1 makes a
  /// positive Cym turn the nose into the wind.
  double moment_sign = 1.0;
  /// Body-x position, relative to the CG and + forward, of the point eq 12's moment is taken
  /// about [m] (aero.x_moment_ref): 0 reads it as the CG; mid-wheelbase is its body x.
  double x_moment_ref = 0.0;
  /// Largest |β| at which the coefficients hold [deg] (aero.beta_limit): the paper's
  /// polynomials are fitted on 0–45° and diverge beyond (Cs(90°) = −13). Past the limit
  /// the coefficients keep their value at the limit, with the sign of β: a truck that has
  /// turned across the wind is outside what eqs 13, 14 describe, and this keeps its loads
  /// bounded instead of letting an extrapolated polynomial feed energy in.
  double beta_limit_deg = 45.0;

  /// β [deg] limited to ±beta_limit_deg, at which Cs and Cym are evaluated.
  KOKKOS_INLINE_FUNCTION double coefficient_angle(double beta_deg) const {
    return math::clamp(beta_deg, -beta_limit_deg, beta_limit_deg);
  }
};

/// \brief Throws crosswind::Error naming the case-file key of the first bad parameter.
inline void validate(const QuasiSteadyParams& p) {
  CROSSWIND_REQUIRE(std::isfinite(p.rho) && p.rho > 0.0, "aero.rho must be positive, got {} kg/m^3", p.rho);
  CROSSWIND_REQUIRE(std::isfinite(p.S) && p.S > 0.0, "aero.frontal_area must be positive, got {} m^2", p.S);
  CROSSWIND_REQUIRE(std::isfinite(p.L) && p.L > 0.0, "aero.reference_length must be positive, got {} m", p.L);
  CROSSWIND_REQUIRE(p.moment_sign == 1.0 || p.moment_sign == -1.0, "aero.moment_sign must be +1 or -1, got {}",
                    p.moment_sign);
  CROSSWIND_REQUIRE(std::isfinite(p.x_moment_ref), "aero.x_moment_ref must be finite, got {} m", p.x_moment_ref);
  CROSSWIND_REQUIRE(p.beta_limit_deg > 0.0 && p.beta_limit_deg <= 180.0,
                    "aero.beta_limit must lie in (0, 180] degrees, got {}", p.beta_limit_deg);
  CROSSWIND_REQUIRE(p.Cs.terms() > 0, "aero.cs must hold at least one coefficient");
  CROSSWIND_REQUIRE(p.Cym.terms() > 0, "aero.cym must hold at least one coefficient");
  for (int k = 1; k <= p.Cs.degree(); k += 2)
    CROSSWIND_REQUIRE(std::isfinite(p.Cs.coefficient(k)), "aero.cs coefficient of beta^{} is not finite", k);
  for (int k = 1; k <= p.Cym.degree(); k += 2)
    CROSSWIND_REQUIRE(std::isfinite(p.Cym.coefficient(k)), "aero.cym coefficient of beta^{} is not finite", k);
}

/// Degrees per radian: the polynomials take β in degrees, AeroLoads carries radians.
inline constexpr double deg_per_rad = 180.0 / math::pi;

/// \brief Eqs 11, 12 and the transfer of the moment to the CG, for one relative wind.
/// \param p coefficients and reference quantities
/// \param w relative wind at the CG
/// \param Vcw crosswind at the CG, reported for output [m/s]
KOKKOS_INLINE_FUNCTION AeroLoads quasi_steady_loads(const QuasiSteadyParams& p, const RelativeWind& w, double Vcw) {
  const double qS = 0.5 * p.rho * p.S * w.VR * w.VR;
  const double beta_deg = p.coefficient_angle(w.beta * deg_per_rad);
  AeroLoads out;
  out.Fw = qS * p.Cs(beta_deg);
  out.Mw = p.moment_sign * qS * p.L * p.Cym(beta_deg) + p.x_moment_ref * out.Fw;
  out.beta = w.beta;
  out.VR = w.VR;
  out.Vcw = Vcw;
  return out;
}

/// \brief Quasi-steady provider: eqs 11–14 with the wind sampled at the CG's ground
/// position and the vehicle's own motion (U, V, ψ) in the relative wind.
class QuasiSteady {
public:
  static constexpr const char* name = "quasi_steady";

  /// \param params coefficients and reference quantities (validated)
  /// \param band the ground-fixed crosswind
  QuasiSteady(const QuasiSteadyParams& params, const wind::CrosswindBand& band) : p_(params), band_(band) {
    validate(p_);
  }

  /// \brief Loads for the kinematics k; the yaw rate does not enter (the CG has no r-induced velocity).
  AeroLoads evaluate(const BodyKinematics& k) const {
    const double Vcw = band_(k.X, k.t);
    return quasi_steady_loads(p_, relative_wind(Vcw, math::sin(k.psi), math::cos(k.psi), k.U, k.V), Vcw);
  }

  const QuasiSteadyParams& params() const { return p_; }

private:
  QuasiSteadyParams p_;
  wind::CrosswindBand band_;
};

static_assert(check_valid_aero_provider<QuasiSteady>());

} // namespace crosswind::aero
