#pragma once
/// \file convective_term.hpp
/// \brief The conservative convective term ∇·(u u_c) of each momentum component on its
/// staggered control volume, with a convection scheme for the transported component.
///
/// Discretization (component c on the faces normal to axis c, control volume around one
/// such face; D runs over the three axes):
///
///   C_c = Σ_D [ (A q)_{D+} − (A q)_{D−} ] / L_D
///
///   - L_D: the control volume's length along D: the centre-to-centre distance
///     x^c_{i} − x^c_{i−1} when D = c, the cell width otherwise;
///   - the faces D± of the control volume: cell centres when D = c, the nodes (edges of the
///     grid) between two cell centres otherwise;
///   - A: the mass-consistent advecting velocity there: for D = c the mean ½(u_c,i + u_c,i+1)
///     of the two faces, for D ≠ c the component u_D of the two D-faces on either side along
///     c, weighted by the widths of their cells along c:
///       A = (Δx_c,i−1 u_D,i−1 + Δx_c,i u_D,i) / (Δx_c,i−1 + Δx_c,i).
///     With these, the sum of A over a staggered control volume's faces is the mean of the
///     discrete divergences of the two cells it overlaps (volume-weighted), so a discretely
///     divergence-free field is also divergence-free on every staggered volume;
///   - q: the scheme's face value of u_c from the four points along D (FaceStencil).
///
/// Every face flux is computed identically from both sides, so Σ C_c · vol over a periodic
/// box telescopes to zero (momentum conservation) for every scheme.
///
/// The term is evaluated at every point of each component's field except the ghosts (on a
/// wall axis that includes the two boundary faces, which the solver overwrites). The ghost
/// layers of u, v, w must be filled before the call (halo exchange, boundary conditions);
/// the grid needs at least Scheme::stencil_half_width of them. One launch on a host `exec` (the
/// three components line by line: for_each_face_point, or for the four-point schemes tiles
/// that compute each face flux once, for_each_face_point_in_flux_form), three on a device;
/// does not fence, allocates nothing.

#include <array>

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/flux_form_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/flow/convection/convection_contract.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>

namespace crosswind::flow {

namespace detail {

/// Kernel body for momentum component C (0: u, 1: v, 2: w), in flux form (flux_form_loop.hpp).
template <int C, class Scheme, class FieldView, class MetricView>
struct ConvectiveTermKernel {
  using scalar = typename FieldView::non_const_value_type;

  Scheme scheme;
  FieldView vel0, vel1, vel2;  // u, v, w
  FieldView out;               // C_c
  MetricView nodes0, nodes1, nodes2, centres0, centres1, centres2;
  MetricView inverse_widths0, inverse_widths1, inverse_widths2, inverse_spacings0, inverse_spacings1, inverse_spacings2;
  MetricView node_weights0, node_weights1, node_weights2;
  int g;

  KOKKOS_FORCEINLINE_FUNCTION const FieldView& vel(int d) const { return d == 0 ? vel0 : (d == 1 ? vel1 : vel2); }
  KOKKOS_FORCEINLINE_FUNCTION const MetricView& nodes(int d) const { return d == 0 ? nodes0 : (d == 1 ? nodes1 : nodes2); }
  KOKKOS_FORCEINLINE_FUNCTION const MetricView& centres(int d) const {
    return d == 0 ? centres0 : (d == 1 ? centres1 : centres2);
  }
  KOKKOS_FORCEINLINE_FUNCTION const MetricView& inverse_widths(int d) const {
    return d == 0 ? inverse_widths0 : (d == 1 ? inverse_widths1 : inverse_widths2);
  }
  KOKKOS_FORCEINLINE_FUNCTION const MetricView& inverse_spacings(int d) const {
    return d == 0 ? inverse_spacings0 : (d == 1 ? inverse_spacings1 : inverse_spacings2);
  }
  KOKKOS_FORCEINLINE_FUNCTION const MetricView& node_weights(int d) const {
    return d == 0 ? node_weights0 : (d == 1 ? node_weights1 : node_weights2);
  }

  // Value of velocity component `comp` at index I with I[D] shifted by m.
  KOKKOS_FORCEINLINE_FUNCTION static scalar at(const FieldView& f, const int* I, int D, int m) {
    return f(I[0] + (D == 0 ? m : 0), I[1] + (D == 1 ? m : 0), I[2] + (D == 2 ? m : 0));
  }

  // Flux (A q) through the control volume's upper face along D, for the point with array
  // index I of component C.
  template <int D>
  KOKKOS_FORCEINLINE_FUNCTION scalar upper_flux(const int* I) const {
    const FieldView& q = vel(C);
    const int s = I[D];
    convection::FaceStencil<scalar> st;
    // Points along D: faces (nodes) when D = C, cell centres otherwise.
    const MetricView& xs = D == C ? nodes(D) : centres(D);
    st.q[1] = at(q, I, D, 0);
    st.q[2] = at(q, I, D, 1);
    st.x[1] = xs(s);
    st.x[2] = xs(s + 1);
    if constexpr (Scheme::stencil_half_width >= 2) {
      st.q[0] = at(q, I, D, -1);
      st.q[3] = at(q, I, D, 2);
      st.x[0] = xs(s - 1);
      st.x[3] = xs(s + 2);
    } else {
      st.q[0] = st.q[1];
      st.q[3] = st.q[2];
      st.x[0] = st.x[1];
      st.x[3] = st.x[2];
    }
    if constexpr (D == C) {
      st.xf = centres(D)(s);
      st.t = scalar(0.5);  // the centre is midway between the two nodes
      st.a = scalar(0.5) * (st.q[1] + st.q[2]);
    } else {
      st.xf = nodes(D)(s + 1);
      st.t = static_cast<scalar>(node_weights(D)(s + 1));
      // u_D on the D-face s+1, in the two cells I[C]−1 and I[C] along C, width-weighted:
      // (w_l a_l + w_r a_r) / (w_l + w_r), the share of the lower cell precomputed.
      int J[3] = {I[0], I[1], I[2]};
      J[D] = s + 1;
      const FieldView& a = vel(D);
      const scalar lower = static_cast<scalar>(node_weights(C)(I[C]));
      const scalar al = at(a, J, C, -1), ar = at(a, J, C, 0);
      st.a = lower * al + (scalar(1) - lower) * ar;
    }
    for (int e = 0; e < 3; ++e) {
      if (e == D)
        st.position[e] = st.xf;
      else if (e == C)
        st.position[e] = nodes(e)(I[e]);
      else
        st.position[e] = centres(e)(I[e]);
    }
    return st.a * scheme.face_value(st);
  }

