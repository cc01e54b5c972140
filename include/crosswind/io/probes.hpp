#pragma once
/// \file probes.hpp
/// \brief Velocity and pressure probes: named points sampled by trilinear interpolation
/// on the staggered grid, written as rows of a CSV time series.
///
/// Interpolation. Each variable is interpolated from its own points: u from the FaceX
/// points (x at the nodes, y and z at the cell centres), v from FaceY, w from FaceZ, p
/// from the cell centres. Along each axis the two neighbouring points c_s <= x <= c_{s+1}
/// of the variable give the weight t = (x − c_s) / (c_{s+1} − c_s); the value is the
/// tensor product of the three 1-D linear interpolations over the 8 surrounding points.
/// It reproduces fields linear in x, y and z (and the bilinear and trilinear products)
/// exactly, on any rectilinear grid.
///
/// Ghosts. Within half a cell of a boundary the surrounding points include the first ghost
/// layer (at the mirrored ghost coordinates of a wall, the periodic image across a
/// periodic face), so the fields' ghosts must hold their boundary values when sampled, as
/// they do after a solver step.
///
/// Cost. The weights and indices are computed on the host once, at construction; a sample
/// is one small kernel (4 values per probe) writing into a small View, then one copy of
/// those values to the host.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/core/error.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/point_interpolation.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/io/csv.hpp>

namespace crosswind::io {

/// A named probe point.
struct Probe {
  std::string name;  ///< letters, digits, `_ . -`; unique in its set (CSV columns <name>_u, …)
  double x = 0.0;    ///< [m], within the grid's box (faces included)
  double y = 0.0;    ///< [m]
  double z = 0.0;    ///< [m]
};

/// What a probe measures at one time.
struct ProbeValues {
  double u = 0.0;  ///< velocity x-component [m/s]
  double v = 0.0;  ///< [m/s]
  double w = 0.0;  ///< [m/s]
  double p = 0.0;  ///< kinematic pressure [m²/s²]
};

namespace detail {
inline bool valid_probe_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '.' || ch == '-';
    if (!ok) return false;
  }
  return true;
}
} // namespace detail

/// \brief A set of probes on one grid: where each variable is interpolated from.
/// \tparam MemorySpace the grid's and the fields' memory space
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
class ProbeSet {
public:
  using memory_space = MemorySpace;
  using grid_type = grid::RectilinearGrid<MemorySpace>;

