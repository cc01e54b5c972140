#pragma once
/// \file surface_loads.hpp
/// \brief Force and moment on a body from the surface pressure and the wall shear stress,
/// interpolated to the triangles of its surface; the surface pressure per triangle for the
/// Cp output (.vtp, body/vtp_writer.hpp).
///
/// Per triangle (centroid x_s, outward unit normal n, area A, placed by the body's pose):
///  - h_n = Σ_d |n_d| h_d, the extent along n of the cell holding x_s;
///  - the surface pressure from two points out along the normal, at δ_p = 2 h_n and 2 δ_p,
///    by linear extrapolation, p_s = 2 p(x_s + δ_p n) − p(x_s + 2 δ_p n), each p from fluid
///    cell centres only (`fluid_pressure`). Why 2 h_n: the cells within about half a cell of
///    the surface have all their faces forced, and their pressure drifts with the body's
///    interior (no velocity depends on it); at h_n the cylinder's pressure drag at Re 40
///    came out negative, at 1.5 h_n 3 % above the 2 h_n value (Cd_p 0.999, the published
///    value about 1.0);
///  - the wall shear from the velocity relative to the body, u_r = u − u_b, tangential part
///    u_t = u_r − (u_r·n) n, at δ_u = 1.5 h_n and 2 δ_u, with u_t(0) = 0 and a
///    quadratic through the three: ∂u_t/∂n|_0 = (4 u_t(δ_u) − u_t(2δ_u)) / (2 δ_u);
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
  double velocity_offset = 1.5;  ///< δ_u / h_n: where the shear is sampled (and at 2 δ_u)
  double pressure_offset = 2.0;  ///< δ_p / h_n: where the pressure is sampled (and at 2 δ_p)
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
    CROSSWIND_REQUIRE(params.velocity_offset > 0.0 && params.pressure_offset > 0.0,
                      "surface loads: the sampling offsets must be > 0, got {} and {} cell extents",
                      params.velocity_offset, params.pressure_offset);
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
  }

  int triangle_count() const { return static_cast<int>(geometry_.extent(0)); }

  /// p at x from the cell centres that are fluid only (trilinear weights of the other
  /// corners set to 0, the rest renormalised; none left: the plain interpolation). A cell is
  /// taken as fluid when its centre lies at least half its largest width outside the body:
  /// nearer, all six of its faces may be forced (solid or interface points), and then its
  /// pressure belongs to the body's interior, which no velocity depends on (forced values
  /// exclude p) and which drifts with the projection's increments — by about 40 per unit
  /// time at the front of a cylinder at Re 40.
  template <class View, class Points, class Placed>
  KOKKOS_INLINE_FUNCTION static double fluid_pressure(const View& p, const Points& cx, const Points& cy, const Points& cz,
                                                      const Points& wx, const Points& wy, const Points& wz,
                                                      const Placed& placed, const Vec3& x) {
    double a, b, c;
    const int i = grid::locate(cx, x.x, a), j = grid::locate(cy, x.y, b), k = grid::locate(cz, x.z, c);
    double sum = 0.0, weight = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
      const double w = (di ? a : 1.0 - a) * (dj ? b : 1.0 - b) * (dk ? c : 1.0 - c);
      const double h = math::max(wx(i + di), math::max(wy(j + dj), wz(k + dk)));
      if (placed.distance(cx(i + di), cy(j + dj), cz(k + dk)) < 0.5 * h) continue;
      sum += w * static_cast<double>(p(i + di, j + dj, k + dk));
      weight += w;
    }
    return weight > 1e-12 ? sum / weight : grid::trilinear(p, i, j, k, a, b, c);
  }

  /// \brief The loads on the body at its pose `motion` from the fields (ghosts filled, as
  /// after a solver step) and the kinematic viscosity ν [m²/s]. Blocks (6 scalars to the
  /// host).
  template <class Exec, class Scalar, class Body>
  BodyLoads evaluate(const Exec& exec, const grid::StaggeredFields<Scalar, MemSpace>& fields,
                     const DirectForcing<Body, MemSpace, Scalar>& forcing, double nu) {
    const RigidMotion& motion = forcing.motion();
    const auto placed = forcing.placed();
    const body::RigidTransform<Unit> pose(Unit{}, motion.placement);
    const double velocity_offset = params_.velocity_offset, pressure_offset = params_.pressure_offset;
    const RigidVelocity ub(motion);
    const Vec3 xm = pose.to_query_frame(params_.moment_centre);
    const auto geo = geometry_;
    const auto ps = pressure_;
    const auto u = fields.u, v = fields.v, w = fields.w, p = fields.p;
    const auto nx = grid_.nodes(0), ny = grid_.nodes(1), nz = grid_.nodes(2);
    const auto cx = grid_.centres(0), cy = grid_.centres(1), cz = grid_.centres(2);
    const auto wx = grid_.widths(0), wy = grid_.widths(1), wz = grid_.widths(2);
    const double rho = params_.density;
    double s[6] = {0, 0, 0, 0, 0, 0};
    Kokkos::parallel_reduce(
        "crosswind::ibm::SurfaceLoads::evaluate", Kokkos::RangePolicy<Exec>(exec, 0, triangle_count()),
        KOKKOS_LAMBDA(const int t, double& fx, double& fy, double& fz, double& mx, double& my, double& mz) {
          const Vec3 xs = pose.to_query_frame(Vec3{geo(t, 0), geo(t, 1), geo(t, 2)});
          const Vec3 n = pose.to_query_frame(Vec3{geo(t, 3), geo(t, 4), geo(t, 5)}) - pose.translation;
          const double area = geo(t, 6);
          // h_n = Σ |n_d| h_d, the extent along n of the cell holding x_s: the trilinear
          // stencil of a point at δ out along n reaches δ − h_n deep.
          double a;
          const double hn = math::abs(n.x) * wx(grid::locate(nx, xs.x, a)) + math::abs(n.y) * wy(grid::locate(ny, xs.y, a)) +
                            math::abs(n.z) * wz(grid::locate(nz, xs.z, a));
          const double dv = velocity_offset * hn, dp = pressure_offset * hn;
          double p_at[2];
          Vec3 ut[2];
          for (int q = 0; q < 2; ++q) {
            const Vec3 xp = xs + ((q + 1) * dp) * n, xv = xs + ((q + 1) * dv) * n;
            p_at[q] = fluid_pressure(p, cx, cy, cz, wx, wy, wz, placed, xp);
            const Vec3 vel{grid::interpolate(u, nx, cy, cz, xv.x, xv.y, xv.z), grid::interpolate(v, cx, ny, cz, xv.x, xv.y, xv.z),
                           grid::interpolate(w, cx, cy, nz, xv.x, xv.y, xv.z)};
            const Vec3 rel = vel - ub.at(xv);
            ut[q] = rel - dot(rel, n) * n;
          }
          const double p_s = 2.0 * p_at[0] - p_at[1];
          ps(t) = p_s;
          const Vec3 shear = (nu / (2.0 * dv)) * (4.0 * ut[0] - ut[1]);  // ν ∂u_t/∂n at the wall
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

private:
  // A body with no surface: only its pose's transform is used.
  struct Unit {
    KOKKOS_INLINE_FUNCTION double distance(double, double, double) const { return 0.0; }
  };

  grid_type grid_;
  SurfaceLoadParams params_;
  array_type geometry_;  // per triangle: centroid (3), outward normal (3), area (body frame)
  Kokkos::View<double*, MemSpace> pressure_;
};

} // namespace crosswind::ibm
