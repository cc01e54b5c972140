#pragma once
/// \file halo_exchange.hpp
/// \brief Filling ghost layers from the neighbours' interior: the one interface through
/// which kernels get their ghosts, so a domain decomposition (MPI) can replace the
/// single-domain member without touching any kernel.
///
/// Contract of a halo exchange H (a member: `LocalHalo`):
///  - `template <class Location, class Exec, class View> void H::exchange(const Exec&, const View&) const`
///    fills, along every axis that has a neighbour (here: the periodic ones), the ghost
///    layers of a field at `Location` from the interior it wraps onto; ghosts at physical
///    boundaries are left to the boundary conditions. Axes are filled in the order x, y, z,
///    so edges and corners get their values too. It launches kernels on `Exec` and does not
///    fence.

#include <Kokkos_Core.hpp>

#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>

namespace crosswind::grid {

/// \brief The single-domain halo exchange: periodic axes wrap onto themselves.
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
class LocalHalo {
public:
  explicit LocalHalo(const RectilinearGrid<MemorySpace>& grid) : ghosts_(grid.ghosts()) {
    for (int d = 0; d < 3; ++d) {
      cells_[d] = grid.cells(d);
      periodic_[d] = grid.periodic(d);
    }
  }

  template <class Location, class Exec, class View>
  void exchange(const Exec& exec, const View& f) const {
    for (int d = 0; d < 3; ++d)
      if (periodic_[d]) wrap(exec, f, d, cells_[d], Location::normal == d ? 1 : 0);
  }

private:
  // Along `axis`, array index s and s + n hold the same point. The low ghosts [0, g) take
  // their value from s + n, the high ones [g + n, n + extra + 2g) from s − n; for a face
  // field along its own axis (extra = 1) the high range starts at face n, the image of
  // face 0, which keeps the two copies of that face identical. Source and target ranges
  // do not overlap because a periodic axis has at least 2g cells (RectilinearGrid).
  template <class Exec, class View>
  static void wrap_range(const Exec& exec, const View& f, int axis, int first, int count, int shift) {
    const int e[3] = {static_cast<int>(f.extent(0)), static_cast<int>(f.extent(1)), static_cast<int>(f.extent(2))};
    int hi[3] = {e[0], e[1], e[2]};
    hi[axis] = count;
    Kokkos::parallel_for(
        "crosswind::grid::LocalHalo::wrap",
        Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(exec, {0, 0, 0}, {hi[0], hi[1], hi[2]}),
        KOKKOS_LAMBDA(const int a, const int b, const int c) {
          int i = a, j = b, k = c;
          if (axis == 0) i += first;
          if (axis == 1) j += first;
          if (axis == 2) k += first;
          const int si = axis == 0 ? i + shift : i, sj = axis == 1 ? j + shift : j, sk = axis == 2 ? k + shift : k;
          f(i, j, k) = f(si, sj, sk);
        });
  }

  template <class Exec, class View>
  void wrap(const Exec& exec, const View& f, int axis, int n, int extra) const {
    const int g = ghosts_;
    // High side first: it sets the image face n, which the low ghosts of a face field read.
    wrap_range(exec, f, axis, g + n, g + extra, -n);  // high ghosts (and the image face) from the low interior
    wrap_range(exec, f, axis, 0, g, n);               // low ghosts from the high interior
  }

  int ghosts_;
  int cells_[3]{};
  bool periodic_[3]{};
};

} // namespace crosswind::grid