  /// \param grid   the grid the fields live on
  /// \param probes named points; a point outside the box, a bad or repeated name is an
  ///               error naming the probe
  ProbeSet(const grid_type& grid, std::vector<Probe> probes)
      : probes_(std::move(probes)),
        base_(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::io::ProbeSet::base"), 4 * probes_.size()),
        weight_(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::io::ProbeSet::weight"), 4 * probes_.size()),
        values_("crosswind::io::ProbeSet::values", probes_.size(), 4),
        host_values_("crosswind::io::ProbeSet::host_values", probes_.size(), 4),
        cells_{grid.cells(0), grid.cells(1), grid.cells(2)},
        ghosts_(grid.ghosts()) {
    CROSSWIND_REQUIRE(!probes_.empty(), "probes: the probe set is empty");
    static const char* axis_names[3] = {"x", "y", "z"};
    for (std::size_t p = 0; p < probes_.size(); ++p) {
      const Probe& probe = probes_[p];
      CROSSWIND_REQUIRE(detail::valid_probe_name(probe.name),
                        "probe '{}': a name is made of letters, digits and _ . - (it names CSV columns)", probe.name);
      for (std::size_t q = 0; q < p; ++q)
        CROSSWIND_REQUIRE(probes_[q].name != probe.name, "probe '{}': the name is used twice", probe.name);
      const double at[3] = {probe.x, probe.y, probe.z};
      for (int d = 0; d < 3; ++d) {
        const grid::Axis& a = grid.axis(d);
        CROSSWIND_REQUIRE(at[d] >= a.lo() && at[d] <= a.hi(),
                          "probe '{}' at ({}, {}, {}) m lies outside the domain: {} must be in [{}, {}] m", probe.name,
                          probe.x, probe.y, probe.z, axis_names[d], a.lo(), a.hi());
      }
    }
    // Per axis: the points of a variable staggered along it (nodes) or not (centres).
    std::array<Kokkos::View<double*, Kokkos::HostSpace>, 3> nodes, centres;
    for (int d = 0; d < 3; ++d) {
      nodes[static_cast<std::size_t>(d)] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.nodes(d));
      centres[static_cast<std::size_t>(d)] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.centres(d));
    }
    auto hb = Kokkos::create_mirror_view(base_);
    auto hw = Kokkos::create_mirror_view(weight_);
    for (std::size_t p = 0; p < probes_.size(); ++p) {
      const double at[3] = {probes_[p].x, probes_[p].y, probes_[p].z};
      for (int var = 0; var < 4; ++var)  // u, v, w (normal 0, 1, 2), p (no normal)
        for (int d = 0; d < 3; ++d) {
          const auto& c = var == d ? nodes[static_cast<std::size_t>(d)] : centres[static_cast<std::size_t>(d)];
          const int size = static_cast<int>(c.extent(0));
          // c(s) <= x <= c(s + 1): the box [lo, hi] lies within the first ghost layer's points.
          const double* first = c.data();
          int s = static_cast<int>(std::upper_bound(first, first + size, at[d]) - first) - 1;
          s = std::clamp(s, 0, size - 2);
          const std::size_t m = 4 * p + static_cast<std::size_t>(var);
          hb(m, d) = s;
          hw(m, d) = (at[d] - c(s)) / (c(s + 1) - c(s));
        }
    }
    Kokkos::deep_copy(base_, hb);
    Kokkos::deep_copy(weight_, hw);
  }

  const std::vector<Probe>& probes() const { return probes_; }
  std::size_t size() const { return probes_.size(); }

  /// CSV columns of a probe time series: t, then <name>_u, <name>_v, <name>_w, <name>_p per probe.
  std::vector<std::string> csv_columns() const {
    std::vector<std::string> names{"t"};
    for (const Probe& p : probes_)
      for (const char* var : {"_u", "_v", "_w", "_p"}) names.push_back(p.name + var);
    return names;
  }

  /// \brief The values at every probe, in the order of `probes()`.
  ///
  /// Launches one kernel on `exec`, copies the 4 × size() values to the host and blocks
  /// until they are there. The fields' ghosts must be filled (see the file comment).
  template <class Exec, class Scalar>
  std::vector<ProbeValues> sample(const Exec& exec, const grid::StaggeredFields<Scalar, MemorySpace>& fields) const {
    launch(exec, fields);
    Kokkos::deep_copy(exec, host_values_, values_);
    exec.fence();
    std::vector<ProbeValues> out(probes_.size());
    for (std::size_t p = 0; p < probes_.size(); ++p)
      out[p] = {host_values_(p, 0), host_values_(p, 1), host_values_(p, 2), host_values_(p, 3)};
    return out;
  }
  template <class Scalar>
  std::vector<ProbeValues> sample(const grid::StaggeredFields<Scalar, MemorySpace>& fields) const {
    return sample(Kokkos::DefaultExecutionSpace(), fields);
  }

