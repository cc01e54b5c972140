#pragma once
/// \file flux_form_loop.hpp
/// \brief The launch of a kernel in flux form on the three staggered components: each
/// output point is the divergence of fluxes through the faces of its control volume,
///
///   out(I) = Σ_D [ F_D(I) − F_D(I − e_D) ] · λ_D(I),
///
/// with F_D(I) the flux through the control volume's upper face along D and λ_D(I) its
/// inverse length along D (the convective and the viscous terms).
///
/// A flux-form kernel `K` offers, for array indices I (ghost offset included):
///   - `template <int D> scalar upper_flux(const int* I) const`: F_D(I);
///   - `template <int D> scalar inverse_length(const int* I) const`: λ_D(I);
///   - `scalar`, its value type; `out`, the output View; `g`, the ghost layers (the
///     launch's indices start at the first interior point, I = (i + g, j + g, k + g));
///   - `operator()(i, j, k)`: the point's update from both fluxes of each face pair
///     (`flux_divergence_at`).
///
/// Two launches run such a kernel. for_each_face_point (cell_loop.hpp) calls operator():
/// every point evaluates its six face fluxes, each flux is computed twice, once for each
/// volume it bounds; on a device (one thread a point, no shared state) that is the only
/// way. for_each_face_point_in_flux_form, on the host, computes each face flux once: a work
/// item is a tile of at most `flux_tile_width` points along i, `flux_tile_lines` lines along
/// j and `flux_tile_planes` planes along k, swept line by line in j, then k. The tile keeps
/// on its stack the upper x-fluxes of the current line, the upper y-fluxes of the line
/// before and the upper z-fluxes of the plane before, which are the next points' lower
/// fluxes; only the tile's first line and first plane compute their lower fluxes afresh.
/// The three components run line by line in one launch, as in for_each_face_point, so u, v
/// and w are streamed once. The sum is formed in the same order from the same flux values,
/// so the two launches give the same result to the bit (without fused multiply-adds, which
/// the project's build turns off; tests/flow/test_flux_form_loop.cpp).
///
/// Which to take is the caller's: the tiles' extra loops and buffer traffic pay where a
/// flux is dear (at 128³ the truck case's zoned KK3 scheme 1.7 times faster, KK3 1.2 times)
/// and cost where it is a few products (Central2 0.8 times, the viscous stresses even);
/// docs/performance.md, "One flux per face". Not part of the public interface.

