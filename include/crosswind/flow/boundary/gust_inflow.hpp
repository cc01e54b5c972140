#pragma once
/// \file gust_inflow.hpp
/// \brief The paper's inflow for a truck in a crosswind band: on every Dirichlet face, the
/// velocity of still air relative to a grid that travels with the truck, plus the band's
/// crosswind at the face's ground position (inflow_contract.hpp).
///
/// The grid's origin sits at the ground point (X_o, Y_o) at time t_o and moves at the
/// ground velocity V = (V_x, V_y); its axes are the ground's turned by the frame yaw ψ_o
/// (0 for the mesh-motion policies that only translate the grid, motion/), turning at the
/// rate Ω; all held over a flow step (the provider refreshes them every step). At time t the
/// frame's yaw is ψ(t) = ψ_o + Ω (t − t_o) and a grid point x = (x, y) lies at the ground
/// position (X_o, Y_o) + V (t − t_o) + R(ψ(t)) x, R the rotation by ψ. The air there moves,
/// relative to the grid and in its axes, at
///   (u, v) = R(ψ(t))ᵀ (0, w_cw(X)) − R(ψ_o)ᵀ V − Ω ẑ × x,   w = 0,
/// w_cw the band's ground-Y wind (wind/crosswind_band.hpp) at the point's ground X. The
/// frame's own velocity is held in frame axes over the step (R(ψ_o)ᵀ V: a vehicle that
/// turns carries its velocity round with it; holding it in ground axes while the axes turn
/// would put a saw-tooth of Ω Δt |V| per step into the boundary velocity). With ψ_o = Ω = 0
/// this is the translating grid: X = X_o + V_x (t − t_o) + x, u = −V_x, v = w_cw(X) − V_y,
/// and the code takes that branch, so the translating policies' arithmetic is unchanged.
/// Only the ground X of a point matters (the band is uniform along Y), so Y_o is not kept.
/// The band is fixed on the ground, so in the grid it travels at −V_x: the crosswind enters
/// through the inlet and the side planes at the instant the truck's frame reaches it, and
/// the flow carries it downstream (paper, "Computational domain": "the combined velocity profile convects with
/// the streamwise velocity").
///
/// `smoothing` > 0 averages the band over that length along X around each point (8 points
/// across it). Why: a boundary face takes the velocity at its centre, so on faces longer than
/// the band's edge ramp the whole face switches at once as the edge passes, face after face,
/// and the flow answers each switch with a pressure pulse that reaches the body (±1 kN on the
/// truck at 1.8 m faces, at the face-passing frequency). Averaged over two face lengths, the
/// ramps of neighbouring faces overlap and the inflow changes smoothly; the edge is then as
/// sharp as the grid can carry anyway. The band's integral over X is unchanged.

#include <Kokkos_Core.hpp>

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/boundary/inflow_contract.hpp>
#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::flow {

/// \brief Still air plus a crosswind band, seen from a grid moving (and turning) over the ground.
struct GustInflow {
  wind::CrosswindBand band{};  ///< the ground-fixed crosswind
  double X_origin = 0.0;       ///< ground X of the grid origin at t_origin [m]
  double t_origin = 0.0;       ///< [s]
  double Vx = 0.0;             ///< ground velocity of the grid along X [m/s]
  double Vy = 0.0;             ///< ground velocity of the grid along Y [m/s]
  double frame_yaw = 0.0;       ///< ψ_o: yaw of the grid axes over the ground at t_origin [rad]
  double frame_yaw_rate = 0.0;  ///< Ω: their rate [rad/s]
  bool frozen = false;         ///< true: the grid does not advance over the ground nor turn (a spin-up)
  double smoothing = 0.0;      ///< length along X the band is averaged over [m] (0: none)

  /// Ground X of the grid abscissa x at time t, for a frame that does not turn [m].
  KOKKOS_INLINE_FUNCTION double ground_X(double t, double x) const {
    return X_origin + (frozen ? 0.0 : Vx * (t - t_origin)) + x;
  }

  /// The frame's yaw at time t [rad].
  KOKKOS_INLINE_FUNCTION double yaw_at(double t) const {
    return frame_yaw + (frozen ? 0.0 : frame_yaw_rate * (t - t_origin));
  }

  /// Ground X of the grid point (x, y) at time t [m].
  KOKKOS_INLINE_FUNCTION double ground_X(double t, double x, double y) const {
    if (frame_yaw == 0.0 && frame_yaw_rate == 0.0) return ground_X(t, x);
    const double yaw = yaw_at(t);
    return ground_X(t, 0.0) + math::cos(yaw) * x - math::sin(yaw) * y;
  }

  KOKKOS_INLINE_FUNCTION double velocity(int, int component, double t, double x, double y, double) const {
    if (component == 2) return 0.0;
    if (frame_yaw == 0.0 && frame_yaw_rate == 0.0) {
      if (component == 0) return -Vx;
      return crosswind_at(ground_X(t, x)) - Vy;
    }
    const double yaw = yaw_at(t), c = math::cos(yaw), s = math::sin(yaw);
    const double c0 = math::cos(frame_yaw), s0 = math::sin(frame_yaw);
    const double wind = crosswind_at(ground_X(t, 0.0) + c * x - s * y);
    // R(ψ)ᵀ (0, w) − R(ψ_o)ᵀ V − Ω ẑ × x, with R(ψ)ᵀ (a, b) = (c a + s b, −s a + c b), ẑ × x = (−y, x).
    if (component == 0) return s * wind - (c0 * Vx + s0 * Vy) + frame_yaw_rate * y;
    return c * wind - (-s0 * Vx + c0 * Vy) - frame_yaw_rate * x;
  }

  /// The band's wind at ground X, averaged over `smoothing` [m/s].
  KOKKOS_INLINE_FUNCTION double crosswind_at(double X) const {
    if (smoothing <= 0.0) return band(X);
    double sum = 0.0;
    for (int q = 0; q < 8; ++q) sum += band(X + smoothing * ((q + 0.5) / 8.0 - 0.5));
    return sum / 8.0;
  }
};

static_assert(check_valid_inflow<GustInflow>());

} // namespace crosswind::flow
