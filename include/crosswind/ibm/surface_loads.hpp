#pragma once
/// \file surface_loads.hpp
/// \brief Force and moment on a body from the surface pressure and the wall shear stress,
/// interpolated to the triangles of its surface; the surface pressure per triangle for the
/// Cp output (.vtp, body/vtp_writer.hpp).
///
/// Per triangle (centroid x_s, outward unit normal n, area A, placed by the body's pose):
///  - two points out along the normal, x_1 = x_s + δ n and x_2 = x_s + 2δ n, δ = 1.5 cell
///    widths at the body by default: far enough that their interpolation stencils hold no
///    point deeper than half a cell inside the forced layer (grid/point_interpolation.hpp);
///  - the surface pressure by linear extrapolation, p_s = 2 p(x_1) − p(x_2);
///  - the wall shear from the velocity relative to the body, u_r = u − u_b, tangential part
///    u_t = u_r − (u_r·n) n, with u_t(0) = 0 (no slip) and a quadratic through the three
///    points: ∂u_t/∂n|_0 = (4 u_t(x_1) − u_t(x_2)) / (2δ);
///  - the traction on the body t = ρ (−p_s n + ν ∂u_t/∂n) (the normal viscous stress
///    vanishes at a rigid no-slip wall by continuity), F = Σ t A, M = Σ (x_s − x_m) × t A.
/// Everything is reduced on the device (6 sums); the per-triangle p_s stays in a View and
/// reaches the host only when `surface_pressure` is asked for.

#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/point_interpolation.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/ibm/rigid_motion.hpp>

namespace crosswind::ibm {

/// Parameters of the surface integration.
struct SurfaceLoadParams {
  double density = 1.0;  ///< ρ [kg/m³]
  double offset = 0.0;   ///< δ [m]; 0: 1.5 times the largest cell width found at the surface
  Vec3 moment_centre{};  ///< x_m in the body frame [m]
};

/// \brief Surface integration of pressure and shear over a triangulated body surface.
template <class MemSpace = Kokkos::DefaultExecutionSpace::memory_space>
class SurfaceLoads {
public:
  using grid_type = grid::RectilinearGrid<MemSpace>;
  using array_type = Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace>;

  /// \param surface the body's surface in the body frame (its vertices and faces are read
  ///                on the host, here only)
  template <class SurfaceMemSpace>
  SurfaceLoads(const grid_type& grid, const body::TriangleSurface<SurfaceMemSpace>& surface,
               const SurfaceLoadParams& params = {})
      : grid_(grid), params_(params) {
    CROSSWIND_REQUIRE(params.density > 0.0, "surface loads: the density must be positive, got {}", params.density);
    CROSSWIND_REQUIRE(params.offset >= 0.0, "surface loads: the offset must be >= 0 m, got {}", params.offset);
    const int n = surface.triangle_count();
    geometry_ = array_type(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::ibm::SurfaceLoads::geometry"), n, 7);
    pressure_ = Kokkos::View<double*, MemSpace>("crosswind::ibm::SurfaceLoads::pressure", n);
    auto h = Kokkos::create_mirror_view(geometry_);
    const auto& v = surface.vertices();
    const auto& f = surface.faces();
    for (int t = 0; t < n; ++t) {
      const body::Vec3 a = v[f[t][0]], b = v[f[t][1]], c = v[f[t][2]];
      const body::Vec3 centroid = (1.0 / 3.0) * (a + b + c);
      const body::Vec3 normal2 = cross(b - a, c - a);  // outward (TriangleSurface orients it), |.| = 2 A
      const double area = 0.5 * norm(normal2);
      const body::Vec3 nrm = normalized(normal2);
      const double row[7] = {centroid.x, centroid.y, centroid.z, nrm.x, nrm.y, nrm.z, area};
      for (int k = 0; k < 7; ++k) h(t, k) = row[k];
    }
    Kokkos::deep_copy(geometry_, h);
    if (params_.offset == 0.0) {
      // The widest cell containing a triangle's centroid, along any axis (the body in its
      // own frame, placed at the origin: the grid near it is what matters, so take the
      // largest width of the grid's cells that a centroid bounding box spans).
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for (int t = 0; t < n; ++t)
        for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], h(t, d)), hi[d] = std::max(hi[d], h(t, d));
      widest_ = 0.0;
      span_lo_ = {lo[0], lo[1], lo[2]};
      span_hi_ = {hi[0], hi[1], hi[2]};
    }
  }

  int triangle_count() const { return static_cast<int>(geometry_.extent(0)); }

