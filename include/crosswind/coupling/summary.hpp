#pragma once
/// \file summary.hpp
/// \brief Extremes of a truck gust run: what the paper's figures are read for.

#include <cmath>


namespace crosswind::coupling {

/// A value and the time it occurred.
struct Extreme {
  double value = 0.0;
  double t = 0.0;
  bool set = false;
};

/// Running extremes over the recorded samples of one variant.
struct RunSummary {
  Extreme max_abs_Y, max_psi, min_psi, peak_Fw, peak_Mw, trough_Mw;
  double driver_start = -1.0; ///< time the driver first acted [s]; < 0 if it never did
  double spin_out = -1.0;     ///< time the run stopped because the truck spun out [s]; < 0 if it did not

  void add(double t, double Y, double psi, double Fw, double Mw) {
    keep_if(max_abs_Y, t, std::abs(Y), std::abs(Y) > max_abs_Y.value);
    keep_if(max_psi, t, psi, psi > max_psi.value);
    keep_if(min_psi, t, psi, psi < min_psi.value);
    keep_if(peak_Fw, t, Fw, std::abs(Fw) > std::abs(peak_Fw.value));
    keep_if(peak_Mw, t, Mw, Mw > peak_Mw.value);
    keep_if(trough_Mw, t, Mw, Mw < trough_Mw.value);
  }

private:
  static void keep_if(Extreme& e, double t, double v, bool better) {
    if (e.set && !better) return;
    e = Extreme{v, t, true};
  }
};

} // namespace crosswind::coupling
