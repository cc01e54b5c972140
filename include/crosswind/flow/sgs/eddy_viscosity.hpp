#pragma once
/// \file eddy_viscosity.hpp
/// \brief ν_t at cell centres from the staggered velocity, with an SGS model.
///
/// Discretization of the cell state (cell i, j, k; Δx_i the cell widths, x^c the centres):
///   - diagonal gradients, compact: ∂u/∂x = (u_{i+1} − u_i)/Δx_i, likewise ∂v/∂y, ∂w/∂z;
///   - off-diagonal gradients: the component averaged to the centres of the neighbouring
///     cells, ū_j = ½(u_{i,j} + u_{i+1,j}), then the central difference
///     ∂u/∂y = (ū_{j+1} − ū_{j−1})/(y^c_{j+1} − y^c_{j−1}), exact for linear fields on any grid;
///   - cell velocity ū, v̄, w̄ (face means), Δ = (Δx Δy Δz)^(1/3), the wall distance from the
///     given Cell field.
/// Every interior cell is computed; ghosts of ν_t are left to the halo exchange. The ghost
/// layers of u, v, w (one layer) must be filled. Launches one kernel, does not fence.

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/flow/sgs/sgs_contract.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>

namespace crosswind::flow::sgs {

namespace detail {

template <class Model, class FieldView, class WallView, class MetricView, bool HasWall>
struct EddyViscosityKernel {
  using scalar = typename FieldView::non_const_value_type;
  Model model;
  FieldView u, v, w, nu_t;
  WallView wall;
  MetricView centres0, centres1, centres2, inverse_widths0, inverse_widths1, inverse_widths2, cube_roots0, cube_roots1,
      cube_roots2;
  int g;

  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int ii, const int jj, const int kk) const {
    const int i = ii + g, j = jj + g, k = kk + g;
    // Inverse lengths, so that the gradient is multiplications only (a division costs
    // several multiplications' time, vectorised or not).
    const scalar rx = inverse_widths0(i), ry = inverse_widths1(j), rz = inverse_widths2(k);
    CellState<scalar> s;
    // Face means at the centres of cell (i, j, k) and its neighbours.
    auto ub = [&](int a, int b, int c) { return scalar(0.5) * (u(a, b, c) + u(a + 1, b, c)); };
    auto vb = [&](int a, int b, int c) { return scalar(0.5) * (v(a, b, c) + v(a, b + 1, c)); };
    auto wb = [&](int a, int b, int c) { return scalar(0.5) * (w(a, b, c) + w(a, b, c + 1)); };
    // 1 / (x^c_{i+1} − x^c_{i−1}), the centred difference over the two neighbours.
    const scalar one(1);
    const scalar qx = one / static_cast<scalar>(centres0(i + 1) - centres0(i - 1)),
                 qy = one / static_cast<scalar>(centres1(j + 1) - centres1(j - 1)),
                 qz = one / static_cast<scalar>(centres2(k + 1) - centres2(k - 1));
    s.grad[0][0] = (u(i + 1, j, k) - u(i, j, k)) * rx;
    s.grad[0][1] = (ub(i, j + 1, k) - ub(i, j - 1, k)) * qy;
    s.grad[0][2] = (ub(i, j, k + 1) - ub(i, j, k - 1)) * qz;
    s.grad[1][0] = (vb(i + 1, j, k) - vb(i - 1, j, k)) * qx;
    s.grad[1][1] = (v(i, j + 1, k) - v(i, j, k)) * ry;
    s.grad[1][2] = (vb(i, j, k + 1) - vb(i, j, k - 1)) * qz;
    s.grad[2][0] = (wb(i + 1, j, k) - wb(i - 1, j, k)) * qx;
    s.grad[2][1] = (wb(i, j + 1, k) - wb(i, j - 1, k)) * qy;
    s.grad[2][2] = (w(i, j, k + 1) - w(i, j, k)) * rz;
    s.velocity[0] = ub(i, j, k);
    s.velocity[1] = vb(i, j, k);
    s.velocity[2] = wb(i, j, k);
    s.delta = static_cast<scalar>(cube_roots0(i) * cube_roots1(j) * cube_roots2(k));  // ∛(Δx Δy Δz)
    if constexpr (HasWall)
      s.wall_distance = wall(i, j, k);
    else
      s.wall_distance = scalar(1e30);
    nu_t(i, j, k) = model.nu_t(s);
  }
};

template <bool HasWall, class Exec, class Model, class MemorySpace, class FieldView, class WallView>
void launch_eddy_viscosity(const Exec& exec, const grid::RectilinearGrid<MemorySpace>& grid, const Model& model,
                           const FieldView& u, const FieldView& v, const FieldView& w, const WallView& wall,
                           const FieldView& nu_t) {
  static_assert(check_valid_sgs_model<Model>());
  using metric = typename grid::RectilinearGrid<MemorySpace>::metric_view;
  const int g = grid.ghosts();
  for (int d = 0; d < 3; ++d)
    CROSSWIND_REQUIRE(static_cast<int>(nu_t.extent(d)) == grid.cells(d) + 2 * g,
                      "eddy_viscosity: nu_t has extent {} along axis {}, expected a Cell field ({})", nu_t.extent(d),
                      d, grid.cells(d) + 2 * g);
  EddyViscosityKernel<Model, FieldView, WallView, metric, HasWall> kernel{
      model, u, v, w, nu_t, wall, grid.centres(0), grid.centres(1), grid.centres(2), grid.inverse_widths(0),
      grid.inverse_widths(1), grid.inverse_widths(2), grid.width_cube_roots(0), grid.width_cube_roots(1),
      grid.width_cube_roots(2), g};
  crosswind::detail::for_each_cell("crosswind::flow::sgs::eddy_viscosity", exec,
                                   crosswind::detail::CellBox{{0, 0, 0}, {grid.cells(0), grid.cells(1), grid.cells(2)}},
                                   kernel);
}

} // namespace detail

