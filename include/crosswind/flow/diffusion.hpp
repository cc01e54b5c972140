#pragma once
/// \file diffusion.hpp
/// \brief The viscous term ∇·(2 ν_tot S) of each momentum component on its staggered
/// control volume, ν_tot = ν + ν_t, S_ij = ½(∂u_i/∂x_j + ∂u_j/∂x_i).
///
/// Discretization (component c on the faces normal to axis c; the control volumes and
/// lengths L_D are those of convective_term.hpp):
///
///   D_c = Σ_D [ τ_cD^+ − τ_cD^- ] / L_D,   τ_cD = ν_tot (∂u_c/∂x_D + ∂u_D/∂x_c)
///
///   - D = c: the faces of the control volume are the two cell centres; there
///     τ_cc = 2 ν_cell (u_c,i+1 − u_c,i)/Δx_c,i (compact difference over the cell);
///     L_c = x^c_i − x^c_{i−1} (centre distance);
///   - D ≠ c: the faces are grid edges (nodes along c and D, centres along the third
///     axis); ∂u_c/∂x_D = (u_c,j+1 − u_c,j)/(x^c_D,j+1 − x^c_D,j) and
///     ∂u_D/∂x_c = (u_D,i − u_D,i−1)/(x^c_c,i − x^c_c,i−1) (centre distances), and ν_tot is
///     the arithmetic mean of the four cells around the edge; L_D = Δx_D (cell width).
///
/// The full stress form is implemented. For constant ν_tot the transposed part
/// Σ_D δ_D(ν δ_c u_D) equals ν G_c(D u) exactly (the differences commute on a rectilinear
/// grid), with G and D the gradient and divergence of the projection: for a discretely
/// divergence-free field it vanishes and D_c is the stretched-grid Laplacian ν ∇²u_c with the
/// control volumes of convective_term.hpp.
///
/// Evaluated at every point of each component's field except the ghosts. The ghost layers
/// (one) of u, v, w and of ν_t must be filled. One launch on a host `exec` (the three
/// components line by line, for_each_face_point), three on a device; does not fence,
/// allocates nothing.

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/flux_form_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>

namespace crosswind::flow {

namespace detail {

template <int C, class FieldView, class MetricView>
struct ViscousTermKernel {
  using scalar = typename FieldView::non_const_value_type;

  scalar nu;
  FieldView vel0, vel1, vel2, nu_t, out;
  // The grid's inverse widths and centre spacings: the kernel multiplies, never divides.
  MetricView inverse_widths0, inverse_widths1, inverse_widths2, inverse_spacings0, inverse_spacings1, inverse_spacings2;
  int g;

  KOKKOS_FORCEINLINE_FUNCTION const FieldView& vel(int d) const { return d == 0 ? vel0 : (d == 1 ? vel1 : vel2); }
  KOKKOS_FORCEINLINE_FUNCTION scalar inverse_width(int d, int s) const {
    return static_cast<scalar>(d == 0 ? inverse_widths0(s) : (d == 1 ? inverse_widths1(s) : inverse_widths2(s)));
  }
  // 1 / (x^c_s − x^c_{s−1}) along axis d.
  KOKKOS_FORCEINLINE_FUNCTION scalar inverse_spacing(int d, int s) const {
    return static_cast<scalar>(d == 0 ? inverse_spacings0(s) : (d == 1 ? inverse_spacings1(s) : inverse_spacings2(s)));
  }
  // f at I shifted by m along axis a and by n along axis b.
  KOKKOS_FORCEINLINE_FUNCTION static scalar at(const FieldView& f, const int* I, int a, int m, int b = 0, int n = 0) {
    return f(I[0] + (a == 0 ? m : 0) + (b == 0 ? n : 0), I[1] + (a == 1 ? m : 0) + (b == 1 ? n : 0),
             I[2] + (a == 2 ? m : 0) + (b == 2 ? n : 0));
  }

