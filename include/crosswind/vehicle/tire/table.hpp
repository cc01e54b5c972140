#pragma once
/// \file table.hpp
/// \brief `Table`: a tire "database" — bilinear interpolation of Fy and Mz over a load ×
/// slip-angle grid read from CSV, as the paper's tire model does.
///
/// CSV format: a header `Fz,alpha,Fy,Mz` (column order free, extra columns ignored, '#'
/// lines are comments), units N, rad, N, N·m, values for a LEFT tire in the crosswind
/// convention (tire_contract.hpp). The rows form a full rectangular grid: every distinct Fz
/// with every distinct alpha, exactly once, in any order; at least 2 values per axis; the
/// axes need not be uniform.
///
/// Outside the grid:
/// - alpha beyond the table is clamped to its first/last value (the tire is taken as
///   saturated: Fy and Mz stay at their edge values);
/// - Fz above the largest load is clamped to it;
/// - Fz below the smallest load Fz_min > 0 uses the Fz_min row scaled by Fz/Fz_min, so the
///   force falls linearly to 0 at Fz = 0; Fz <= 0 gives {0, 0} (wheel lifted).
/// The right tire is the mirror image of the left one.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>
#include <crosswind/io/csv.hpp>
#include <crosswind/vehicle/tire/tire_contract.hpp>

namespace crosswind::vehicle::tire {

namespace detail {

/// A strictly increasing grid axis; cell lookup is O(1) when the nodes are uniform (to
/// print precision), a binary search otherwise.
class TableAxis {
public:
  TableAxis() = default;
  explicit TableAxis(std::vector<double> nodes) : x_(std::move(nodes)) {
    const std::size_t n = x_.size();
    const double h = (x_.back() - x_.front()) / static_cast<double>(n - 1);
    uniform_ = true;
    for (std::size_t k = 0; k < n && uniform_; ++k)
      uniform_ = std::abs(x_[k] - (x_.front() + static_cast<double>(k) * h)) <= 1e-6 * h;
    inv_step_ = 1.0 / h;
  }

  const std::vector<double>& nodes() const noexcept { return x_; }
  std::size_t size() const noexcept { return x_.size(); }
  double front() const noexcept { return x_.front(); }
  double back() const noexcept { return x_.back(); }
  bool uniform() const noexcept { return uniform_; }

  /// Cell `i` in [0, n-2] and weight `w` of x inside it (x in [front, back]; NaN gives NaN w).
  void locate(double x, std::size_t& i, double& w) const noexcept {
    const std::size_t last_cell = x_.size() - 2;
    if (uniform_) {
      const double t = (x - x_.front()) * inv_step_;
      i = t > 0 ? std::min(static_cast<std::size_t>(t), last_cell) : 0;
      // The nodes are uniform only to print precision: step to the cell that holds x.
      if (x < x_[i] && i > 0) --i;
      else if (x > x_[i + 1] && i < last_cell) ++i;
    } else {
      const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
      i = static_cast<std::size_t>(it - x_.begin()) - 1;
    }
    w = (x - x_[i]) / (x_[i + 1] - x_[i]);
  }

private:
  std::vector<double> x_;
  double inv_step_ = 0;
  bool uniform_ = false;
};

inline std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

} // namespace detail

/// \brief Nodes first, first + step, ..., last [any unit]; (last − first)/step must be an
/// integer to 1e-9. Node k is computed as first + k·step (no accumulated round-off).
inline std::vector<double> uniform_nodes(double first, double last, double step) {
  CROSSWIND_REQUIRE(step > 0 && last > first, "uniform_nodes: need last > first and step > 0, got {}, {}, {}", first,
                    last, step);
  const double cells = (last - first) / step;
  const double n = std::round(cells);
  CROSSWIND_REQUIRE(std::abs(cells - n) <= 1e-9 * std::max(1.0, n),
                    "uniform_nodes: ({} − {})/{} = {} is not a whole number of steps", last, first, step, cells);
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = first + static_cast<double>(k) * step;
  x.back() = last;
  return x;
}

/// \brief Tire model by bilinear lookup in a load × slip-angle table (file documentation).
class Table {
public:
  static constexpr const char* name = "table";

