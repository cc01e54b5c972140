#pragma once
/// \file poisson_operator.hpp
/// \brief The cell-centred pressure Poisson operator on a rectilinear grid, its boundary
/// conditions, and the volume-weighted reductions the solvers use.
///
/// Discretisation (the projection uses the same one, so that after u -= dt grad(phi) the
/// discrete divergence of u is the solver's residual). Along x, with cell widths dx_i,
/// centres xc_i, and the face i between cells i-1 and i:
///
///   face gradient   G_i = (phi_i - phi_{i-1}) / (xc_i - xc_{i-1})
///   divergence      (D F)_i = (F_{i+1} - F_i) / dx_i
///   L phi           = sum over the three axes of D G phi.
///
/// Boundary faces: periodic (the ghost cells hold the other end's values), Neumann (the
/// face gradient is zero), Dirichlet (phi = 0 on the face: G_0 = (phi_0 - 0) / (dx_0 / 2)
/// at the low face, G_n = (0 - phi_{n-1}) / (dx_{n-1} / 2) at the high one).
///
/// In stencil form, (L phi)_i = a^-_i phi_{i-1} + a^+_i phi_{i+1} - c_i phi_i per axis, with
/// a^-_i = 1 / (dx_i (xc_i - xc_{i-1})) (zero across a non-periodic boundary face) and
/// c_i = a^-_i + a^+_i plus 2 / dx_i^2 for a Dirichlet face of cell i (a periodic axis of
/// one cell, as on a coarse multigrid level of a thin box, couples a cell to itself: no
/// terms). V_i L is symmetric, so -L is symmetric positive (semi-)definite in the volume-weighted inner product
/// <a, b> = sum_i V_i a_i b_i, which is the one the solvers use.