  // Launches the interpolation kernel; public only because CUDA's extended lambdas may not
  // sit in private member functions. Not part of the interface.
  template <class Exec, class Scalar>
  void launch(const Exec& exec, const grid::StaggeredFields<Scalar, MemorySpace>& fields) const {
    require_extents<grid::FaceX>(fields.u, "u");
    require_extents<grid::FaceY>(fields.v, "v");
    require_extents<grid::FaceZ>(fields.w, "w");
    require_extents<grid::Cell>(fields.p, "p");
    const auto base = base_;
    const auto weight = weight_;
    const auto values = values_;
    const auto u = fields.u, v = fields.v, w = fields.w, p = fields.p;
    Kokkos::parallel_for(
        "crosswind::io::ProbeSet::sample", Kokkos::RangePolicy<Exec>(exec, 0, static_cast<int>(base.extent(0))),
        KOKKOS_LAMBDA(const int m) {
          const int i = base(m, 0), j = base(m, 1), k = base(m, 2);
          const double a = weight(m, 0), b = weight(m, 1), c = weight(m, 2);
          const int var = m % 4;
          double value = 0.0;
          if (var == 0) value = grid::trilinear(u, i, j, k, a, b, c);
          else if (var == 1) value = grid::trilinear(v, i, j, k, a, b, c);
          else if (var == 2) value = grid::trilinear(w, i, j, k, a, b, c);
          else value = grid::trilinear(p, i, j, k, a, b, c);
          values(m / 4, var) = value;
        });
  }

private:
  template <class Location, class View>
  void require_extents(const View& f, const char* name) const {
    for (int d = 0; d < 3; ++d) {
      const int expected = grid::points_along<Location>(d, cells_[static_cast<std::size_t>(d)]) + 2 * ghosts_;
      CROSSWIND_REQUIRE(static_cast<int>(f.extent(static_cast<unsigned>(d))) == expected,
                        "probes: field {} has extent {} along axis {}, the probes' grid needs {}", name,
                        f.extent(static_cast<unsigned>(d)), d, expected);
    }
  }

  std::vector<Probe> probes_;
  // Row 4 * probe + variable (u, v, w, p); column: axis. base: array index (ghosts
  // included) of the lower neighbour; weight: of the upper one.
  Kokkos::View<int* [3], Kokkos::LayoutRight, MemorySpace> base_;
  Kokkos::View<double* [3], Kokkos::LayoutRight, MemorySpace> weight_;
  Kokkos::View<double**, Kokkos::LayoutRight, MemorySpace> values_;
  Kokkos::View<double**, Kokkos::LayoutRight, Kokkos::HostSpace> host_values_;
  std::array<int, 3> cells_;
  int ghosts_;
};

/// \brief A probe set writing its samples as rows of a CSV file (io/csv.hpp's writer:
/// the header at construction, each row flushed, numbers with 10 significant digits).
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
class ProbeRecorder {
public:
  /// \param csv_path the time series to create (an existing file is overwritten)
  ProbeRecorder(const grid::RectilinearGrid<MemorySpace>& grid, std::vector<Probe> probes, const std::string& csv_path)
      : set_(grid, std::move(probes)), csv_(std::make_unique<CsvWriter>(csv_path, set_.csv_columns())) {}
  /// Continues the time series a recorder wrote, cut back to its first `resume_at` bytes
  /// (a checkpoint's `bytes()`; CsvWriter's resume constructor).
  ProbeRecorder(const grid::RectilinearGrid<MemorySpace>& grid, std::vector<Probe> probes, const std::string& csv_path,
                std::uint64_t resume_at)
      : set_(grid, std::move(probes)), csv_(std::make_unique<CsvWriter>(csv_path, set_.csv_columns(), 10, resume_at)) {}

  const ProbeSet<MemorySpace>& probes() const { return set_; }
  /// Bytes of whole rows in the CSV file (CsvWriter::bytes).
  std::uint64_t bytes() const { return csv_->bytes(); }

  /// Samples every probe (blocks, see ProbeSet::sample) and appends the row t, values.
  template <class Exec, class Scalar>
  std::vector<ProbeValues> record(const Exec& exec, double t, const grid::StaggeredFields<Scalar, MemorySpace>& fields) {
    const auto values = set_.sample(exec, fields);
    std::vector<double> row{t};
    row.reserve(1 + 4 * values.size());
    for (const ProbeValues& v : values) row.insert(row.end(), {v.u, v.v, v.w, v.p});
    csv_->row(row);
    return values;
  }
  template <class Scalar>
  std::vector<ProbeValues> record(double t, const grid::StaggeredFields<Scalar, MemorySpace>& fields) {
    return record(Kokkos::DefaultExecutionSpace(), t, fields);
  }

private:
  ProbeSet<MemorySpace> set_;
  std::unique_ptr<CsvWriter> csv_;
};

} // namespace crosswind::io