  // 1 / L_D, the control volume's length along D.
  template <int D>
  KOKKOS_FORCEINLINE_FUNCTION scalar inverse_length(const int* I) const {
    return static_cast<scalar>(D == C ? inverse_spacings(D)(I[D]) : inverse_widths(D)(I[D]));
  }

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int i, const int j, const int k) const {
    const int I[3] = {i + g, j + g, k + g};
    out(I[0], I[1], I[2]) = crosswind::detail::flux_divergence_at(*this, I);
  }
};

template <int C, class Scheme, class MemorySpace, class FieldView>
auto convective_term_kernel(const grid::RectilinearGrid<MemorySpace>& grid, const Scheme& scheme, const FieldView& u,
                            const FieldView& v, const FieldView& w, const FieldView& out) {
  using metric = typename grid::RectilinearGrid<MemorySpace>::metric_view;
  const int g = grid.ghosts();
  for (int d = 0; d < 3; ++d) {
    const int n = grid.cells(d) + (d == C ? 1 : 0);
    CROSSWIND_REQUIRE(static_cast<int>(out.extent(d)) == n + 2 * g,
                      "convective_term: output for component {} has extent {} along axis {}, expected {}", C,
                      out.extent(d), d, n + 2 * g);
  }
  return ConvectiveTermKernel<C, Scheme, FieldView, metric>{
      scheme, u, v, w, out, grid.nodes(0), grid.nodes(1), grid.nodes(2), grid.centres(0), grid.centres(1),
      grid.centres(2), grid.inverse_widths(0), grid.inverse_widths(1), grid.inverse_widths(2),
      grid.inverse_spacings(0), grid.inverse_spacings(1), grid.inverse_spacings(2), grid.node_weights(0),
      grid.node_weights(1), grid.node_weights(2), g};
}

} // namespace detail

/// \brief Conservative convective terms C_u, C_v, C_w = ∇·(u u_c) on the staggered grid.
/// \param exec   execution space instance the kernels run on (no fence)
/// \param grid   the grid; ghosts() >= Scheme::stencil_half_width
/// \param scheme the convection scheme (checked against the contract)
/// \param u,v,w  velocity on FaceX, FaceY, FaceZ, ghosts filled [m/s]
/// \param Cu,Cv,Cw outputs on FaceX, FaceY, FaceZ [m/s²]; ghosts are left untouched
template <class Exec, class Scheme, class MemorySpace, class FieldView>
void convective_term(const Exec& exec, const grid::RectilinearGrid<MemorySpace>& grid, const Scheme& scheme,
                     const FieldView& u, const FieldView& v, const FieldView& w, const FieldView& Cu,
                     const FieldView& Cv, const FieldView& Cw) {
  static_assert(convection::check_valid_convection_scheme<Scheme>());
  static_assert(FieldView::rank == 3, "convective_term: fields are rank-3 Views");
  CROSSWIND_REQUIRE(grid.ghosts() >= Scheme::stencil_half_width,
                    "convective_term: scheme '{}' needs {} ghost layers, the grid has {}", Scheme::name,
                    Scheme::stencil_half_width, grid.ghosts());
  const std::array<int, 3> n{grid.cells(0), grid.cells(1), grid.cells(2)};
  const auto k0 = detail::convective_term_kernel<0>(grid, scheme, u, v, w, Cu);
  const auto k1 = detail::convective_term_kernel<1>(grid, scheme, u, v, w, Cv);
  const auto k2 = detail::convective_term_kernel<2>(grid, scheme, u, v, w, Cw);
  // Each face flux once (host tiles) where a flux is dear enough to pay for the tile's
  // buffers: the four-point schemes (KK3, and Zoned with it, which evaluates both of its
  // schemes in a vector loop). The two-point ones run faster computing it from both sides
  // (measured, docs/performance.md "One flux per face"). The result is the same to the bit.
  if constexpr (Scheme::stencil_half_width >= 2)
    crosswind::detail::for_each_face_point_in_flux_form("crosswind::flow::convective_term", exec, n, k0, k1, k2);
  else
    crosswind::detail::for_each_face_point("crosswind::flow::convective_term", exec, n, k0, k1, k2);
}

/// \brief As above, on the default execution space.
template <class Scheme, class MemorySpace, class FieldView>
void convective_term(const grid::RectilinearGrid<MemorySpace>& grid, const Scheme& scheme, const FieldView& u,
                     const FieldView& v, const FieldView& w, const FieldView& Cu, const FieldView& Cv,
                     const FieldView& Cw) {
  convective_term(typename MemorySpace::execution_space(), grid, scheme, u, v, w, Cu, Cv, Cw);
}

} // namespace crosswind::flow
