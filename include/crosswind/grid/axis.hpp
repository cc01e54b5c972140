#pragma once
/// \file axis.hpp
/// \brief One axis of a rectilinear grid: its node coordinates, uniform, clustered around a
/// band with a tanh density, or given by the user.

#include <cmath>
#include <string>
#include <vector>

#include <crosswind/core/error.hpp>

namespace crosswind::grid {

/// \brief Node coordinates x_0 < x_1 < … < x_n of n cells along one axis [m].
///
/// Host-side description; RectilinearGrid copies what kernels need into Views.
class Axis {
public:
  /// n equal cells on [lo, hi].
  static Axis uniform(double lo, double hi, int cells) {
    check_range(lo, hi, cells);
    std::vector<double> x(static_cast<std::size_t>(cells) + 1);
    for (int i = 0; i <= cells; ++i) x[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / cells;
    x.back() = hi;
    return Axis(std::move(x));
  }

  /// \brief n cells on [lo, hi], clustered around the band [band_lo, band_hi].
  ///
  /// The node density (cells per metre) is ρ(x) = 1 + (ratio − 1) g(x) with
  /// g(x) = ½ [tanh((x − band_lo)/w) − tanh((x − band_hi)/w)], so cells inside the band
  /// are about `ratio` times smaller than far from it, and the transition has width w.
  /// Node i sits where ∫ρ reaches i/n of its total; ∫ρ is closed-form (log cosh), so the
  /// stretching is smooth (every derivative continuous), which keeps the second order of
  /// the schemes on it.
  /// \param ratio far-field to band cell-size ratio (>= 1)
  /// \param transition width w of the tanh transition [m] (> 0)
  static Axis clustered(double lo, double hi, int cells, double band_lo, double band_hi, double ratio,
                        double transition) {
    check_range(lo, hi, cells);
    CROSSWIND_REQUIRE(band_lo < band_hi, "grid axis: band [{}, {}] is empty", band_lo, band_hi);
    CROSSWIND_REQUIRE(ratio >= 1.0, "grid axis: clustering ratio must be >= 1, got {}", ratio);
    CROSSWIND_REQUIRE(transition > 0.0, "grid axis: transition width must be positive, got {} m", transition);
    auto log_cosh = [](double z) {
      const double a = std::abs(z);
      return a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0);
    };
    const double w = transition, c = 0.5 * (ratio - 1.0) * w;
    auto cumulative = [&](double x) {
      return x + c * (log_cosh((x - band_lo) / w) - log_cosh((x - band_hi) / w));
    };
    const double F0 = cumulative(lo), F1 = cumulative(hi);
    std::vector<double> x(static_cast<std::size_t>(cells) + 1);
    x.front() = lo;
    x.back() = hi;
    for (int i = 1; i < cells; ++i) {
      // ∫ρ is strictly increasing: bisection on [lo, hi] to round-off.
      const double target = F0 + (F1 - F0) * i / cells;
      double a = lo, b = hi;
      for (int it = 0; it < 200 && b - a > 1e-15 * (hi - lo); ++it) {
        const double m = 0.5 * (a + b);
        (cumulative(m) < target ? a : b) = m;
      }
      x[static_cast<std::size_t>(i)] = 0.5 * (a + b);
    }
    return Axis(std::move(x));
  }

  /// Nodes given by the user; they must increase strictly.
  static Axis from_nodes(std::vector<double> nodes) {
    CROSSWIND_REQUIRE(nodes.size() >= 2, "grid axis: at least 2 nodes are needed, got {}", nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
      CROSSWIND_REQUIRE(std::isfinite(nodes[i]), "grid axis: node {} is not finite", i);
    for (std::size_t i = 1; i < nodes.size(); ++i)
      CROSSWIND_REQUIRE(nodes[i] > nodes[i - 1], "grid axis: node {} ({}) does not exceed node {} ({})", i, nodes[i],
                        i - 1, nodes[i - 1]);
    return Axis(std::move(nodes));
  }

  int cells() const { return static_cast<int>(x_.size()) - 1; }
  double node(int i) const { return x_[static_cast<std::size_t>(i)]; }
  double centre(int i) const { return 0.5 * (node(i) + node(i + 1)); }
  double width(int i) const { return node(i + 1) - node(i); }
  double lo() const { return x_.front(); }
  double hi() const { return x_.back(); }
  double length() const { return hi() - lo(); }
  const std::vector<double>& nodes() const { return x_; }

  /// Narrowest and widest cell [m].
  /// Cells whose centre lies in [a, b]: the resolution of a body spanning it.
  int cells_within(double a, double b) const {
    int n = 0;
    for (int i = 0; i < cells(); ++i) n += centre(i) >= a && centre(i) <= b;
    return n;
  }
  double min_width() const {
    double w = width(0);
    for (int i = 1; i < cells(); ++i) w = std::min(w, width(i));
    return w;
  }
  double max_width() const {
    double w = width(0);
    for (int i = 1; i < cells(); ++i) w = std::max(w, width(i));
    return w;
  }

  /// Largest ratio of neighbouring cell widths (>= 1): how abruptly the spacing changes.
  double max_growth() const {
    double g = 1.0;
    for (int i = 1; i < cells(); ++i) {
      const double r = width(i) / width(i - 1);
      g = std::max(g, std::max(r, 1.0 / r));
    }
    return g;
  }

private:
  explicit Axis(std::vector<double> x) : x_(std::move(x)) {}
  static void check_range(double lo, double hi, int cells) {
    CROSSWIND_REQUIRE(std::isfinite(lo) && std::isfinite(hi) && lo < hi, "grid axis: [{}, {}] is not an interval",
                      lo, hi);
    CROSSWIND_REQUIRE(cells >= 1, "grid axis: cell count must be >= 1, got {}", cells);
  }

  std::vector<double> x_;
};

} // namespace crosswind::grid
