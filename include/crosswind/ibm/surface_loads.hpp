#pragma once
/// \file surface_loads.hpp
/// \brief Force and moment on a body from the surface pressure and the wall shear stress,
/// interpolated to the triangles of its surface; the surface pressure per triangle for the
/// Cp output (.vtp, body/vtp_writer.hpp).
///
/// Per triangle (centroid x_s, outward unit normal n, area A, placed by the body's pose),
/// with h_n = Σ_d |n_d| h_d the extent along n of the cell holding x_s (the trilinear
/// stencil of a point at δ out along n reaches δ − h_n deep): the traction on the body
/// t = ρ σ·n = ρ (−p n + ν (∇u + ∇uᵀ) n) is sampled at three points out along the normal,
/// at δ_k = δ_0 + k h_n (k = 0, 1, 2; δ_0 = 1.5 h_n for the viscous part, 0.5 h_n for the
/// pressure), and extrapolated to the wall by the quadratic through them; F = Σ t A,
/// M = Σ (x_s − x_m) × t A. The pressure
/// samples come from fluid cell centres only (`fluid_pressure`), the velocity gradients from
/// central differences of the trilinear interpolant (`viscous_traction`).
///
/// Why the stress is extrapolated from outside instead of differentiated at the wall. The
/// direct forcing sets the interface points (φ > 0: on the fluid side of the surface) by
/// interpolation along grid lines, not by the momentum equation, and the body's force
/// reaches the fluid partly as the forcing at those points, spread over a layer about a
/// cell thick outside φ = 0. Inside that layer the velocity is a piecewise-linear
/// construction whose slope is not the flow's wall shear; only beyond it does the discrete
/// flow obey the Navier–Stokes equations. We measured this on the cylinder at Re 40: the
/// momentum flux plus stress through circles 2 to 12 cells out gives the momentum balance's
/// drag to 0.1 % (D/h = 20 and 40; 0.4 % at 10), so the force is right in the free fluid,
/// while the old estimate (u_t sampled at 1.5 and 3 h_n, a quadratic through u_t = 0 at the
/// wall; p extrapolated linearly from 2 and 4 h_n) fell short by 11.8, 8.7 and 4.5 % at
/// D/h = 10, 20, 40 — first order in h, the mark of an error confined to a layer a cell
/// thick — mostly in the friction (Cd_f 0.47 against 0.55 at D/h = 20). The stress σ·n is smooth in
/// the free fluid, so the quadratic extrapolation of its samples errs by O(δ³ ∂³σ/∂n³);
/// the total now falls short of the momentum balance by 2.5, 1.1 and 1.1 % at D/h = 10,
/// 20, 40. Why δ_0 = 1.5 h_n for the viscous stress: from 1 h_n the first stencil reads
/// forced values and the friction drops 4 % (D/h = 20); from 2 h_n it moves 0.2 %. Why a
/// quadratic: the stress varies across the boundary layer (a few cells thick at Re 40,
/// D/h = 20); the line through 1.5 and 3 h_n put Cd_f 7 % under the quadratic's. Why the
/// pressure from 0.5 h_n: it has no forced layer (the cells outside the body are the
/// projection's; the interior is kept out by the fluid-cell rule), and the farther out it
/// starts the more of the outer flow's curvature the quadratic carries: from 1.5 h_n
/// Cd_p fell from 1.01 to 0.90 at D/h = 10 (the total 9.6 % short).
/// The limit: the viscous samples must lie inside the boundary layer, 1.5–3.5 h_n out. On
/// the sphere at Re 100, D/h = 16 (D/√Re = 1.6 cells, h_n up to 1.7 h) they reach across
/// and beyond it, the friction depends on where it is sampled (Cd_f 0.62, 0.53, 0.43 from 1,
/// 1.5, 2 h_n) and the total is 10 % under the momentum balance. At D/h = 24 (D/√Re = 2.4
/// cells) the same offsets give 0.63, 0.63, 0.60 and the total is within 2 % of it, so the
/// sphere's validation grid is D/h = 24 (the cylinder was within 2.5 % already at D/√Re =
/// 1.6 cells, D/h = 10; why the sphere needs more is not isolated). The stress plus
/// momentum flux through a surface 2–4 cells out in the free fluid gives the momentum
/// balance's drag to 0.4 % even at D/h = 16, so the flow carries the right force there.
/// The normal viscous stress is kept: it vanishes at a rigid no-slip wall but not at the
/// samples, so it is extrapolated with the rest. A rigid motion has no strain rate, so the
/// absolute velocity serves for the gradients.
/// (The study: tests/ibm/study/, numbers in docs/validation.md, "Immersed bodies".)
///
/// Everything is reduced on the device (6 sums); the per-triangle wall pressure p_s stays in
/// a View and reaches the host only when `surface_pressure` is asked for.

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
  double velocity_offset = 1.5;  ///< δ_u / h_n: the first of the viscous-stress samples (then δ_u + h_n, δ_u + 2 h_n)
  double pressure_offset = 0.5;  ///< δ_p / h_n: the first of the pressure samples (then δ_p + h_n, δ_p + 2 h_n)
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
  /// taken as fluid when its centre lies at least half its width outside the body, the width
  /// max_d |n_d| h_d / max_d |n_d| along the surface normal n's main axes (the largest width
  /// on a uniform grid; the in-plane one on a quasi-2-D grid, whose one wide cell across the
  /// span would otherwise exclude everything): nearer, all six of its faces may be forced
  /// (solid or interface points), and then its pressure belongs to the body's interior,
  /// which no velocity depends on (forced values exclude p) and which drifts with the
  /// projection's increments — by about 40 per unit time at the front of a cylinder at Re 40.
  template <class View, class Points, class Placed>
  KOKKOS_INLINE_FUNCTION static double fluid_pressure(const View& p, const Points& cx, const Points& cy, const Points& cz,
                                                      const Points& wx, const Points& wy, const Points& wz,
                                                      const Placed& placed, const Vec3& x, const Vec3& n) {
    const double ax = math::abs(n.x), ay = math::abs(n.y), az = math::abs(n.z);
    const double amax = math::max(ax, math::max(ay, az));
    double a, b, c;
    const int i = grid::locate(cx, x.x, a), j = grid::locate(cy, x.y, b), k = grid::locate(cz, x.z, c);
    double sum = 0.0, weight = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
      const double w = (di ? a : 1.0 - a) * (dj ? b : 1.0 - b) * (dk ? c : 1.0 - c);
      const double h = math::max(ax * wx(i + di), math::max(ay * wy(j + dj), az * wz(k + dk))) / amax;
      if (placed.distance(cx(i + di), cy(j + dj), cz(k + dk)) < 0.5 * h) continue;
      sum += w * static_cast<double>(p(i + di, j + dj, k + dk));
      weight += w;
    }
    return weight > 1e-12 ? sum / weight : grid::trilinear(p, i, j, k, a, b, c);
  }

  /// The viscous traction ν (∇u + ∇uᵀ) n at x, the gradients by central differences of the
  /// trilinear interpolant over the width of the cell holding x along each axis (a rigid
  /// motion has no strain rate, so the absolute velocity serves).
  template <class View, class Points>
  KOKKOS_INLINE_FUNCTION static Vec3 viscous_traction(const View& u, const View& v, const View& w, const Points& nx,
                                                      const Points& ny, const Points& nz, const Points& cx,
                                                      const Points& cy, const Points& cz, const Points& wx,
                                                      const Points& wy, const Points& wz, const Vec3& x, const Vec3& n,
                                                      double nu) {
    double a;
    const double e[3] = {0.5 * wx(grid::locate(nx, x.x, a)), 0.5 * wy(grid::locate(ny, x.y, a)),
                         0.5 * wz(grid::locate(nz, x.z, a))};
    double g[3][3];  // g[i][j] = ∂u_i/∂x_j
    for (int j = 0; j < 3; ++j) {
      const Vec3 d{j == 0 ? e[0] : 0.0, j == 1 ? e[1] : 0.0, j == 2 ? e[2] : 0.0};
      const Vec3 xp = x + d, xm = x - d;
      const double inv = 1.0 / (2.0 * e[j]);
      g[0][j] = (grid::interpolate(u, nx, cy, cz, xp.x, xp.y, xp.z) - grid::interpolate(u, nx, cy, cz, xm.x, xm.y, xm.z)) * inv;
      g[1][j] = (grid::interpolate(v, cx, ny, cz, xp.x, xp.y, xp.z) - grid::interpolate(v, cx, ny, cz, xm.x, xm.y, xm.z)) * inv;
      g[2][j] = (grid::interpolate(w, cx, cy, nz, xp.x, xp.y, xp.z) - grid::interpolate(w, cx, cy, nz, xm.x, xm.y, xm.z)) * inv;
    }
    const double nn[3] = {n.x, n.y, n.z};
    double t[3];
    for (int i = 0; i < 3; ++i) {
      t[i] = 0.0;
      for (int j = 0; j < 3; ++j) t[i] += (g[i][j] + g[j][i]) * nn[j];
    }
    return nu * Vec3{t[0], t[1], t[2]};
  }

  /// Weights at s = 0 of the quadratic through samples at s_k = s_0 + k Δ, k = 0, 1, 2, with
  /// r = s_0 / Δ (Lagrange's, independent of Δ).
  KOKKOS_INLINE_FUNCTION static void extrapolation_weights(double r, double wgt[3]) {
    wgt[0] = (r + 1.0) * (r + 2.0) / 2.0;
    wgt[1] = -r * (r + 2.0);
    wgt[2] = r * (r + 1.0) / 2.0;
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
    const Vec3 xm = pose.to_query_frame(params_.moment_centre);
    const auto geo = geometry_;
    const auto ps = pressure_;
    const auto u = fields.u, v = fields.v, w = fields.w, p = fields.p;
    const auto nx = grid_.nodes(0), ny = grid_.nodes(1), nz = grid_.nodes(2);
    const auto cx = grid_.centres(0), cy = grid_.centres(1), cz = grid_.centres(2);
    const auto wx = grid_.widths(0), wy = grid_.widths(1), wz = grid_.widths(2);
    const double rho = params_.density;
    double wv[3], wp[3];
    extrapolation_weights(velocity_offset, wv);
    extrapolation_weights(pressure_offset, wp);
    const double wv0 = wv[0], wv1 = wv[1], wv2 = wv[2], wp0 = wp[0], wp1 = wp[1], wp2 = wp[2];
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
          const double wpk[3] = {wp0, wp1, wp2}, wvk[3] = {wv0, wv1, wv2};
          double p_s = 0.0;
          Vec3 shear{0.0, 0.0, 0.0};
          for (int q = 0; q < 3; ++q) {
            const Vec3 xp = xs + ((pressure_offset + q) * hn) * n, xv = xs + ((velocity_offset + q) * hn) * n;
            p_s += wpk[q] * fluid_pressure(p, cx, cy, cz, wx, wy, wz, placed, xp, n);
            shear = shear + wvk[q] * viscous_traction(u, v, w, nx, ny, nz, cx, cy, cz, wx, wy, wz, xv, n, nu);
          }
          ps(t) = p_s;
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

  // A body with no surface: only its pose's transform is used. Public only because a device
  // lambda captures it, and nvcc's host stub of that kernel names it from outside the class.
  struct Unit {
    KOKKOS_INLINE_FUNCTION double distance(double, double, double) const { return 0.0; }
  };

private:
  grid_type grid_;
  SurfaceLoadParams params_;
  array_type geometry_;  // per triangle: centroid (3), outward normal (3), area (body frame)
  Kokkos::View<double*, MemSpace> pressure_;
};

} // namespace crosswind::ibm
