#pragma once
/// \file boundary_conditions.hpp
/// \brief The velocity boundary conditions of the flow on the non-periodic faces of the box:
/// ghost layers, the prescribed normal velocity, the convective outflow and the global
/// mass-flux correction.
///
/// Staggered placement. On a face normal to axis d, the normal component lies on the
/// boundary itself (face index 0 or n); the two tangential components have their first
/// point half a cell inside, and their ghosts mirror the interior across the face.
///
/// Ghosts, m = 1 … g layers (array index: boundary face b, ghost b ∓ m, mirror b ± m):
///   - normal component, every kind: q(b ∓ m) = 2 q(b) − q(b ± m), the odd reflection about
///     the boundary value (linear extrapolation for m = 1);
///   - tangential component, no_slip and dirichlet: q_ghost = 2 q_b − q_mirror, so the mean
///     across the face (the value on it) is the wall's or the inflow's q_b, to second order;
///     free_slip and outflow: q_ghost = q_mirror (zero normal gradient).
/// Normal velocity on the face: 0 for free_slip, the wall's for no_slip (0, checked), the
/// inflow's for dirichlet; for outflow the convective condition ∂u_n/∂t + U_c ∂u_n/∂n = 0
/// with U_c ≥ 0 the mean outward velocity over that face, discretised implicitly upwind
/// (u_b ← (u_b + λ u_in)/(1 + λ), λ = dt U_c/Δ, u_in the next face inward, Δ their distance),
/// which is stable at any dt.
///
/// Mass-flux correction. The Poisson problem is Neumann on all non-periodic faces, so it has
/// a solution only if the boundary fluxes balance. After the normal velocities of time n+1
/// are set, the net outward flux Q is removed by a uniform normal velocity −Q/A over the
/// outflow faces (area A); without outflow faces, over the Dirichlet faces, whose data then
/// change by the discretisation error of their flux balance (zero for an exactly balanced
/// inflow); with neither, Q is zero by construction (walls).
///
/// Order inside the solver: periodic halo first, then `fill_velocity_ghosts`, axes x, y, z,
/// each over the full extent of the other axes, so edges and corners are consistent.
/// Launches kernels on the given execution space, allocates nothing after construction; the
/// flux reductions return host scalars and block.

#include <array>

#include <Kokkos_Core.hpp>

#include <crosswind/core/error.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/boundary/inflow_contract.hpp>
#include <crosswind/flow/boundary/uniform_inflow.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace crosswind::flow {

/// \brief Boundary conditions of u, v, w (and zero-gradient ghosts of Cell fields) on one box.
/// \tparam Inflow the velocity of the Dirichlet faces (inflow_contract.hpp)
/// \tparam Scalar the value type of the fields; ghost values are computed in Scalar (the
///         inflow's and the wall's velocities, double, are rounded to it), the face fluxes
///         are accumulated in double
template <class Inflow = UniformInflow, class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space,
          class Scalar = double>
class BoundaryConditions {
  static_assert(check_valid_inflow<Inflow>());

public:
  using memory_space = MemorySpace;
  using scalar_type = Scalar;
  using field_type = grid::Field<Scalar, MemorySpace>;
  using grid_type = grid::RectilinearGrid<MemorySpace>;

  BoundaryConditions(const grid_type& grid, const BoxBoundary& boundary, const Inflow& inflow = {})
      : boundary_(boundary), inflow_(inflow), g_(grid.ghosts()) {
    boundary.check(grid);
    for (int d = 0; d < 3; ++d) {
      n_[d] = grid.cells(d);
      nodes_[d] = grid.nodes(d);
      centres_[d] = grid.centres(d);
      widths_[d] = grid.widths(d);
    }
    for (int f = 0; f < 6; ++f) {
      const int d = f / 2;
      double area = 1.0;
      for (int e = 0; e < 3; ++e)
        if (e != d) area *= grid.axis(e).length();
      area_[f] = area;
      const grid::Axis& a = grid.axis(d);
      plane_[f] = f % 2 ? a.node(a.cells()) : a.node(0);
      edge_width_[f] = f % 2 ? a.width(a.cells() - 1) : a.width(0);
      if (boundary.kind(f) == FaceKind::outflow) outflow_area_ += area;
      if (boundary.kind(f) == FaceKind::dirichlet) dirichlet_area_ += area;
    }
  }

  const BoxBoundary& boundary() const { return boundary_; }
  const Inflow& inflow() const { return inflow_; }
  /// Replaces the inflow (e.g. the gust's state at the new time level).
  void set_inflow(const Inflow& inflow) { inflow_ = inflow; }

  /// Ghosts of u, v, w at the non-periodic faces, at time t [s] for the Dirichlet data.
  template <class Exec>
  void fill_velocity_ghosts(const Exec& exec, const field_type& u, const field_type& v, const field_type& w,
                            double t) const {
    for (int f = 0; f < 6; ++f) {
      if (boundary_.kind(f) == FaceKind::periodic) continue;
      fill_ghosts<0>(exec, u, f, t);
      fill_ghosts<1>(exec, v, f, t);
      fill_ghosts<2>(exec, w, f, t);
    }
  }

