#pragma once
/// \file taylor_green.hpp
/// \brief The decaying Taylor–Green vortex, an exact solution of the incompressible
/// Navier–Stokes equations, for verification: the initial field and, on a box that is not
/// 2π-periodic, the Dirichlet data of its faces.
///
///   u =  sin x cos y F,   v = −cos x sin y F,   w = 0,
///   p = ¼ (cos 2x + cos 2y) F²,   F = exp(−2 ν t),
/// with x, y in metres (wavenumber 1 m⁻¹) and p the kinematic pressure [m²/s²]. It is
/// periodic with period 2π along x and y and uniform along z.

#include <Kokkos_Core.hpp>

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/boundary/inflow_contract.hpp>

namespace crosswind::flow {

/// \brief The exact Taylor–Green field at any point and time; also an inflow
/// (inflow_contract.hpp) that gives every Dirichlet face the exact velocity.
struct TaylorGreen {
  double nu = 0.0;  ///< kinematic viscosity [m²/s] (>= 0): the decay rate is 2ν

  KOKKOS_INLINE_FUNCTION double decay(double t) const { return math::exp(-2.0 * nu * t); }
  /// Velocity component c (0 u, 1 v, 2 w) at (x, y) and time t [m/s].
  KOKKOS_INLINE_FUNCTION double component(int c, double t, double x, double y) const {
    if (c == 0) return math::sin(x) * math::cos(y) * decay(t);
    if (c == 1) return -math::cos(x) * math::sin(y) * decay(t);
    return 0.0;
  }
  /// Kinematic pressure at (x, y) and time t [m²/s²].
  KOKKOS_INLINE_FUNCTION double pressure(double t, double x, double y) const {
    const double f = decay(t);
    return 0.25 * (math::cos(2.0 * x) + math::cos(2.0 * y)) * f * f;
  }
  KOKKOS_INLINE_FUNCTION double velocity(int, int c, double t, double x, double y, double) const {
    return component(c, t, x, y);
  }
};

static_assert(check_valid_inflow<TaylorGreen>());

} // namespace crosswind::flow
