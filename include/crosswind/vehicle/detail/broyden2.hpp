#pragma once
/// \file broyden2.hpp
/// \brief Broyden's method for two unknowns (the vehicle's a_y and δ relations).

#include <array>

namespace crosswind::vehicle::detail {

/// Solves r(x) = 0 for x in R², where r(x) = F(x) − x for a fixed-point map F, one residual
/// at a time: call step(r(x)) and read the next x. The Jacobian estimate starts at the
/// given one (−I makes the first step the fixed-point step x + r; the estimate a previous,
/// similar solve ended with makes it nearly Newton's) and gets Broyden's rank-one secant
/// update.
struct Broyden2 {
  std::array<double, 2> x;
  std::array<double, 4> J;  // row-major dr/dx estimate
  std::array<double, 2> r_prev{}, dx{};
  bool has_prev = false;
  int steps = 0;

  static constexpr std::array<double, 4> identity_step() { return {-1.0, 0.0, 0.0, -1.0}; }

  explicit Broyden2(const std::array<double, 2>& x0, const std::array<double, 4>& J0 = identity_step())
      : x(x0), J(J0) {}

  void step(const std::array<double, 2>& r) {
    // A residual that grows after the first step means the estimate has gone stale
    // (the residual has a kink, as at a steering end stop): restart from the fixed-point
    // step, which contracts there.
    if (++steps > 1 && r[0] * r[0] + r[1] * r[1] > r_prev[0] * r_prev[0] + r_prev[1] * r_prev[1]) {
      J = identity_step();
      has_prev = false;
    }
    if (has_prev) {
      const double dr0 = r[0] - r_prev[0], dr1 = r[1] - r_prev[1];
      const double q = dx[0] * dx[0] + dx[1] * dx[1];
      if (q > 0.0) {
        const double u0 = (dr0 - (J[0] * dx[0] + J[1] * dx[1])) / q;
        const double u1 = (dr1 - (J[2] * dx[0] + J[3] * dx[1])) / q;
        J[0] += u0 * dx[0];
        J[1] += u0 * dx[1];
        J[2] += u1 * dx[0];
        J[3] += u1 * dx[1];
      }
    }
    const double det = J[0] * J[3] - J[1] * J[2];
    if (det != 0.0) {
      dx[0] = -(J[3] * r[0] - J[1] * r[1]) / det;
      dx[1] = -(-J[2] * r[0] + J[0] * r[1]) / det;
    } else {  // a degenerate estimate: restart from the fixed-point step
      J = identity_step();
      dx = r;
    }
    r_prev = r;
    has_prev = true;
    x[0] += dx[0];
    x[1] += dx[1];
  }
};

} // namespace crosswind::vehicle::detail