  /// Zero-gradient ghosts of a Cell field (pressure, eddy viscosity) at the non-periodic faces.
  template <class Exec>
  void fill_cell_ghosts(const Exec& exec, const field_type& q) const {
    for (int f = 0; f < 6; ++f)
      if (boundary_.kind(f) != FaceKind::periodic) fill_ghosts<-1>(exec, q, f, 0.0);
  }

  /// Normal velocity on the no_slip, free_slip and dirichlet faces at time t [s].
  template <class Exec>
  void set_normal_velocity(const Exec& exec, const field_type& u, const field_type& v, const field_type& w,
                           double t) const {
    for (int f = 0; f < 6; ++f) {
      const FaceKind k = boundary_.kind(f);
      if (k == FaceKind::periodic || k == FaceKind::outflow) continue;
      const field_type& q = f / 2 == 0 ? u : (f / 2 == 1 ? v : w);
      set_normal(exec, q, f, t);
    }
  }

  /// Convective update over dt [s] of the normal velocity on the outflow faces (from the
  /// values at the old time level, which must still be in u, v, w).
  template <class Exec>
  void advance_outflow(const Exec& exec, const field_type& u, const field_type& v, const field_type& w,
                       double dt) const {
    for (int f = 0; f < 6; ++f) {
      if (boundary_.kind(f) != FaceKind::outflow) continue;
      const field_type& q = f / 2 == 0 ? u : (f / 2 == 1 ? v : w);
      const double speed = face_flux(exec, q, f) / area_[f];
      if (speed > 0.0) convect_outflow(exec, q, f, dt, speed);
    }
  }

  /// Net outward volume flux through the non-periodic faces [m³/s] (blocks).
  template <class Exec>
  double net_outflow(const Exec& exec, const field_type& u, const field_type& v, const field_type& w) const {
    double q = 0.0;
    for (int f = 0; f < 6; ++f)
      if (boundary_.kind(f) != FaceKind::periodic) q += face_flux(exec, f / 2 == 0 ? u : (f / 2 == 1 ? v : w), f);
    return q;
  }

  /// Removes the net outward flux (file comment); returns it as it was before [m³/s] (blocks).
  template <class Exec>
  double correct_mass_flux(const Exec& exec, const field_type& u, const field_type& v, const field_type& w) const {
    const double q = net_outflow(exec, u, v, w);
    const FaceKind target = outflow_area_ > 0.0 ? FaceKind::outflow : FaceKind::dirichlet;
    const double area = outflow_area_ > 0.0 ? outflow_area_ : dirichlet_area_;
    if (area <= 0.0 || q == 0.0) return q;
    for (int f = 0; f < 6; ++f)
      if (boundary_.kind(f) == target) shift_normal(exec, f / 2 == 0 ? u : (f / 2 == 1 ? v : w), f, -q / area);
    return q;
  }

