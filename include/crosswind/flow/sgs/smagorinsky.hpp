#pragma once
/// \file smagorinsky.hpp
/// \brief The Smagorinsky model with a wall-damping policy (eqs 3, 4):
///   ν_t = (C_s f_d Δ)² sqrt(2 S_ij S_ij),  C_s = 0.15,  Δ = (Δx Δy Δz)^(1/3),
/// and the damping policies `NoDamping` (f_d = 1) and `VanDriest` (f_d = 1 − exp(−y⁺/A⁺),
/// A⁺ = 26).
///
/// Friction velocity of VanDriest. y⁺ = y u_τ/ν needs u_τ, which is estimated locally from
/// the cell-centre speed |U| and the wall distance y by the law of the wall, walls at rest
/// in the grid frame (the truck in its own frame; the paper's ground is free slip):
///   - viscous sublayer, u_τ = sqrt(ν |U| / y), when that gives y⁺ = sqrt(|U| y/ν) <= 11;
///   - otherwise the log law |U|/u_τ = ln(y u_τ/ν)/κ + B (κ = 0.41, B = 5.2), solved by
///     8 fixed-point iterations from the sublayer estimate (the map contracts strongly:
///     its derivative is 1/(κ |U|/u_τ) < 0.25 there).
/// For u = S·y this gives exactly u_τ = sqrt(ν S) in the sublayer, the wall shear stress.
///
/// Shortcut. Above the sublayer every iterate of the log law has u_τ above the sublayer
/// estimate (the law's right side ln(y⁺)/κ + B is far below the sublayer y⁺_s = sqrt(|U| y/ν)
/// once that exceeds 11), so y⁺ > y⁺_s. When y⁺_s > 40 A⁺, exp(−y⁺/A⁺) < e⁻⁴⁰ < 2⁻⁵⁵ and
/// 1 − exp(−y⁺/A⁺) rounds to 1 in double (and float): f_d = 1 is returned without the eight
/// logarithms, bit for bit what they would give. Around a truck at highway speed that is
/// every cell farther than about 0.5 m from the body, most of the grid.

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/sgs/sgs_contract.hpp>

namespace crosswind::flow::sgs {

/// f_d = 1.
struct NoDamping {
  static constexpr bool needs_wall_distance = false;
  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar factor(const CellState<Scalar>&) const {
    return Scalar(1);
  }
};

/// \brief Parameters of the Van Driest damping.
struct VanDriestParams {
  double nu = 1.5e-5;     ///< kinematic viscosity of the air [m²/s] (> 0)
  double a_plus = 26.0;   ///< damping constant A⁺ [-]
  double kappa = 0.41;    ///< von Kármán constant [-]
  double b = 5.2;         ///< log-law intercept B [-]
};

/// f_d = 1 − exp(−y⁺/A⁺), with u_τ from the law of the wall (see the file comment).
struct VanDriest {
  static constexpr bool needs_wall_distance = true;
  VanDriestParams params{};

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar friction_velocity(Scalar speed, Scalar y) const {
    const Scalar nu = static_cast<Scalar>(params.nu);
    Scalar ut = math::sqrt(nu * speed / y);
    if (ut * y / nu <= Scalar(11)) return ut;
    for (int it = 0; it < 8; ++it)
      ut = speed / (math::log(y * ut / nu) / static_cast<Scalar>(params.kappa) + static_cast<Scalar>(params.b));
    return ut;
  }

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar factor(const CellState<Scalar>& s) const {
    const Scalar speed = math::sqrt(s.velocity[0] * s.velocity[0] + s.velocity[1] * s.velocity[1] +
                                    s.velocity[2] * s.velocity[2]);
    const Scalar y = s.wall_distance;
    if (!(y > Scalar(0)) || !(speed > Scalar(0))) return Scalar(0);  // at the wall, or u_τ = 0
    // Far from the wall f_d is 1 to the last bit: skip the log law (file comment).
    const Scalar a_plus = static_cast<Scalar>(params.a_plus);
    if (math::sqrt(speed * y / static_cast<Scalar>(params.nu)) > Scalar(40) * a_plus) return Scalar(1);
    const Scalar yplus = y * friction_velocity(speed, y) / static_cast<Scalar>(params.nu);
    return Scalar(1) - math::exp(-yplus / a_plus);
  }
};

/// \tparam Damping wall-damping policy (NoDamping, VanDriest)
template <class Damping = NoDamping>
struct Smagorinsky {
  static_assert(check_valid_wall_damping<Damping>());
  static constexpr const char* name = "smagorinsky";
  static constexpr bool needs_wall_distance = Damping::needs_wall_distance;

  double cs = 0.15;    ///< C_s [-], the paper's value for external flows
  Damping damping{};

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar nu_t(const CellState<Scalar>& s) const {
    const Scalar l = static_cast<Scalar>(cs) * damping.factor(s) * s.delta;
    return l * l * math::sqrt(Scalar(2) * strain_rate_squared(s));
  }
};

} // namespace crosswind::flow::sgs