  /// \brief A table from its axes and node values.
  /// \param loads strictly increasing loads Fz >= 0 [N], at least 2.
  /// \param slip_angles strictly increasing slip angles [rad], at least 2.
  /// \param values left-tire forces at the nodes, index i·slip_angles.size() + j for (loads[i], slip_angles[j]) [N, N·m].
  Table(std::vector<double> loads, std::vector<double> slip_angles, std::vector<TireForces> values)
      : values_(std::move(values)) {
    CROSSWIND_REQUIRE(loads.size() >= 2 && slip_angles.size() >= 2,
                      "tire table needs at least 2 loads and 2 slip angles, got {} and {}", loads.size(),
                      slip_angles.size());
    CROSSWIND_REQUIRE(std::is_sorted(loads.begin(), loads.end()) &&
                          std::adjacent_find(loads.begin(), loads.end()) == loads.end(),
                      "tire table loads must be strictly increasing");
    CROSSWIND_REQUIRE(std::is_sorted(slip_angles.begin(), slip_angles.end()) &&
                          std::adjacent_find(slip_angles.begin(), slip_angles.end()) == slip_angles.end(),
                      "tire table slip angles must be strictly increasing");
    CROSSWIND_REQUIRE(loads.front() >= 0, "tire table loads must not be negative, the smallest is {} N", loads.front());
    CROSSWIND_REQUIRE(values_.size() == loads.size() * slip_angles.size(),
                      "tire table has {} node values for {} loads × {} slip angles", values_.size(), loads.size(),
                      slip_angles.size());
    for (const TireForces& v : values_)
      CROSSWIND_REQUIRE(std::isfinite(v.Fy) && std::isfinite(v.Mz), "tire table node values must be finite");
    fz_ = detail::TableAxis(std::move(loads));
    alpha_ = detail::TableAxis(std::move(slip_angles));
  }

  /// \brief Reads a table from CSV (format in the file documentation).
  /// \throws crosswind::Error naming the file and the problem: unreadable file, missing
  /// column, non-numeric value, fewer than 2 values on an axis, a missing or duplicate node.
  static Table from_csv(const std::string& path) {
    const io::CsvTable csv = io::CsvTable::read(path);
    std::vector<std::string> missing;
    for (const char* c : {"Fz", "alpha", "Fy", "Mz"})
      if (!csv.has(c)) missing.emplace_back(c);
    CROSSWIND_REQUIRE(missing.empty(), "{}: a tire table needs the columns Fz,alpha,Fy,Mz; missing: {} (found: {})",
                      path, fmt::join(missing, ","), fmt::join(csv.names(), ","));
    const auto& Fz = csv.column("Fz");
    const auto& alpha = csv.column("alpha");
    const auto& Fy = csv.column("Fy");
    const auto& Mz = csv.column("Mz");

    std::vector<double> loads = detail::sorted_unique(Fz);
    std::vector<double> angles = detail::sorted_unique(alpha);
    CROSSWIND_REQUIRE(loads.size() >= 2, "{}: a tire table needs at least 2 distinct loads Fz, it has {}", path,
                      loads.size());
    CROSSWIND_REQUIRE(angles.size() >= 2, "{}: a tire table needs at least 2 distinct slip angles alpha, it has {}",
                      path, angles.size());
    CROSSWIND_REQUIRE(loads.front() >= 0, "{}: negative load Fz = {} N in the tire table", path, loads.front());

    const std::size_t m = angles.size();
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> row_of(loads.size() * m, none);
    std::vector<TireForces> values(loads.size() * m);
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      const auto i = static_cast<std::size_t>(std::lower_bound(loads.begin(), loads.end(), Fz[r]) - loads.begin());
      const auto j = static_cast<std::size_t>(std::lower_bound(angles.begin(), angles.end(), alpha[r]) - angles.begin());
      const std::size_t k = i * m + j;
      CROSSWIND_REQUIRE(row_of[k] == none, "{}: duplicate node (Fz = {} N, alpha = {} rad) in data rows {} and {}",
                        path, Fz[r], alpha[r], row_of[k] + 1, r + 1);
      row_of[k] = r;
      values[k] = {Fy[r], Mz[r]};
    }
    for (std::size_t k = 0; k < row_of.size(); ++k)
      CROSSWIND_REQUIRE(row_of[k] != none,
                        "{}: not a rectangular grid: no row for (Fz = {} N, alpha = {} rad); {} loads × {} slip "
                        "angles need {} rows, the file has {}",
                        path, loads[k / m], angles[k % m], loads.size(), m, row_of.size(), csv.rows());
    return Table(std::move(loads), std::move(angles), std::move(values));
  }