#include <array>
#include <cmath>
#include <string>

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace crosswind::poisson {

/// Boundary condition of the pressure correction phi on one face of the box.
enum class BoundaryKind {
  periodic,   ///< both faces of a periodic axis of the grid
  neumann,    ///< zero normal gradient on the face (walls, inflow, symmetry)
  dirichlet,  ///< phi = 0 on the face (pressure outlet)
};

/// \brief Boundary conditions on the six faces of the box: `lo[d]` at the low end of axis d,
/// `hi[d]` at the high end.
struct PoissonBoundary {
  std::array<BoundaryKind, 3> lo{BoundaryKind::neumann, BoundaryKind::neumann, BoundaryKind::neumann};
  std::array<BoundaryKind, 3> hi{BoundaryKind::neumann, BoundaryKind::neumann, BoundaryKind::neumann};

  /// Periodic along the grid's periodic axes, `other` on every other face.
  template <class MemorySpace>
  static PoissonBoundary for_grid(const grid::RectilinearGrid<MemorySpace>& grid,
                                  BoundaryKind other = BoundaryKind::neumann) {
    PoissonBoundary b;
    for (int d = 0; d < 3; ++d) b.lo[d] = b.hi[d] = grid.periodic(d) ? BoundaryKind::periodic : other;
    return b;
  }

  /// True when no face is Dirichlet: L is singular, its null space the constants.
  bool singular() const {
    for (int d = 0; d < 3; ++d)
      if (lo[d] == BoundaryKind::dirichlet || hi[d] == BoundaryKind::dirichlet) return false;
    return true;
  }
};

namespace detail {

/// The device-copyable part of the operator: per-axis 1-D stencil coefficients, read in
/// kernels by value. Array indices follow the grid (interior cell i at index i + g).
/// The coefficients are computed in double from the (double) grid metrics and stored in
/// Scalar, so that a float operator does float arithmetic in its kernels.
template <class MemorySpace, class Scalar = double>
struct Stencil {
  using scalar_type = Scalar;
  using coef_view = Kokkos::View<Scalar*, MemorySpace>;
  coef_view lo[3], hi[3], centre[3], width[3];
  int n[3]{}, g = 1;

  template <class View>
  KOKKOS_FORCEINLINE_FUNCTION Scalar off_diagonal(const View& p, int i, int j, int k) const {
    // A zero coefficient (non-periodic boundary face) never uses the ghost, whatever it
    // holds (NaN included): the neighbour is read unconditionally (every array has a ghost
    // layer, so the read is in bounds) and selected away, a form that vectorises.
    const Scalar zero(0);
    const Scalar ax = lo[0](i), bx = hi[0](i), ay = lo[1](j), by = hi[1](j), az = lo[2](k), bz = hi[2](k);
    const Scalar pxm = p(i - 1, j, k), pxp = p(i + 1, j, k), pym = p(i, j - 1, k), pyp = p(i, j + 1, k),
                 pzm = p(i, j, k - 1), pzp = p(i, j, k + 1);
    Scalar s = zero;
    s += ax != zero ? ax * pxm : zero;
    s += bx != zero ? bx * pxp : zero;
    s += ay != zero ? ay * pym : zero;
    s += by != zero ? by * pyp : zero;
    s += az != zero ? az * pzm : zero;
    s += bz != zero ? bz * pzp : zero;
    return s;
  }
  /// The two off-diagonal terms along axis d alone.
  template <class View>
  KOKKOS_FORCEINLINE_FUNCTION Scalar off_diagonal_along(const View& p, int i, int j, int k, int d) const {
    const Scalar zero(0);
    Scalar s = zero;
    if (d == 0) {
      const Scalar a = lo[0](i), b = hi[0](i);
      if (a != zero) s += a * p(i - 1, j, k);
      if (b != zero) s += b * p(i + 1, j, k);
    } else if (d == 1) {
      const Scalar a = lo[1](j), b = hi[1](j);
      if (a != zero) s += a * p(i, j - 1, k);
      if (b != zero) s += b * p(i, j + 1, k);
    } else {
      const Scalar a = lo[2](k), b = hi[2](k);
      if (a != zero) s += a * p(i, j, k - 1);
      if (b != zero) s += b * p(i, j, k + 1);
    }
    return s;
  }
  KOKKOS_FORCEINLINE_FUNCTION Scalar diagonal(int i, int j, int k) const {
    return centre[0](i) + centre[1](j) + centre[2](k);
  }
  /// The Gauss-Seidel value of cell (i, j, k): the p that satisfies row (i, j, k) of
  /// L p = b with its neighbours held.
  template <class View, class RhsView>
  KOKKOS_FORCEINLINE_FUNCTION Scalar point_update(const View& p, const RhsView& b, int i, int j, int k) const {
    return (off_diagonal(p, i, j, k) - b(i, j, k)) / diagonal(i, j, k);
  }
  template <class View>
  KOKKOS_FORCEINLINE_FUNCTION Scalar apply_at(const View& p, int i, int j, int k) const {
    return off_diagonal(p, i, j, k) - diagonal(i, j, k) * p(i, j, k);
  }
  KOKKOS_FORCEINLINE_FUNCTION Scalar volume(int i, int j, int k) const { return width[0](i) * width[1](j) * width[2](k); }
};

} // namespace detail

/// \brief L phi of the module comment on the interior cells of a grid.
///
/// Holds its coefficients and its halo; `apply` and `residual` launch kernels on the given
/// execution space instance, allocate nothing and do not fence. The reductions (`dot`,
/// `norm`, `mean`) return a host scalar and so block until their kernel is done.
/// \tparam MemorySpace where the grid's metrics and the fields live
/// \tparam Scalar      the value type of the fields and of the stencil coefficients; the
///                     reductions accumulate in double whatever it is
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space, class Scalar = double>
class PoissonOperator {
public:
  using memory_space = MemorySpace;
  using scalar_type = Scalar;
  using stencil_type = detail::Stencil<MemorySpace, Scalar>;
  using field_type = grid::Field<Scalar, MemorySpace>;
  using grid_type = grid::RectilinearGrid<MemorySpace>;

  /// \param grid the grid (its metrics are copied into coefficient Views)
  /// \param boundary conditions per face; periodic faces must be exactly the faces of the
  ///        grid's periodic axes
  PoissonOperator(const grid_type& grid, const PoissonBoundary& boundary)
      : halo_(grid), boundary_(boundary) {
    static const char* names[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) {
      const bool plo = boundary.lo[d] == BoundaryKind::periodic, phi = boundary.hi[d] == BoundaryKind::periodic;
      CROSSWIND_REQUIRE(plo == grid.periodic(d) && phi == grid.periodic(d),
                        "poisson: the {} faces are {} periodic, but the grid's {} axis is {}periodic", names[d],
                        plo && phi ? "both" : (plo || phi ? "only one" : "not"), names[d],
                        grid.periodic(d) ? "" : "not ");
      build_axis(grid, d, names[d]);
    }
  }

  const stencil_type& stencil() const { return st_; }
  const PoissonBoundary& boundary() const { return boundary_; }
  int cells(int d) const { return st_.n[d]; }
  int ghosts() const { return st_.g; }
  bool periodic(int d) const { return boundary_.lo[d] == BoundaryKind::periodic; }
  bool singular() const { return boundary_.singular(); }

  /// Fills the periodic ghosts of `phi` (the only part of phi it writes).
  template <class Exec>
  void fill_ghosts(const Exec& exec, const field_type& phi) const {
    halo_.template exchange<grid::Cell>(exec, phi);
  }

  /// out = L phi on the interior cells; fills phi's periodic ghosts first.
  template <class Exec>
  void apply(const Exec& exec, const field_type& phi, const field_type& out) const {
    fill_ghosts(exec, phi);
    const auto st = st_;
    crosswind::detail::for_each_cell(
        "crosswind::poisson::PoissonOperator::apply", exec, interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { out(i, j, k) = st.apply_at(phi, i, j, k); });
  }
  void apply(const field_type& phi, const field_type& out) const { apply(Kokkos::DefaultExecutionSpace(), phi, out); }

  /// r = rhs - L phi on the interior cells; fills phi's periodic ghosts first.
  template <class Exec>
  void residual(const Exec& exec, const field_type& rhs, const field_type& phi, const field_type& r) const {
    fill_ghosts(exec, phi);
    const auto st = st_;
    crosswind::detail::for_each_cell(
        "crosswind::poisson::PoissonOperator::residual", exec, interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { r(i, j, k) = rhs(i, j, k) - st.apply_at(phi, i, j, k); });
  }
  void residual(const field_type& rhs, const field_type& phi, const field_type& r) const {
    residual(Kokkos::DefaultExecutionSpace(), rhs, phi, r);
  }

  /// Volume-weighted inner product sum_i V_i a_i b_i over the interior (blocks).
  template <class Exec>
  double dot(const Exec& exec, const field_type& a, const field_type& b) const {
    const auto st = st_;
    return crosswind::detail::sum_cells(
        "crosswind::poisson::PoissonOperator::dot", exec, interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          acc += static_cast<double>(st.volume(i, j, k) * a(i, j, k) * b(i, j, k));
        });
  }
  /// Volume-weighted 2-norm sqrt(<a, a>) (blocks).
  template <class Exec>
  double norm(const Exec& exec, const field_type& a) const {
    const double s = dot(exec, a, a);
    return s > 0.0 ? std::sqrt(s) : 0.0;
  }
  /// Volume-weighted mean of `a` over the interior (blocks).
  template <class Exec>
  double mean(const Exec& exec, const field_type& a) const {
    const auto st = st_;
    const double s = crosswind::detail::sum_cells(
        "crosswind::poisson::PoissonOperator::mean", exec, interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          acc += static_cast<double>(st.volume(i, j, k) * a(i, j, k));
        });
    return s / volume_;
  }
  /// a -= its volume-weighted mean (blocks for the mean).
  template <class Exec>
  void remove_mean(const Exec& exec, const field_type& a) const {
    const Scalar m = static_cast<Scalar>(mean(exec, a));
    crosswind::detail::for_each_cell(
        "crosswind::poisson::PoissonOperator::remove_mean", exec, interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { a(i, j, k) -= m; });
  }
  /// Total volume of the interior cells [m³].
  double volume() const { return volume_; }

  /// The interior cells as a box of array indices (for crosswind::detail::for_each_cell).
  crosswind::detail::CellBox interior_box() const {
    const int g = st_.g;
    return crosswind::detail::CellBox{{g, g, g}, {g + st_.n[0], g + st_.n[1], g + st_.n[2]}};
  }

  /// The interior cells as an MDRange on `exec`.
  template <class Exec>
  Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>> interior(const Exec& exec) const {
    const int g = st_.g;
    return Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(exec, {g, g, g}, {g + st_.n[0], g + st_.n[1], g + st_.n[2]});
  }

