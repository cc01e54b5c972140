#pragma once
/// \file crosswind_band.hpp
/// \brief The ground-fixed crosswind of the paper: a band across the track where the wind
/// blows perpendicular to it (paper Fig 3: 50.3 m wide, up to 25.1 m/s).
///
/// The band is fixed in the ground frame; a vehicle (or an inflow boundary face) samples
/// it at its own ground position. The edges ramp with a half-cosine over `rise_length`,
/// centred on the nominal edges, so `width` is the distance between the half-amplitude
/// points whatever the rise length; rise_length = 0 gives the paper's ideal step.

#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::wind {

/// Parameters of the crosswind band (all from the case file, table [gust]).
struct CrosswindBandParams {
  double x_start = 60.0;     ///< ground X of the upstream edge's half-amplitude point [m]
  double width = 50.3;       ///< distance between the half-amplitude points [m] (paper: 50.3)
  double peak_speed = 25.1;  ///< wind speed on the plateau [m/s] (paper: 25.1)
  double rise_length = 2.0;  ///< length of each half-cosine edge ramp [m] (0: ideal step)
  double direction = 1.0;    ///< +1: the wind blows towards +Y (comes from -Y); -1: towards -Y
};

/// \brief Crosswind velocity (ground Y component) at a ground position and time.
///
/// Trivially copyable, usable inside Kokkos kernels (the gust inflow samples it per face).
class CrosswindBand {
public:
  CrosswindBand() = default;
  explicit CrosswindBand(const CrosswindBandParams& p) : p_(p) {
    CROSSWIND_REQUIRE(p.width > 0.0, "gust.width must be positive, got {} m", p.width);
    CROSSWIND_REQUIRE(p.rise_length >= 0.0 && p.rise_length <= p.width,
                      "gust.rise_length must lie in [0, gust.width = {}], got {} m", p.width, p.rise_length);
    CROSSWIND_REQUIRE(p.direction == 1.0 || p.direction == -1.0,
                      "gust.direction must be +1 or -1, got {}", p.direction);
    CROSSWIND_REQUIRE(p.peak_speed >= 0.0, "gust.peak_speed must be >= 0, got {} m/s", p.peak_speed);
  }

  /// Ground-Y velocity of the wind at ground abscissa X [m] and time t [s] (steady band: t unused).
  KOKKOS_INLINE_FUNCTION double operator()(double X, double /*t*/ = 0.0) const {
    return p_.direction * p_.peak_speed * profile(X);
  }

  /// Shape of the band in [0, 1] at ground abscissa X.
  KOKKOS_INLINE_FUNCTION double profile(double X) const {
    const double up = edge(X - p_.x_start);
    const double down = edge(p_.x_start + p_.width - X);
    return up < down ? up : down;
  }

  const CrosswindBandParams& params() const { return p_; }

private:
  // 0 upstream of an edge, 1 downstream, half-cosine over the rise length, 1/2 at the edge.
  KOKKOS_INLINE_FUNCTION double edge(double s) const {
    const double h = 0.5 * p_.rise_length;
    if (s <= -h) return s < 0.0 || h > 0.0 ? 0.0 : 0.5;
    if (s >= h) return h > 0.0 || s > 0.0 ? 1.0 : 0.5;
    return 0.5 * (1.0 + math::sin(0.5 * math::pi * s / h));
  }

  CrosswindBandParams p_{};
};

} // namespace crosswind::wind