  /// \brief The loads on the body at its pose `motion` from the fields (ghosts filled, as
  /// after a solver step) and the kinematic viscosity ν [m²/s]. Blocks (6 scalars to the
  /// host).
  template <class Exec, class Scalar>
  BodyLoads evaluate(const Exec& exec, const grid::StaggeredFields<Scalar, MemSpace>& fields, const RigidMotion& motion,
                     double nu) {
    const body::RigidTransform<Unit> pose(Unit{}, motion.placement);
    if (params_.offset == 0.0 && widest_ == 0.0) widest_ = widest_cell_near(pose);
    const double delta = params_.offset > 0.0 ? params_.offset : 1.5 * widest_;
    const RigidVelocity ub(motion);
    const Vec3 xm = pose.to_query_frame(params_.moment_centre);
    const auto geo = geometry_;
    const auto ps = pressure_;
    const auto u = fields.u, v = fields.v, w = fields.w, p = fields.p;
    const auto nx = grid_.nodes(0), ny = grid_.nodes(1), nz = grid_.nodes(2);
    const auto cx = grid_.centres(0), cy = grid_.centres(1), cz = grid_.centres(2);
    const double rho = params_.density;
    double s[6] = {0, 0, 0, 0, 0, 0};
    Kokkos::parallel_reduce(
        "crosswind::ibm::SurfaceLoads::evaluate", Kokkos::RangePolicy<Exec>(exec, 0, triangle_count()),
        KOKKOS_LAMBDA(const int t, double& fx, double& fy, double& fz, double& mx, double& my, double& mz) {
          const Vec3 xs = pose.to_query_frame(Vec3{geo(t, 0), geo(t, 1), geo(t, 2)});
          const Vec3 n = pose.to_query_frame(Vec3{geo(t, 3), geo(t, 4), geo(t, 5)}) - pose.translation;
          const double area = geo(t, 6);
          double p_at[2];
          Vec3 ut[2];
          for (int q = 0; q < 2; ++q) {
            const Vec3 x = xs + ((q + 1) * delta) * n;
            p_at[q] = grid::interpolate(p, cx, cy, cz, x.x, x.y, x.z);
            const Vec3 vel{grid::interpolate(u, nx, cy, cz, x.x, x.y, x.z), grid::interpolate(v, cx, ny, cz, x.x, x.y, x.z),
                           grid::interpolate(w, cx, cy, nz, x.x, x.y, x.z)};
            const Vec3 rel = vel - ub.at(x);
            ut[q] = rel - dot(rel, n) * n;
          }
          const double p_s = 2.0 * p_at[0] - p_at[1];
          ps(t) = p_s;
          const Vec3 shear = (nu / (2.0 * delta)) * (4.0 * ut[0] - ut[1]);  // ν ∂u_t/∂n at the wall
          const Vec3 traction = rho * ((-p_s) * n + shear);
          const Vec3 df = area * traction;
          const Vec3 dm = cross(xs - xm, df);
          fx += df.x, fy += df.y, fz += df.z, mx += dm.x, my += dm.y, mz += dm.z;
        },
        Kokkos::Sum<double>(s[0]), Kokkos::Sum<double>(s[1]), Kokkos::Sum<double>(s[2]), Kokkos::Sum<double>(s[3]),
        Kokkos::Sum<double>(s[4]), Kokkos::Sum<double>(s[5]));
    BodyLoads loads;
    loads.force = {s[0], s[1], s[2]};
    loads.moment = {s[3], s[4], s[5]};
    loads.moment_centre = xm;
    loads.time = 0.0;
    loads.forced_points = 0;
    return loads;
  }

  /// The kinematic surface pressure p_s per triangle [m²/s²] of the last `evaluate`, in the
  /// order of the surface's `faces()` (copied to the host).
  std::vector<double> surface_pressure() const {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), pressure_);
    return std::vector<double>(h.data(), h.data() + h.extent(0));
  }

  /// δ used by the last evaluation [m].
  double offset() const { return params_.offset > 0.0 ? params_.offset : 1.5 * widest_; }

private:
  // A body with no surface: only its pose's transform is used.
  struct Unit {
    KOKKOS_INLINE_FUNCTION double distance(double, double, double) const { return 0.0; }
  };

  // The largest cell width, along any axis, of the cells the placed surface's bounding box
  // covers (the corners of the body-frame box of centroids, placed).
  double widest_cell_near(const body::RigidTransform<Unit>& pose) const {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c{corner & 1 ? span_hi_.x : span_lo_.x, corner & 2 ? span_hi_.y : span_lo_.y,
                   corner & 4 ? span_hi_.z : span_lo_.z};
      const Vec3 x = pose.to_query_frame(c);
      const double xa[3] = {x.x, x.y, x.z};
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], xa[d]), hi[d] = std::max(hi[d], xa[d]);
    }
    double widest = 0.0;
    for (int d = 0; d < 3; ++d) {
      const grid::Axis& a = grid_.axis(d);
      for (int i = 0; i < a.cells(); ++i)
        if (a.node(i + 1) >= lo[d] && a.node(i) <= hi[d]) widest = std::max(widest, a.width(i));
    }
    CROSSWIND_REQUIRE(widest > 0.0, "surface loads: the body's surface lies outside the grid");
    return widest;
  }

  grid_type grid_;
  SurfaceLoadParams params_;
  array_type geometry_;  // per triangle: centroid (3), outward normal (3), area (body frame)
  Kokkos::View<double*, MemSpace> pressure_;
  double widest_ = 0.0;
  Vec3 span_lo_{}, span_hi_{};
};

} // namespace crosswind::ibm