private:
  void build_axis(const grid_type& grid, int d, const char* name) {
    const int n = grid.cells(d), g = grid.ghosts();
    st_.n[d] = n;
    st_.g = g;
    auto xc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.centres(d));
    auto dx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.widths(d));
    const std::string axis = name;
    using coef_view = typename stencil_type::coef_view;
    coef_view lo("crosswind::poisson::coef_lo_" + axis, n + 2 * g), hi("crosswind::poisson::coef_hi_" + axis, n + 2 * g),
        ce("crosswind::poisson::coef_centre_" + axis, n + 2 * g), w("crosswind::poisson::width_" + axis, n + 2 * g);
    auto hlo = Kokkos::create_mirror_view(lo), hhi = Kokkos::create_mirror_view(hi), hce = Kokkos::create_mirror_view(ce),
         hw = Kokkos::create_mirror_view(w);
    double length = 0.0;
    for (int s = 0; s < n + 2 * g; ++s) {
      hlo(s) = hhi(s) = hce(s) = Scalar(0);
      hw(s) = static_cast<Scalar>(dx(s));
    }
    for (int i = 0; i < n; ++i) {
      const int s = i + g;
      length += dx(s);
      double a_lo = 1.0 / (dx(s) * (xc(s) - xc(s - 1))), a_hi = 1.0 / (dx(s) * (xc(s + 1) - xc(s)));
      double c = 0.0;
      if (i == 0 && boundary_.lo[d] != BoundaryKind::periodic) {
        a_lo = 0.0;
        if (boundary_.lo[d] == BoundaryKind::dirichlet) c += 2.0 / (dx(s) * dx(s));
      }
      if (i == n - 1 && boundary_.hi[d] != BoundaryKind::periodic) {
        a_hi = 0.0;
        if (boundary_.hi[d] == BoundaryKind::dirichlet) c += 2.0 / (dx(s) * dx(s));
      }
      if (n == 1 && boundary_.lo[d] == BoundaryKind::periodic) a_lo = a_hi = 0.0;  // coupled to itself: cancels
      c += a_lo + a_hi;
      hlo(s) = static_cast<Scalar>(a_lo);
      hhi(s) = static_cast<Scalar>(a_hi);
      hce(s) = static_cast<Scalar>(c);
    }
    Kokkos::deep_copy(lo, hlo);
    Kokkos::deep_copy(hi, hhi);
    Kokkos::deep_copy(ce, hce);
    Kokkos::deep_copy(w, hw);
    st_.lo[d] = lo;
    st_.hi[d] = hi;
    st_.centre[d] = ce;
    st_.width[d] = w;
    volume_ = (d == 0 ? 1.0 : volume_) * length;
  }

  stencil_type st_;
  grid::LocalHalo<MemorySpace> halo_;
  PoissonBoundary boundary_;
  double volume_ = 1.0;
};

} // namespace crosswind::poisson