  /// Outward volume flux through face f of its normal-velocity field q [m³/s] (blocks).
  template <class Exec>
  double face_flux(const Exec& exec, const field_type& q, int f) const {
    const int d = f / 2, side = f % 2, g = g_;
    const int b = side ? g + n_[d] : g;
    const double sign = side ? 1.0 : -1.0;
    const auto w0 = widths_[0], w1 = widths_[1], w2 = widths_[2];
    double s = 0.0;
    Kokkos::parallel_reduce(
        "crosswind::flow::BoundaryConditions::face_flux", face_points(exec, d, b),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double area = (d == 0 ? 1.0 : w0(i)) * (d == 1 ? 1.0 : w1(j)) * (d == 2 ? 1.0 : w2(k));
          acc += sign * area * static_cast<double>(q(i, j, k));
        },
        Kokkos::Sum<double>(s));
    return s;
  }

  // The members below launch kernels; they are public only because CUDA's extended lambdas
  // may not sit in private member functions. Not part of the interface.

  /// The interior points of the face plane at index b along axis d (one layer).
  template <class Exec>
  Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>> face_points(const Exec& exec, int d, int b) const {
    const int g = g_;
    int lo[3] = {g, g, g}, hi[3] = {g + n_[0], g + n_[1], g + n_[2]};
    lo[d] = b;
    hi[d] = b + 1;
    return Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(exec, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]});
  }

  /// C: the component q holds (0, 1, 2), or -1 for a Cell field.
  template <int C, class Exec>
  void fill_ghosts(const Exec& exec, const field_type& q, int f, double t) const {
    const int d = f / 2, side = f % 2, g = g_, n = n_[d];
    const FaceKind kind = boundary_.kind(f);
    const bool normal = C == d;
    const bool reflect = C >= 0 && (kind == FaceKind::no_slip || kind == FaceKind::dirichlet);
    const bool from_inflow = kind == FaceKind::dirichlet;
    const Scalar wall =
        static_cast<Scalar>(C >= 0 ? boundary_.faces[static_cast<std::size_t>(f)].wall_velocity[C < 0 ? 0 : C] : 0.0);
    const Inflow inflow = inflow_;
    const auto x0 = coordinates<C>(0), x1 = coordinates<C>(1), x2 = coordinates<C>(2);
    const double plane = plane_[f];
    int hi[3] = {static_cast<int>(q.extent(0)), static_cast<int>(q.extent(1)), static_cast<int>(q.extent(2))};
    hi[d] = g;
    Kokkos::parallel_for(
        "crosswind::flow::BoundaryConditions::fill_ghosts",
        Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(exec, {0, 0, 0}, {hi[0], hi[1], hi[2]}),
        KOKKOS_LAMBDA(const int a, const int bb, const int c) {
          int I[3] = {a, bb, c}, M[3] = {a, bb, c};
          const int m = I[d] + 1;
          if (normal) {
            const int b = side ? g + n : g;
            I[d] = side ? b + m : b - m;
            M[d] = side ? b - m : b + m;
            int B[3] = {a, bb, c};
            B[d] = b;
            q(I[0], I[1], I[2]) = Scalar(2) * q(B[0], B[1], B[2]) - q(M[0], M[1], M[2]);
            return;
          }
          I[d] = side ? g + n - 1 + m : g - m;
          M[d] = side ? g + n - m : g + m - 1;
          const Scalar mirror = q(M[0], M[1], M[2]);
          if (!reflect) {
            q(I[0], I[1], I[2]) = mirror;
            return;
          }
          Scalar qb = wall;
          if (from_inflow) {
            double X[3] = {x0(I[0]), x1(I[1]), x2(I[2])};
            X[d] = plane;
            qb = static_cast<Scalar>(inflow.velocity(f, C, t, X[0], X[1], X[2]));
          }
          q(I[0], I[1], I[2]) = Scalar(2) * qb - mirror;
        });
  }

  template <class Exec>
  void set_normal(const Exec& exec, const field_type& q, int f, double t) const {
    const int d = f / 2, side = f % 2;
    const int b = side ? g_ + n_[d] : g_;
    const FaceKind kind = boundary_.kind(f);
    const bool from_inflow = kind == FaceKind::dirichlet;
    const Inflow inflow = inflow_;
    const auto c0 = centres_[0], c1 = centres_[1], c2 = centres_[2];
    const double plane = plane_[f];
    Kokkos::parallel_for(
        "crosswind::flow::BoundaryConditions::set_normal", face_points(exec, d, b),
        KOKKOS_LAMBDA(const int i, const int j, const int k) {
          Scalar value = Scalar(0);  // free slip; a no-slip wall's normal velocity is 0 (checked)
          if (from_inflow) {
            double X[3] = {c0(i), c1(j), c2(k)};
            X[d] = plane;
            value = static_cast<Scalar>(inflow.velocity(f, d, t, X[0], X[1], X[2]));
          }
          q(i, j, k) = value;
        });
  }

  template <class Exec>
  void convect_outflow(const Exec& exec, const field_type& q, int f, double dt, double speed) const {
    const int d = f / 2, side = f % 2;
    const int b = side ? g_ + n_[d] : g_;
    const int inward = side ? -1 : 1;
    const Scalar lambda = static_cast<Scalar>(dt * speed / edge_width_[f]);
    Kokkos::parallel_for(
        "crosswind::flow::BoundaryConditions::convect_outflow", face_points(exec, d, b),
        KOKKOS_LAMBDA(const int i, const int j, const int k) {
          const Scalar in = q(d == 0 ? i + inward : i, d == 1 ? j + inward : j, d == 2 ? k + inward : k);
          q(i, j, k) = (q(i, j, k) + lambda * in) / (Scalar(1) + lambda);
        });
  }

  template <class Exec>
  void shift_normal(const Exec& exec, const field_type& q, int f, double outward) const {
    const int d = f / 2, side = f % 2;
    const int b = side ? g_ + n_[d] : g_;
    const Scalar delta = static_cast<Scalar>(side ? outward : -outward);
    Kokkos::parallel_for(
        "crosswind::flow::BoundaryConditions::shift_normal", face_points(exec, d, b),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { q(i, j, k) += delta; });
  }

private:
  // Coordinates of a field's points along axis e: nodes where it is normal to e, else centres.
  template <int C>
  const typename grid_type::metric_view& coordinates(int e) const {
    return C == e ? nodes_[e] : centres_[e];
  }

  BoxBoundary boundary_;
  Inflow inflow_;
  int g_;
  int n_[3]{};
  typename grid_type::metric_view nodes_[3], centres_[3], widths_[3];
  double area_[6]{}, plane_[6]{}, edge_width_[6]{};  // face area, coordinate, width of the cell inside
  double outflow_area_ = 0.0, dirichlet_area_ = 0.0;
};

} // namespace crosswind::flow