/// \brief ν_t at the interior cell centres, for a model that needs a wall distance.
/// \param wall_distance Cell field of the distance to the nearest no-slip wall [m]
template <class Exec, class Model, class MemorySpace, class FieldView, class WallView>
void eddy_viscosity(const Exec& exec, const grid::RectilinearGrid<MemorySpace>& grid, const Model& model,
                    const FieldView& u, const FieldView& v, const FieldView& w, const WallView& wall_distance,
                    const FieldView& nu_t) {
  for (int d = 0; d < 3; ++d)
    CROSSWIND_REQUIRE(static_cast<int>(wall_distance.extent(d)) == grid.cells(d) + 2 * grid.ghosts(),
                      "eddy_viscosity: the wall distance is not a Cell field along axis {}", d);
  detail::launch_eddy_viscosity<true>(exec, grid, model, u, v, w, wall_distance, nu_t);
}

/// \brief ν_t at the interior cell centres, for a model without wall distance.
/// \param exec execution space instance (no fence)
/// \param u,v,w velocity on FaceX, FaceY, FaceZ with one ghost layer filled [m/s]
/// \param nu_t  output Cell field [m²/s]
template <class Exec, class Model, class MemorySpace, class FieldView>
void eddy_viscosity(const Exec& exec, const grid::RectilinearGrid<MemorySpace>& grid, const Model& model,
                    const FieldView& u, const FieldView& v, const FieldView& w, const FieldView& nu_t) {
  static_assert(check_valid_sgs_model<Model>());
  static_assert(!Model::needs_wall_distance, "eddy_viscosity: this SGS model needs a wall-distance field argument");
  detail::launch_eddy_viscosity<false>(exec, grid, model, u, v, w, nu_t, nu_t);
}

/// \brief As above, on the default execution space of the grid's memory.
template <class Model, class MemorySpace, class FieldView, class WallView>
void eddy_viscosity(const grid::RectilinearGrid<MemorySpace>& grid, const Model& model, const FieldView& u,
                    const FieldView& v, const FieldView& w, const WallView& wall_distance, const FieldView& nu_t) {
  eddy_viscosity(typename MemorySpace::execution_space(), grid, model, u, v, w, wall_distance, nu_t);
}

/// \brief As above, on the default execution space of the grid's memory.
template <class Model, class MemorySpace, class FieldView>
void eddy_viscosity(const grid::RectilinearGrid<MemorySpace>& grid, const Model& model, const FieldView& u,
                    const FieldView& v, const FieldView& w, const FieldView& nu_t) {
  eddy_viscosity(typename MemorySpace::execution_space(), grid, model, u, v, w, nu_t);
}

} // namespace crosswind::flow::sgs
