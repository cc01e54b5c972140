#pragma once
/// \file yaw_sweep.hpp
/// \brief From the loads of a steady yawed body to what the quasi-steady providers read:
/// the coefficients Cs, Cym of eqs 11–12 at one yaw angle, and the side-force density along
/// the body as the strip-theory table (strip_theory.hpp). Used by examples/yaw_sweep.
///
/// Coefficients: the inverse of quasi_steady_loads (quasi_steady.hpp). With q = ½ρV_R²,
///   Fw = q S Cs,   Mw = σ q S L Cym + x_ref Fw   ⇒   Cs = Fw/(qS),  Cym = (Mw − x_ref Fw)/(σ qSL),
/// Fw the body-axis side force (+ towards the body's +y), Mw the yaw moment about the CG.
///
/// Density: the lateral force of N equal slices along s = distance from the nose, slice i
/// over [iΔs, (i+1)Δs], Δs = ℓ/N, becomes f_i = F_i / (Δs ΣF) at the slice midpoints, held
/// from the first and last midpoints to s = 0 and s = ℓ (the table's nodes must span the
/// body). The trapezoidal integral over those nodes — the loader's rule — then equals the
/// midpoint sum Δs Σ f_i = 1, and each slice keeps its share of the force to within the
/// linear interpolation between neighbouring midpoints. It is rescaled once more against
/// round-off.

#include <string>
#include <vector>

#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/strip_theory.hpp>
#include <crosswind/core/error.hpp>

namespace crosswind::aero {

/// Cs and Cym at one yaw angle.
struct SweepCoefficients {
  double Cs = 0.0;
  double Cym = 0.0;
};

/// \brief Cs, Cym from the body-axis side force Fw [N] and the yaw moment about the CG Mw
/// [N m] in a stream of speed V_R [m/s], under p's reference values and moment reading.
inline SweepCoefficients sweep_coefficients(const QuasiSteadyParams& p, double VR, double Fw, double Mw) {
  CROSSWIND_REQUIRE(VR > 0.0, "yaw sweep: the relative speed must be positive, got {} m/s", VR);
  const double qS = 0.5 * p.rho * VR * VR * p.S;
  return {Fw / qS, (Mw - p.x_moment_ref * Fw) / (p.moment_sign * qS * p.L)};
}

/// \brief One β row of the strip-theory table from the lateral force per slice, nose first.
/// \param slice_force F_i [N] of N >= 2 equal slices over the body length
/// \param length the body length ℓ [m]
/// \param s nodes out: 0, the N midpoints, ℓ
/// \param f density out [1/m], trapezoidal integral 1
/// \return false (s, f untouched) when ΣF_i <= 0: no shape to normalise
inline bool side_force_density(const std::vector<double>& slice_force, double length, std::vector<double>& s,
                               std::vector<double>& f) {
  const std::size_t n = slice_force.size();
  CROSSWIND_REQUIRE(n >= 2 && length > 0.0, "yaw sweep: a density needs >= 2 slices and a positive length (got {}, {} m)",
                    n, length);
  double total = 0.0;
  for (const double x : slice_force) total += x;
  if (!(total > 0.0)) return false;
  const double ds = length / static_cast<double>(n);
  s.assign(1, 0.0);
  f.assign(1, slice_force.front() / (ds * total));
  for (std::size_t i = 0; i < n; ++i) {
    s.push_back((static_cast<double>(i) + 0.5) * ds);
    f.push_back(slice_force[i] / (ds * total));
  }
  s.push_back(length);
  f.push_back(f.back());
  double integral = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) integral += 0.5 * (s[k] - s[k - 1]) * (f[k] + f[k - 1]);
  for (double& v : f) v /= integral;
  return true;
}

} // namespace crosswind::aero