#include <array>

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::detail {

/// Σ_D (F_D(I) − F_D(I − e_D)) λ_D(I): a flux-form kernel's update of one point from the
/// fluxes of both faces of each pair.
template <class K>
KOKKOS_FORCEINLINE_FUNCTION auto flux_divergence_at(const K& kernel, const int* I) {
  const int X[3] = {I[0] - 1, I[1], I[2]}, Y[3] = {I[0], I[1] - 1, I[2]}, Z[3] = {I[0], I[1], I[2] - 1};
  return (kernel.template upper_flux<0>(I) - kernel.template upper_flux<0>(X)) * kernel.template inverse_length<0>(I) +
         (kernel.template upper_flux<1>(I) - kernel.template upper_flux<1>(Y)) * kernel.template inverse_length<1>(I) +
         (kernel.template upper_flux<2>(I) - kernel.template upper_flux<2>(Z)) * kernel.template inverse_length<2>(I);
}

inline constexpr int flux_tile_width = 256;  // points along i (longer lines are split)
inline constexpr int flux_tile_lines = 8;    // lines along j
inline constexpr int flux_tile_planes = 16;  // planes along k

// The lower fluxes a tile carries from one point to the next along each axis.
template <class Scalar>
struct FluxTileBuffers {
  Scalar x[flux_tile_width + 1];               // F_x of the current line, from the point before its first
  Scalar y[flux_tile_width];                   // F_y of the line before
  Scalar z[flux_tile_lines][flux_tile_width];  // F_z of the plane before, one row per line of the tile
};

// F_D at the array indices (i, j, k). The loops below call these rather than build an
// index array in their body: GCC gives an addressable array declared inside an `omp simd`
// loop one copy per SIMD lane in memory, and the loop then does not vectorise.
template <int D, class K>
KOKKOS_FORCEINLINE_FUNCTION auto upper_flux_at(const K& kernel, int i, int j, int k) {
  const int I[3] = {i, j, k};
  return kernel.template upper_flux<D>(I);
}

// The point (i, j, k): its update from the lower fluxes fx[0], fy[0], fz[0] and the upper
// x-flux fx[1]; its upper y- and z-fluxes replace fy[0] and fz[0] for the next line and plane.
template <class K, class Scalar>
KOKKOS_FORCEINLINE_FUNCTION void flux_form_point(const K& kernel, int i, int j, int k, const Scalar* fx, Scalar* fy,
                                                 Scalar* fz) {
  const int I[3] = {i, j, k};
  const Scalar upper_y = kernel.template upper_flux<1>(I);
  const Scalar upper_z = kernel.template upper_flux<2>(I);
  kernel.out(i, j, k) = (fx[1] - fx[0]) * kernel.template inverse_length<0>(I) +
                        (upper_y - fy[0]) * kernel.template inverse_length<1>(I) +
                        (upper_z - fz[0]) * kernel.template inverse_length<2>(I);
  fy[0] = upper_y;
  fz[0] = upper_z;
}

// One line [ia, ib) × {j} × {k} of one component (indices from the first interior point);
// `row` is the line's place in the tile along j, first_line/first_plane whether it is the
// tile's first along j/k (then the lower fluxes come from the kernel, not the buffers).
template <class K, class Scalar>
KOKKOS_INLINE_FUNCTION void flux_form_line(const K& tile_kernel, FluxTileBuffers<Scalar>& b, int ia, int ib, int j,
                                           int k, int row, bool first_line, bool first_plane) {
  const K kernel = tile_kernel;  // a copy per line, as in cell_loop.hpp's line loops (OnLocalCopy says why)
  const int g = kernel.g, n = ib - ia;
  const int jg = j + g, kg = k + g, ig = ia + g;
  Scalar* const fx = b.x;
  Scalar* const fy = b.y;
  Scalar* const fz = b.z[row];
  if (first_plane) {
    CROSSWIND_SIMD
    for (int s = 0; s < n; ++s) fz[s] = upper_flux_at<2>(kernel, ig + s, jg, kg - 1);
  }
  if (first_line) {
    CROSSWIND_SIMD
    for (int s = 0; s < n; ++s) fy[s] = upper_flux_at<1>(kernel, ig + s, jg - 1, kg);
  }
  CROSSWIND_SIMD
  for (int s = 0; s <= n; ++s) fx[s] = upper_flux_at<0>(kernel, ig + s - 1, jg, kg);
  CROSSWIND_SIMD
  for (int s = 0; s < n; ++s) flux_form_point(kernel, ig + s, jg, kg, fx + s, fy + s, fz + s);
}

// Host work item: one tile of the box [0, n0 + 1) × [0, n1 + 1) × [0, n2 + 1) that holds the
// three components' points; each component runs the part of the tile inside its own extents.
template <class K0, class K1, class K2>
struct FluxFormTiles {
  using scalar = typename K0::scalar;
  K0 k0;
  K1 k1;
  K2 k2;
  int n0, n1, n2;
  int width, tiles_i, tiles_j;

  KOKKOS_INLINE_FUNCTION void operator()(const int tile) const {
    const int ti = tile % tiles_i, tj = (tile / tiles_i) % tiles_j, tk = tile / (tiles_i * tiles_j);
    const int ia = ti * width, ib = math::min(ia + width, n0 + 1);
    const int ja = tj * flux_tile_lines, jb = math::min(ja + flux_tile_lines, n1 + 1);
    const int ka = tk * flux_tile_planes, kb = math::min(ka + flux_tile_planes, n2 + 1);
    const int ib_cell = math::min(ib, n0);  // v and w have n0 points along i
    // Local copies: their View pointers stay in registers through the inner loops
    // (OnLocalCopy in cell_loop.hpp says why).
    const K0 l0 = k0;
    const K1 l1 = k1;
    const K2 l2 = k2;
    FluxTileBuffers<scalar> b0, b1, b2;
    for (int k = ka; k < kb; ++k) {
      for (int j = ja; j < jb; ++j) {
        const int row = j - ja;
        const bool first_line = j == ja, first_plane = k == ka;
        if (j < n1 && k < n2) flux_form_line(l0, b0, ia, ib, j, k, row, first_line, first_plane);
        if (k < n2 && ia < ib_cell) flux_form_line(l1, b1, ia, ib_cell, j, k, row, first_line, first_plane);
        if (j < n1 && ia < ib_cell) flux_form_line(l2, b2, ia, ib_cell, j, k, row, first_line, first_plane);
      }
    }
  }
};

/// The three flux-form kernels of a staggered field set: k0 on the points of FaceX,
/// [0, n0 + 1) × [0, n1) × [0, n2), k1 on FaceY, k2 on FaceZ (n the cell counts, indices
/// from the first interior point). Each face flux is computed once on the host; on a device
/// each point computes its own (for_each_face_point). Launches on `exec`, does not fence.
template <class Exec, class K0, class K1, class K2>
void for_each_face_point_in_flux_form(const char* label, const Exec& exec, const std::array<int, 3>& n, const K0& k0,
                                      const K1& k1, const K2& k2) {
  if (n[0] <= 0 || n[1] <= 0 || n[2] <= 0) return;
  if constexpr (is_host_exec_v<Exec>) {
    const int tiles_i = (n[0] + flux_tile_width) / flux_tile_width;  // ceil((n0 + 1) / width)
    const int width = (n[0] + tiles_i) / tiles_i;                      // ceil((n0 + 1) / tiles_i)
    const int tiles_j = (n[1] + flux_tile_lines) / flux_tile_lines;
    const int tiles_k = (n[2] + flux_tile_planes) / flux_tile_planes;
    Kokkos::parallel_for(label, Kokkos::RangePolicy<Exec>(exec, 0, tiles_i * tiles_j * tiles_k),
                         FluxFormTiles<K0, K1, K2>{k0, k1, k2, n[0], n[1], n[2], width, tiles_i, tiles_j});
  } else {
    for_each_face_point(label, exec, n, k0, k1, k2);
  }
}

} // namespace crosswind::detail
