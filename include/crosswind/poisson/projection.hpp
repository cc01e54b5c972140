#pragma once
/// \file projection.hpp
/// \brief The discrete divergence of a staggered velocity and the gradient correction of
/// the projection, with the face gradient of the Poisson operator (poisson_operator.hpp),
/// so that D (u - s G phi) = D u - s L phi exactly.
///
///   (D u)_i  = (u_{i+1} - u_i) / dx_i + (same along y, z)            at cell centres
///   (G phi)_i = (phi_i - phi_{i-1}) / (xc_i - xc_{i-1})               on x-face i
///
/// On a boundary face: periodic, the interior formula across the periodic ghost (face n is
/// the image of face 0 and gets the same value); Neumann, G = 0 (the face velocity is left
/// as it is); Dirichlet, G = (phi_0 - 0) / (dx_0 / 2) at the low face and
/// (0 - phi_{n-1}) / (dx_{n-1} / 2) at the high face.

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/poisson/poisson_operator.hpp>

namespace crosswind::poisson {

/// \brief Divergence and gradient correction on one grid. Launches kernels on the given
/// execution space; allocates nothing after construction; does not fence.
/// \tparam Scalar the value type of the fields; the grid metrics stay double (small 1-D
///         Views, read once per point) and are rounded to Scalar where they are used, so a
///         float projection computes in float.
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space, class Scalar = double>
class Projection {
public:
  using scalar_type = Scalar;
  using field_type = grid::Field<Scalar, MemorySpace>;
  using grid_type = grid::RectilinearGrid<MemorySpace>;

  Projection(const grid_type& grid, const PoissonBoundary& boundary) : op_(grid, boundary), g_(grid.ghosts()) {
    for (int d = 0; d < 3; ++d) {
      n_[d] = grid.cells(d);
      centres_[d] = grid.centres(d);
      widths_[d] = grid.widths(d);
    }
  }

  /// div = D(u, v, w) on the interior cells (the face fields' interior faces are read).
  template <class Exec>
  void divergence(const Exec& exec, const field_type& u, const field_type& v, const field_type& w,
                  const field_type& div) const {
    const auto dx = widths_[0], dy = widths_[1], dz = widths_[2];
    crosswind::detail::for_each_cell(
        "crosswind::poisson::Projection::divergence", exec, op_.interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k) {
          div(i, j, k) = (u(i + 1, j, k) - u(i, j, k)) / static_cast<Scalar>(dx(i)) +
                         (v(i, j + 1, k) - v(i, j, k)) / static_cast<Scalar>(dy(j)) +
                         (w(i, j, k + 1) - w(i, j, k)) / static_cast<Scalar>(dz(k));
        });
  }

  /// (u, v, w) -= scale G phi on every face, boundary faces by their condition; fills
  /// phi's periodic ghosts first.
  template <class Exec>
  void correct(const Exec& exec, const field_type& phi, double scale, const field_type& u, const field_type& v,
               const field_type& w) const {
    op_.fill_ghosts(exec, phi);
    correct_axis<0>(exec, phi, scale, u);
    correct_axis<1>(exec, phi, scale, v);
    correct_axis<2>(exec, phi, scale, w);
  }

  const PoissonOperator<MemorySpace, Scalar>& op() const { return op_; }

  // The members below launch kernels; they are public only because CUDA's extended lambdas
  // may not sit in private member functions. Not part of the interface.
  template <int D, class Exec>
  void correct_axis(const Exec& exec, const field_type& phi, double scale_in, const field_type& f) const {
    const Scalar scale = static_cast<Scalar>(scale_in);
    const int g = g_, n = n_[D];
    int hi[3] = {g + n_[0], g + n_[1], g + n_[2]};
    hi[D] += 1;  // faces 0..n
    const auto xc = centres_[D], dx = widths_[D];
    const int lo_kind = static_cast<int>(op_.boundary().lo[D]), hi_kind = static_cast<int>(op_.boundary().hi[D]);
    const int periodic = static_cast<int>(BoundaryKind::periodic), dirichlet = static_cast<int>(BoundaryKind::dirichlet);
    crosswind::detail::CellBox box{{g, g, g}, {hi[0], hi[1], hi[2]}};
    // The interior faces take the centred difference; the two boundary planes of a
    // non-periodic axis take their condition, in a kernel of their own (so the main one
    // has no branch and vectorises along i).
    const bool periodic_axis = lo_kind == periodic;
    if (!periodic_axis) {
      box.lo[D] = g + 1;
      box.hi[D] = g + n;
    }
    crosswind::detail::for_each_cell(
        "crosswind::poisson::Projection::correct", exec, box, KOKKOS_LAMBDA(const int i, const int j, const int k) {
          const int s = D == 0 ? i : (D == 1 ? j : k);  // face s - g, between cells s - 1 and s
          const int im = D == 0 ? i - 1 : i, jm = D == 1 ? j - 1 : j, km = D == 2 ? k - 1 : k;
          f(i, j, k) -= scale * ((phi(i, j, k) - phi(im, jm, km)) / static_cast<Scalar>(xc(s) - xc(s - 1)));
        });
    if (periodic_axis) return;
    for (int side = 0; side < 2; ++side) {
      const int kind = side == 0 ? lo_kind : hi_kind;
      if (kind != dirichlet) continue;  // Neumann: G = 0, the face velocity stays
      crosswind::detail::CellBox face{{g, g, g}, {hi[0], hi[1], hi[2]}};
      face.lo[D] = side == 0 ? g : g + n;
      face.hi[D] = face.lo[D] + 1;
      crosswind::detail::for_each_cell(
          "crosswind::poisson::Projection::correct_boundary", exec, face,
          KOKKOS_LAMBDA(const int i, const int j, const int k) {
            const int s = D == 0 ? i : (D == 1 ? j : k);
            const int im = D == 0 ? i - 1 : i, jm = D == 1 ? j - 1 : j, km = D == 2 ? k - 1 : k;
            const Scalar grad = s == g ? phi(i, j, k) / static_cast<Scalar>(0.5 * dx(s))
                                       : -phi(im, jm, km) / static_cast<Scalar>(0.5 * dx(s - 1));
            f(i, j, k) -= scale * grad;
          });
    }
  }

private:
  PoissonOperator<MemorySpace, Scalar> op_;
  int g_;
  int n_[3]{};
  typename grid_type::metric_view centres_[3], widths_[3];
};

} // namespace crosswind::poisson
