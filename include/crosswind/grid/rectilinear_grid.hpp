#pragma once
/// \file rectilinear_grid.hpp
/// \brief The rectilinear grid of the flow solver: three axes, ghost layers, periodicity,
/// and the per-axis metrics the kernels read from Views.
///
/// Index convention. Along an axis with n cells and g ghost layers, cell i (0 <= i < n)
/// and node (face) i (0 <= i <= n) are stored at array index i + g; arrays of cell data
/// have n + 2g entries, arrays of node data n + 1 + 2g. Ghost nodes continue the axis:
/// across a periodic boundary with the other end's spacing, at a wall mirrored.

#include <array>
#include <cmath>
#include <string>

#include <Kokkos_Core.hpp>

#include <crosswind/core/error.hpp>
#include <crosswind/grid/axis.hpp>

namespace crosswind::grid {

/// \tparam MemorySpace where the metric Views live (the execution space's memory).
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
class RectilinearGrid {
public:
  using memory_space = MemorySpace;
  using metric_view = Kokkos::View<double*, MemorySpace>;

  /// \param axes    x, y, z axes
  /// \param ghosts  ghost layers, from the widest stencil of the chosen policies (>= 1)
  /// \param periodic which axes are periodic
  RectilinearGrid(const std::array<Axis, 3>& axes, int ghosts, const std::array<bool, 3>& periodic)
      : axes_(axes), ghosts_(ghosts), periodic_(periodic) {
    CROSSWIND_REQUIRE(ghosts >= 1, "grid: at least one ghost layer is needed, got {}", ghosts);
    static const char* names[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) {
      // Ghost nodes mirror or wrap the first g nodes (and the halo copies g cells), so an
      // axis needs g cells; solvers whose stencils need more check that themselves (a
      // multigrid level may have a single cell across a thin axis).
      CROSSWIND_REQUIRE(axes_[d].cells() >= ghosts, "grid: the {} axis has {} cells, fewer than the {} ghost layers",
                        names[d], axes_[d].cells(), ghosts);
      build_metrics(d, names[d]);
    }
  }

  int cells(int axis) const { return axes_[axis].cells(); }
  long cell_count() const { return static_cast<long>(cells(0)) * cells(1) * cells(2); }
  int ghosts() const { return ghosts_; }
  bool periodic(int axis) const { return periodic_[axis]; }
  const Axis& axis(int d) const { return axes_[d]; }

  /// Node coordinates along axis d, ghosts included (index i + g is node i).
  const metric_view& nodes(int d) const { return nodes_[d]; }
  /// Cell-centre coordinates along axis d, ghosts included (index i + g is cell i).
  const metric_view& centres(int d) const { return centres_[d]; }
  /// Cell widths along axis d, ghosts included.
  const metric_view& widths(int d) const { return widths_[d]; }
  /// 1 / widths(d)(s): so that kernels multiply instead of dividing (a division costs
  /// several multiplications' time even when vectorised).
  const metric_view& inverse_widths(int d) const { return inverse_widths_[d]; }
  /// 1 / (centres(d)(s) − centres(d)(s − 1)), the inverse distance of the two centres on
  /// either side of node s (index s >= 1; index 0 holds 0, which no stencil reads).
  const metric_view& inverse_spacings(int d) const { return inverse_spacings_[d]; }
  /// w_{s−1} / (w_{s−1} + w_s), w the cell widths: at node s, the linear-interpolation
  /// weight of centre s (and 1 − it that of centre s − 1), or equally the share of the
  /// lower cell s − 1 in a width-weighted mean of the two cells (index s >= 1; index 0
  /// holds 0.5).
  const metric_view& node_weights(int d) const { return node_weights_[d]; }
  /// ∛widths(d)(s): the SGS filter width ∛(Δx Δy Δz) is their product, so a kernel needs
  /// no cube root (a library call, which keeps its loop from vectorising).
  const metric_view& width_cube_roots(int d) const { return width_cube_roots_[d]; }

private:
  void build_metrics(int d, const char* name) {
    const Axis& a = axes_[d];
    const int n = a.cells(), g = ghosts_;
    auto host_nodes = Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::nodes_host", n + 1 + 2 * g);
    for (int i = 0; i <= n; ++i) host_nodes(i + g) = a.node(i);
    for (int m = 1; m <= g; ++m) {
      if (periodic_[d]) {
        host_nodes(g - m) = a.node(n - m) - a.length();
        host_nodes(n + g + m) = a.node(m) + a.length();
      } else {
        host_nodes(g - m) = 2.0 * a.node(0) - a.node(m);
        host_nodes(n + g + m) = 2.0 * a.node(n) - a.node(n - m);
      }
    }
    auto host_centres = Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::centres_host", n + 2 * g);
    auto host_widths = Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::widths_host", n + 2 * g);
    for (int i = 0; i < n + 2 * g; ++i) {
      host_centres(i) = 0.5 * (host_nodes(i) + host_nodes(i + 1));
      host_widths(i) = host_nodes(i + 1) - host_nodes(i);
    }
    const std::string axis = name;
    nodes_[d] = metric_view("crosswind::grid::nodes_" + axis, n + 1 + 2 * g);
    centres_[d] = metric_view("crosswind::grid::centres_" + axis, n + 2 * g);
    widths_[d] = metric_view("crosswind::grid::widths_" + axis, n + 2 * g);
    Kokkos::deep_copy(nodes_[d], host_nodes);
    Kokkos::deep_copy(centres_[d], host_centres);
    Kokkos::deep_copy(widths_[d], host_widths);
    auto host_inverse_widths = Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::inverse_widths_host", n + 2 * g);
    auto host_inverse_spacings =
        Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::inverse_spacings_host", n + 2 * g);
    auto host_node_weights = Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::node_weights_host", n + 2 * g);
    auto host_width_cube_roots =
        Kokkos::View<double*, Kokkos::HostSpace>("crosswind::grid::width_cube_roots_host", n + 2 * g);
    for (int i = 0; i < n + 2 * g; ++i) {
      host_width_cube_roots(i) = std::cbrt(host_widths(i));
      host_inverse_widths(i) = 1.0 / host_widths(i);
      host_inverse_spacings(i) = i > 0 ? 1.0 / (host_centres(i) - host_centres(i - 1)) : 0.0;
      host_node_weights(i) = i > 0 ? host_widths(i - 1) / (host_widths(i - 1) + host_widths(i)) : 0.5;
    }
    inverse_widths_[d] = metric_view("crosswind::grid::inverse_widths_" + axis, n + 2 * g);
    inverse_spacings_[d] = metric_view("crosswind::grid::inverse_spacings_" + axis, n + 2 * g);
    node_weights_[d] = metric_view("crosswind::grid::node_weights_" + axis, n + 2 * g);
    width_cube_roots_[d] = metric_view("crosswind::grid::width_cube_roots_" + axis, n + 2 * g);
    Kokkos::deep_copy(width_cube_roots_[d], host_width_cube_roots);
    Kokkos::deep_copy(inverse_widths_[d], host_inverse_widths);
    Kokkos::deep_copy(inverse_spacings_[d], host_inverse_spacings);
    Kokkos::deep_copy(node_weights_[d], host_node_weights);
  }

  std::array<Axis, 3> axes_;
  int ghosts_;
  std::array<bool, 3> periodic_;
  std::array<metric_view, 3> nodes_, centres_, widths_, inverse_widths_, inverse_spacings_, node_weights_,
      width_cube_roots_;
};

} // namespace crosswind::grid