  // τ_cD on the control volume's upper face along D, for the point with array index I.
  template <int D>
  KOKKOS_FORCEINLINE_FUNCTION scalar upper_flux(const int* I) const {
    const FieldView& q = vel(C);
    if constexpr (D == C) {
      // Cell I[C] (between faces I[C] and I[C]+1).
      const scalar nc = nu + nu_t(I[0], I[1], I[2]);
      return scalar(2) * nc * (at(q, I, C, 1) - q(I[0], I[1], I[2])) * inverse_width(C, I[C]);
    } else {
      // Edge: node I[C] along C, node I[D]+1 along D.
      const int s = I[D];
      const scalar dqc = (at(q, I, D, 1) - q(I[0], I[1], I[2])) * inverse_spacing(D, s + 1);
      const FieldView& a = vel(D);
      // u_D on D-face s+1 (array index s+1 along D), cells I[C]−1 and I[C] along C.
      const scalar dad = (at(a, I, D, 1) - at(a, I, D, 1, C, -1)) * inverse_spacing(C, I[C]);
      const scalar ne = nu + scalar(0.25) * (nu_t(I[0], I[1], I[2]) + at(nu_t, I, C, -1) + at(nu_t, I, D, 1) +
                                             at(nu_t, I, C, -1, D, 1));
      return ne * (dqc + dad);
    }
  }

  // 1 / L_D, the control volume's length along D.
  template <int D>
  KOKKOS_FORCEINLINE_FUNCTION scalar inverse_length(const int* I) const {
    return D == C ? inverse_spacing(D, I[D]) : inverse_width(D, I[D]);
  }

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int i, const int j, const int k) const {
    const int I[3] = {i + g, j + g, k + g};
    out(I[0], I[1], I[2]) = crosswind::detail::flux_divergence_at(*this, I);
  }
};

template <int C, class MemorySpace, class FieldView>
auto viscous_term_kernel(const grid::RectilinearGrid<MemorySpace>& grid, double nu, const FieldView& nu_t,
                         const FieldView& u, const FieldView& v, const FieldView& w, const FieldView& out) {
  using metric = typename grid::RectilinearGrid<MemorySpace>::metric_view;
  const int g = grid.ghosts();
  for (int d = 0; d < 3; ++d) {
    const int n = grid.cells(d) + (d == C ? 1 : 0);
    CROSSWIND_REQUIRE(static_cast<int>(out.extent(d)) == n + 2 * g,
                      "viscous_term: output for component {} has extent {} along axis {}, expected {}", C,
                      out.extent(d), d, n + 2 * g);
    CROSSWIND_REQUIRE(static_cast<int>(nu_t.extent(d)) == grid.cells(d) + 2 * g,
                      "viscous_term: nu_t is not a Cell field along axis {}", d);
  }
  using scalar = typename FieldView::non_const_value_type;
  return ViscousTermKernel<C, FieldView, metric>{
      static_cast<scalar>(nu), u, v, w, nu_t, out, grid.inverse_widths(0), grid.inverse_widths(1),
      grid.inverse_widths(2), grid.inverse_spacings(0), grid.inverse_spacings(1), grid.inverse_spacings(2), g};
}

} // namespace detail

/// \brief Viscous terms D_u, D_v, D_w = ∇·(2 (ν + ν_t) S) on the staggered grid.
/// \param exec  execution space instance the kernels run on (no fence)
/// \param nu    molecular kinematic viscosity [m²/s]
/// \param nu_t  eddy viscosity at Cell centres, one ghost layer filled [m²/s]
/// \param u,v,w velocity on FaceX, FaceY, FaceZ, one ghost layer filled [m/s]
/// \param Du,Dv,Dw outputs on FaceX, FaceY, FaceZ [m/s²]; ghosts are left untouched
template <class Exec, class MemorySpace, class FieldView>
void viscous_term(const Exec& exec, const grid::RectilinearGrid<MemorySpace>& grid, double nu, const FieldView& nu_t,
                  const FieldView& u, const FieldView& v, const FieldView& w, const FieldView& Du,
                  const FieldView& Dv, const FieldView& Dw) {
  static_assert(FieldView::rank == 3, "viscous_term: fields are rank-3 Views");
  // Each point computes its own six stresses (for_each_face_point): a stress is a few
  // products, and the flux-once tiles measured no faster (docs/performance.md).
  crosswind::detail::for_each_face_point("crosswind::flow::viscous_term", exec,
                                         {grid.cells(0), grid.cells(1), grid.cells(2)},
                                         detail::viscous_term_kernel<0>(grid, nu, nu_t, u, v, w, Du),
                                         detail::viscous_term_kernel<1>(grid, nu, nu_t, u, v, w, Dv),
                                         detail::viscous_term_kernel<2>(grid, nu, nu_t, u, v, w, Dw));
}

} // namespace crosswind::flow
