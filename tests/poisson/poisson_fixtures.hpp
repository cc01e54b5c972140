#pragma once
// Helpers of the Poisson tests: host-side filling and comparison of cell fields, grids.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/poisson.hpp>

namespace crosswind::test::poisson {

using Grid = crosswind::grid::RectilinearGrid<>;
using Field = crosswind::grid::Field<double, Grid::memory_space>;
using Fn = std::function<double(double, double, double)>;

/// f(x, y, z) at the interior cell centres; ghosts 0.
inline Field sample(const Grid& grid, const Fn& f, const char* label = "test::poisson::sample") {
  auto field = crosswind::grid::make_field<crosswind::grid::Cell>(grid, label);
  auto h = Kokkos::create_mirror_view(field);
  Kokkos::deep_copy(h, 0.0);
  const int g = grid.ghosts();
  for (int k = 0; k < grid.cells(2); ++k)
    for (int j = 0; j < grid.cells(1); ++j)
      for (int i = 0; i < grid.cells(0); ++i)
        h(i + g, j + g, k + g) = f(grid.axis(0).centre(i), grid.axis(1).centre(j), grid.axis(2).centre(k));
  Kokkos::deep_copy(field, h);
  return field;
}

/// Volume-weighted RMS of a - b over the interior, less its mean when `drop_mean`.
inline double rms_difference(const Grid& grid, const Field& a, const Field& b, bool drop_mean) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  const int g = grid.ghosts();
  auto sum = [&](double shift, int power) {
    double s = 0.0;
    for (int k = 0; k < grid.cells(2); ++k)
      for (int j = 0; j < grid.cells(1); ++j)
        for (int i = 0; i < grid.cells(0); ++i) {
          const double v = grid.axis(0).width(i) * grid.axis(1).width(j) * grid.axis(2).width(k);
          const double d = ha(i + g, j + g, k + g) - hb(i + g, j + g, k + g) - shift;
          s += v * (power == 0 ? 1.0 : (power == 1 ? d : d * d));
        }
    return s;
  };
  const double volume = sum(0.0, 0);
  const double mean = drop_mean ? sum(0.0, 1) / volume : 0.0;
  return std::sqrt(sum(mean, 2) / volume);
}

/// Largest |a| over the interior.
inline double max_abs(const Grid& grid, const Field& a) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  const int g = grid.ghosts();
  double m = 0.0;
  for (int k = 0; k < grid.cells(2); ++k)
    for (int j = 0; j < grid.cells(1); ++j)
      for (int i = 0; i < grid.cells(0); ++i) m = std::max(m, std::abs(h(i + g, j + g, k + g)));
  return m;
}

/// Seconds of wall time since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A deterministic pseudo-random value in [-0.5, 0.5) at (x, y, z) (a hash, not a field).
inline double noise(double x, double y, double z) {
  const double s = std::sin(12.9898 * x + 78.233 * y + 37.719 * z) * 43758.5453;
  return s - std::floor(s) - 0.5;
}

/// Largest cell aspect ratio (longest over shortest width) of the grid.
inline double max_aspect_ratio(const Grid& grid) {
  double worst = 1.0;
  for (int k = 0; k < grid.cells(2); ++k)
    for (int j = 0; j < grid.cells(1); ++j)
      for (int i = 0; i < grid.cells(0); ++i) {
        const double h[3] = {grid.axis(0).width(i), grid.axis(1).width(j), grid.axis(2).width(k)};
        worst = std::max(worst, std::max({h[0], h[1], h[2]}) / std::min({h[0], h[1], h[2]}));
      }
  return worst;
}

} // namespace crosswind::test::poisson
