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

#include <crosswind/core/detail/cell_loop.hpp>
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
    if (!(periodic_[0] || periodic_[1] || periodic_[2])) return;
    Wrap<View> w;
    w.f = f;
    w.g = ghosts_;
    for (int d = 0; d < 3; ++d) {
      w.n[d] = cells_[d];
      w.e[d] = static_cast<int>(f.extent(d));
      w.periodic[d] = periodic_[d] ? 1 : 0;
    }
    // One kernel for all axes: a ghost point takes the value of the interior point it wraps
    // onto along every periodic axis at once, f(i, j, k) = f(w0(i), w1(j), w2(k)). That is
    // what filling x, then y, then z gives (each fill copies the planes the previous ones
    // completed), in one pass over the ghost shell instead of six kernels.
    if constexpr (crosswind::detail::is_host_exec_v<Exec>) {
      Kokkos::parallel_for("crosswind::grid::LocalHalo::exchange", Kokkos::RangePolicy<Exec>(exec, 0, w.e[1] * w.e[2]),
                           w);
    } else {
      Kokkos::parallel_for(
          "crosswind::grid::LocalHalo::exchange",
          crosswind::detail::device_box(exec, crosswind::detail::CellBox{{0, 0, 0}, {w.e[0], w.e[1], w.e[2]}}), w);
    }
  }

  // The kernel of exchange(); public only for CUDA's sake. Not part of the interface.
  // Along a periodic axis with n cells, array index s and s + n hold the same point: the
  // low ghosts [0, g) take their value from s + n, the high ones [g + n, extent) from
  // s - n (for a face field along its own axis that includes face n, the image of face 0,
  // which keeps the two copies of that face identical). Every source is an interior point
  // along the periodic axes, so sources and targets never overlap, when the axis has at
  // least g cells (the grid checks it) for a cell field, and more than g for a face field
  // along its own axis (the flow solver checks it).
  template <class View>
  struct Wrap {
    View f;
    int g = 1;
    int n[3]{}, e[3]{}, periodic[3]{};
    KOKKOS_INLINE_FUNCTION bool target(int d, int s) const { return periodic[d] && (s < g || s >= g + n[d]); }
    KOKKOS_INLINE_FUNCTION int source(int d, int s) const {
      return periodic[d] ? (s < g ? s + n[d] : (s >= g + n[d] ? s - n[d] : s)) : s;
    }
    // Device: one point.
    KOKKOS_INLINE_FUNCTION void operator()(const int i, const int j, const int k) const {
      if (!(target(0, i) || target(1, j) || target(2, k))) return;
      f(i, j, k) = f(source(0, i), source(1, j), source(2, k));
    }
    // Host: one (j, k) line; all of it when (j, k) is a ghost line, else its x ghosts.
    KOKKOS_INLINE_FUNCTION void operator()(const int line) const {
      const int j = line % e[1], k = line / e[1];
      if (target(1, j) || target(2, k)) {
        const int sj = source(1, j), sk = source(2, k);
        const int lo = periodic[0] ? g : 0, hi = periodic[0] ? g + n[0] : e[0];
        for (int i = 0; i < lo; ++i) f(i, j, k) = f(i + n[0], sj, sk);
        CROSSWIND_SIMD
        for (int i = lo; i < hi; ++i) f(i, j, k) = f(i, sj, sk);
        for (int i = hi; i < e[0]; ++i) f(i, j, k) = f(i - n[0], sj, sk);
      } else if (periodic[0]) {
        for (int i = 0; i < g; ++i) f(i, j, k) = f(i + n[0], j, k);
        for (int i = g + n[0]; i < e[0]; ++i) f(i, j, k) = f(i - n[0], j, k);
      }
    }
  };

private:
  int ghosts_;
  int cells_[3]{};
  bool periodic_[3]{};
};

} // namespace crosswind::grid