  /// \brief Writes the table as CSV that `from_csv` reads back; rows by load, then slip
  /// angle, 10 significant digits; each comment line is written after a leading "# ".
  void write_csv(const std::string& path, const std::vector<std::string>& comments = {}) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    CROSSWIND_REQUIRE(f != nullptr, "cannot create tire table '{}'", path);
    for (const auto& c : comments) fmt::print(f, "# {}\n", c);
    fmt::print(f, "Fz,alpha,Fy,Mz\n");
    const std::size_t m = alpha_.size();
    for (std::size_t i = 0; i < fz_.size(); ++i)
      for (std::size_t j = 0; j < m; ++j) {
        const TireForces& v = values_[i * m + j];
        fmt::print(f, "{:.10g},{:.10g},{:.10g},{:.10g}\n", fz_.nodes()[i], alpha_.nodes()[j], v.Fy, v.Mz);
      }
    const bool ok = std::ferror(f) == 0;
    const bool closed = std::fclose(f) == 0;
    CROSSWIND_REQUIRE(ok && closed, "error while writing tire table '{}'", path);
  }

  const std::vector<double>& loads() const noexcept { return fz_.nodes(); }             ///< [N]
  const std::vector<double>& slip_angles() const noexcept { return alpha_.nodes(); }    ///< [rad]
  /// \brief Left-tire value at node (loads()[i], slip_angles()[j]) [N, N·m].
  const TireForces& node(std::size_t i, std::size_t j) const noexcept { return values_[i * alpha_.size() + j]; }
  /// \brief Whether each axis is uniform, so lookup is O(1) (else a binary search).
  bool uniform() const noexcept { return fz_.uniform() && alpha_.uniform(); }

  /// \brief Lateral force and aligning torque (contract in tire_contract.hpp).
  /// \param Fz vertical load [N]; \param alpha slip angle [rad]; \param side mounting side.
  TireForces evaluate(double Fz, double alpha, Side side) const noexcept {
    if (!(Fz > 0)) return {};
    const double s = mirror_sign(side);
    double scale = 1.0;
    const double f = clamp_load(Fz, scale);
    double a = s * alpha;
    if (a < alpha_.front()) a = alpha_.front();
    else if (a > alpha_.back()) a = alpha_.back();

    std::size_t i, j;
    double wf, wa;
    fz_.locate(f, i, wf);
    alpha_.locate(a, j, wa);
    const std::size_t m = alpha_.size();
    const TireForces* lo = &values_[i * m + j];
    const TireForces* hi = lo + m;
    const double Fy = (1 - wf) * ((1 - wa) * lo[0].Fy + wa * lo[1].Fy) + wf * ((1 - wa) * hi[0].Fy + wa * hi[1].Fy);
    const double Mz = (1 - wf) * ((1 - wa) * lo[0].Mz + wa * lo[1].Mz) + wf * ((1 - wa) * hi[0].Mz + wa * hi[1].Mz);
    return {s * scale * Fy, s * scale * Mz};
  }

  /// \brief dFy/dalpha at alpha = 0 of the interpolated table [N/rad]: the mean of the two
  /// one-sided slopes, which is what an axle of two mirrored tires sees; 0 when alpha = 0
  /// lies outside the table (saturated).
  double cornering_stiffness(double Fz) const noexcept {
    if (!(Fz > 0)) return 0.0;
    const auto& a = alpha_.nodes();
    if (!(a.front() <= 0.0 && 0.0 <= a.back())) return 0.0;
    double scale = 1.0;
    const double f = clamp_load(Fz, scale);
    std::size_t i;
    double wf;
    fz_.locate(f, i, wf);
    const std::size_t m = a.size();
    const auto column = [&](std::size_t j) {
      return scale * ((1 - wf) * values_[i * m + j].Fy + wf * values_[(i + 1) * m + j].Fy);
    };
    const auto slope = [&](std::size_t j) { return (column(j + 1) - column(j)) / (a[j + 1] - a[j]); };
    // Cell just above 0 and cell just below 0 (the same cell unless 0 is a node).
    const auto up = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), 0.0) - a.begin());
    const auto dn = static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), 0.0) - a.begin());
    const double right = up < m ? slope(up - 1) : 0.0;
    const double left = dn > 0 ? slope(dn - 1) : 0.0;
    return 0.5 * (left + right);
  }

private:
  // Clamps Fz into the table's load range; below the smallest load, the smallest row
  // scaled by Fz/Fz_min so the force vanishes with the load.
  double clamp_load(double Fz, double& scale) const noexcept {
    if (Fz < fz_.front()) {
      scale = Fz / fz_.front();
      return fz_.front();
    }
    return Fz > fz_.back() ? fz_.back() : Fz;
  }

  detail::TableAxis fz_;
  detail::TableAxis alpha_;
  std::vector<TireForces> values_;
};

/// \brief Tabulates any tire model (left tire) on the grid loads × slip_angles.
/// \tparam Model a tire model (tire_contract.hpp).
template <class Model>
Table tabulate(const Model& model, std::vector<double> loads, std::vector<double> slip_angles) {
  check_valid_tire_model<Model>();
  std::vector<TireForces> values;
  values.reserve(loads.size() * slip_angles.size());
  for (double Fz : loads)
    for (double a : slip_angles) values.push_back(model.evaluate(Fz, a, Side::left));
  return Table(std::move(loads), std::move(slip_angles), std::move(values));
}

} // namespace crosswind::vehicle::tire
