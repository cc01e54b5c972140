#pragma once
/// \file bracketed_root.hpp
/// \brief A root finder that cannot diverge: bracket expansion, then the Illinois variant
/// of regula falsi. The vehicle's fallback when its fast iteration fails.

#include <cmath>

#include <crosswind/core/error.hpp>

namespace crosswind::vehicle::detail {

/// Root of f near x0 (f continuous). `step` is the first bracket half-width; `tolerance`
/// the bracket width (or |f|) at which to stop. Throws crosswind::Error naming `what`.
template <class F>
double bracketed_root(F&& f, double x0, double step, double tolerance, const char* what) {
  double a = x0, fa = f(a);
  if (fa == 0.0) return a;
  // Expand away from x0 in the direction f points to (f(x) = F(x) - x style residuals
  // decrease through their root), doubling until the sign changes.
  double b = x0 + (fa > 0.0 ? step : -step), fb = f(b);
  for (int k = 0; fa * fb > 0.0; ++k) {
    CROSSWIND_REQUIRE(k < 80, "vehicle: no root of the {} relation found near {}", what, x0);
    a = b;
    fa = fb;
    step *= 2.0;
    b = x0 + (fa > 0.0 ? step : -step);
    fb = f(b);
  }
  int side = 0;
  for (int k = 0; k < 200; ++k) {
    const double c = (a * fb - b * fa) / (fb - fa);
    const double fc = f(c);
    if (fc == 0.0 || std::abs(b - a) <= tolerance) return c;
    if (fc * fb < 0.0) {
      a = b;
      fa = fb;
      side = 0;
    } else if (side == 1) {
      fa *= 0.5;  // Illinois: halve the stale end so the bracket shrinks from both sides
    } else {
      side = 1;
    }
    b = c;
    fb = fc;
  }
  CROSSWIND_REQUIRE(false, "vehicle: the {} relation did not converge near {}", what, x0);
  return b;
}

} // namespace crosswind::vehicle::detail
