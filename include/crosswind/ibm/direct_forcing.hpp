#pragma once
/// \file direct_forcing.hpp
/// \brief Immersed-boundary direct forcing of a rigid body that translates and rotates, and
/// the force and moment the fluid exerts on it from the momentum balance of the forcing.
///
/// Method (the direct forcing of Mohd-Yusof 1997 and Fadlun et al. 2000, on the MAC grid).
/// After the predictor, every velocity point of each component c is classified by the body's
/// signed distance φ at that point (negative inside):
///  - solid, φ ≤ 0: u*_c = u_b,c(x), the rigid velocity V + ω × (x − t) (rigid_motion.hpp);
///  - interface, φ > 0 with a solid neighbour along some axis d (one of the six points
///    ±1 of the same component): along that grid line the surface lies at the distance
///    δ = h φ / (φ − φ_n) from the point (h the spacing to the neighbour, the linear zero
///    of φ, exact for a plane); the velocity is interpolated linearly between the surface
///    value u_b(x_s) and the next fluid point on the other side, x_o at the distance h_o:
///      u*_c = u_b + (u*_c(x_o) − u_b) δ / (δ + h_o),
///    and averaged over the directions that have a solid neighbour. When x_o is solid too
///    (a body thinner than two cells) the point takes u_b(x_s);
///  - fluid: untouched.
/// The value interpolated from x_o is u*(x_o) + dt G p^n(x_o): the prediction without the
/// old pressure gradient, so that no forced value depends on p^n. Why: SMAC forgets p^n
/// only where every face carries −dt G p^n; where a forced value carries it at another
/// face's weight (α G p^n(x_o) at x_f), p^{n+1} = (I − L⁻¹ D' G) p^n + … with a
/// non-symmetric D' G, whose amplification exceeded 1 in our first cylinder runs (a pressure
/// checkerboard at the surface growing by a fixed factor per step, whatever dt). With
/// p^n kept out, D' G = L − B with B the forced faces' part, and the map L⁻¹ B has norm ≤ 1.
/// The cost is a slip of O(α dt |G p|) at the interface points, first order in dt.
/// The targets are computed from u* into a separate array and then copied, so no point reads
/// a value already forced. The projection that follows makes the field divergence-free and
/// moves the forced values by the pressure increment, O(dt²) in the SMAC increment form.
///
/// Moving bodies and fresh cells. `set_motion` gives the pose and velocity at t^{n+1}, before
/// the step; the distances are then evaluated anew. Every point inside the body holds the
/// rigid velocity after every step, so a point that the body uncovers (it moves less than a
/// cell per step at a convective CFL below 1) starts from the body's own velocity — the
/// no-slip value the fluid must have there — and first passes through the interface class,
/// where it is interpolated, before it is free fluid. Its AB2 history is that of the forced
/// field, bounded; no extrapolation into fresh cells is needed.
///
/// Force and moment (the momentum balance of Uhlmann 2005, eq. 26). The forcing added to the
/// fluid per unit mass is f = (u*_forced − u*) / dt; the body feels the opposite, and the
/// fluid carried inside the body changes its momentum at the rate the body's motion sets:
///   F = ρ [ −Σ f ΔV + d/dt Σ_solid u_b ΔV ],
///   M = ρ [ −Σ (x − x_m) × f ΔV + d/dt Σ_solid (x − x_m) × u_b ΔV ],
/// ΔV the staggered control volume of each point, x_m the moment centre (fixed on the body).
/// The time derivative is the difference of successive steps (zero on the first). Both sums
/// are reduced on the device with the forcing itself; the host receives 7 scalars per
/// component.
///
/// Region. The forcing acts in a box of cells (`ForcingParams::region_lo/hi`, or the cells
/// whose centre or a corner is inside the body at construction, grown by `margin_cells`);
/// every array lives on that box only. A body
/// that reaches the box's edge is an error naming the box, not a silent loss of forcing.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include <Kokkos_Core.hpp>

#include <crosswind/body/body_contract.hpp>
#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/ibm/rigid_motion.hpp>
#include <crosswind/io/checkpoint.hpp>

namespace crosswind::ibm {

/// Parameters of the direct forcing.
struct ForcingParams {
  double density = 1.0;     ///< ρ [kg/m³]: the loads are ρ times the kinematic ones
  Vec3 moment_centre{};     ///< x_m in the body frame (it moves with the body) [m]
  Vec3 region_lo{};         ///< grid-frame box the body stays in [m]; an empty box (hi <= lo
  Vec3 region_hi{};         ///<   on some axis) means the body's cells at construction
  int margin_cells = 3;     ///< cells added around the body (or the given box) on each side
  /// ε of the interface ramp (0: off): a line whose solid neighbour lies less than ε h inside
  /// the body contributes its interpolated value with the weight −φ_n/(ε h), the predictor's
  /// own value with the rest. Why: as a moving body sweeps a fluid point into the interface
  /// class, its forced value would jump from the free value to the interpolated one in one
  /// step, and a flat face parallel to a grid line sweeps a whole row of points at once —
  /// spikes of 10⁵ N m in the yaw moment of a yawing truck and local CFL numbers of 5. With
  /// the ramp the switch takes as long as the surface needs to move ε h. Fixed bodies keep it
  /// off (their validation is without it).
  double interface_ramp = 0.0;
  /// Sweeps of the pressure extension into the body (0: off; `extend_pressure`). Why: no
  /// velocity depends on the pressure of cells inside the body, so it drifts with the
  /// projection's increments without bound; a moving body uncovers those cells, and the
  /// first free velocity between such a cell and the fluid takes the drifted gradient —
  /// hundreds of m/s in one step by a yawing truck's cab. Each step, each solid cell within
  /// this many cells of the surface takes the mean pressure of its shallower neighbours.
  int pressure_extension = 0;
};

/// What the fluid does to the body, from one step's forcing.
struct BodyLoads {
  Vec3 force{};          ///< on the body [N] (ρ × m⁴/s² per m³…: ρ times the kinematic force)
  Vec3 moment{};         ///< about `moment_centre` [N m]
  Vec3 moment_centre{};  ///< x_m in the grid frame [m]
  double time = 0.0;     ///< t^{n+1} of the step they belong to [s]
  long forced_points = 0;  ///< solid and interface velocity points forced in that step
};

/// \brief Direct forcing of a rigid body placed in the grid frame.
/// \tparam Body     a signed-distance body (body/body_contract.hpp), in its own frame
/// \tparam MemSpace where the grid and the fields live
/// \tparam Scalar   the value type of the velocity fields
template <class Body, class MemSpace = Kokkos::DefaultExecutionSpace::memory_space, class Scalar = double>
class DirectForcing {
public:
  using grid_type = grid::RectilinearGrid<MemSpace>;
  using field_type = grid::Field<Scalar, MemSpace>;
  using work_type = Kokkos::View<double***, Kokkos::LayoutLeft, MemSpace>;
  using placed_body = body::RigidTransform<Body>;

  DirectForcing(const grid_type& grid, const Body& body, const RigidMotion& motion, const ForcingParams& params = {})
      : grid_(grid), body_(body), params_(params) {
    static_assert(body::check_valid_body<Body>());
    CROSSWIND_REQUIRE(params.density > 0.0 && std::isfinite(params.density),
                      "ibm: the fluid density must be positive, got {} kg/m^3", params.density);
    CROSSWIND_REQUIRE(params.margin_cells >= 1, "ibm: margin_cells must be >= 1, got {}", params.margin_cells);
    CROSSWIND_REQUIRE(params.interface_ramp >= 0.0 && params.interface_ramp <= 1.0,
                      "ibm: interface_ramp must lie in [0, 1], got {}", params.interface_ramp);
    set_motion(motion);
    find_region();
    for (int c = 0; c < 3; ++c) {
      const auto e = padded_extent(c);
      phi_[c] = work_type(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::ibm::phi_" + std::string(1, "uvw"[c])),
                          e[0], e[1], e[2]);
      target_[c] = work_type(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::ibm::target_" + std::string(1, "uvw"[c])),
                             e[0], e[1], e[2]);
    }
    const auto e = padded_extent(-1);
    phi_cell_ = work_type(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::ibm::phi_cell"), e[0], e[1], e[2]);
    CROSSWIND_REQUIRE(params.pressure_extension >= 0, "ibm: pressure_extension must be >= 0, got {}",
                      params.pressure_extension);
    if (params.pressure_extension > 0)
      p_extended_ = work_type(Kokkos::view_alloc(Kokkos::WithoutInitializing, "crosswind::ibm::p_extended"), e[0], e[1], e[2]);
  }

  /// \brief The pose and velocity at the end of the next step (t^{n+1}); the distances are
  /// evaluated anew at the next forcing.
  void set_motion(const RigidMotion& motion) {
    motion_ = motion;
    placed_ = body::make_rigid_transform(body_, motion.placement);
    velocity_ = RigidVelocity(motion);
    moment_centre_ = placed_.to_query_frame(params_.moment_centre);
    distances_current_ = false;
  }

  /// \brief Writes what the next forcing depends on besides the flow (io/checkpoint.hpp):
  /// the pose, the last loads and the momentum of the forced points, whose change over
  /// the next step enters its loads.
  void save_state(io::CheckpointWriter& out) const {
    out.put(motion_);
    out.put(momentum_prev_);
    out.put(angular_prev_);
    out.put(has_previous_);
    out.put(loads_);
  }
  void restore_state(io::CheckpointReader& in) {
    set_motion(in.get<RigidMotion>());
    in.get(momentum_prev_);
    in.get(angular_prev_);
    in.get(has_previous_);
    in.get(loads_);
  }

  const RigidMotion& motion() const { return motion_; }
  /// The body placed in the grid frame (a signed-distance body itself).
  const placed_body& placed() const { return placed_; }
  /// The loads of the last forcing (zero before the first).
  const BodyLoads& loads() const { return loads_; }
  /// The forcing box, array indices of cells [lo, hi).
  const crosswind::detail::CellBox& region() const { return region_; }

  /// \brief The forcing, called by LesSolver::step after the predictor (flow/les_solver.hpp):
  /// overwrites u*, v*, w* at the solid and interface points and computes the loads. Blocks
  /// (the loads are reduced to the host).
  template <class Exec>
  void operator()(const Exec& exec, const field_type& u, const field_type& v, const field_type& w, const field_type& p,
                  double t, double dt) {
    if (!distances_current_) fill_distances(exec);
    std::array<double, 7> s[3];
    force_component<0>(exec, u, p, dt, s[0]);
    force_component<1>(exec, v, p, dt, s[1]);
    force_component<2>(exec, w, p, dt, s[2]);
    double forcing_force[3], forcing_moment[3] = {0, 0, 0}, momentum[3], angular[3] = {0, 0, 0};
    long count = 0;
    bool border = false;
    for (int c = 0; c < 3; ++c) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      forcing_force[c] = s[c][0];
      forcing_moment[a] += s[c][1];
      forcing_moment[b] += s[c][2];
      momentum[c] = s[c][3];
      angular[a] += s[c][4];
      angular[b] += s[c][5];
      const double edges = std::floor(s[c][6] / edge_flag);
      count += std::llround(s[c][6] - edges * edge_flag);
      border = border || edges > 0.0;
    }
    CROSSWIND_REQUIRE(!border,
                      "ibm: the body reaches the edge of its forcing region (cells [{}, {}) x [{}, {}) x [{}, {}) of "
                      "the grid) at t = {} s; give a larger region (ForcingParams::region_lo/hi; in a case file the body's region_lo and "
                      "region_hi)",
                      region_.lo[0], region_.hi[0], region_.lo[1], region_.hi[1], region_.lo[2], region_.hi[2], t);
    for (int c = 0; c < 3; ++c) apply_component(exec, c == 0 ? u : (c == 1 ? v : w), c);
    const double rho = params_.density;
    const bool rate = has_previous_;
    double fv[3], mv[3];
    for (int c = 0; c < 3; ++c) {
      fv[c] = rho * (-forcing_force[c] + (rate ? (momentum[c] - momentum_prev_[c]) / dt : 0.0));
      mv[c] = rho * (-forcing_moment[c] + (rate ? (angular[c] - angular_prev_[c]) / dt : 0.0));
      momentum_prev_[c] = momentum[c];
      angular_prev_[c] = angular[c];
    }
    has_previous_ = true;
    loads_.force = {fv[0], fv[1], fv[2]};
    loads_.moment = {mv[0], mv[1], mv[2]};
    loads_.moment_centre = moment_centre_;
    loads_.time = t;
    loads_.forced_points = count;
  }

  /// \brief out = min(base, max(φ, 0)) at the cell centres of the region, out = base
  /// elsewhere: the wall distance for the SGS damping, the body's and the box walls'
  /// (`base`, e.g. LesSolver::wall_distance()). Beyond the region the body is at least
  /// `margin_cells` cells away, where Van Driest's damping has long gone to 1.
  template <class Exec>
  void fill_wall_distance(const Exec& exec, const field_type& base, const field_type& out) {
    if (!distances_current_) fill_distances(exec);
    if (base.data() != out.data()) Kokkos::deep_copy(exec, out, base);
    const auto phi = phi_cell_;
    const int l0 = region_.lo[0] - 1, l1 = region_.lo[1] - 1, l2 = region_.lo[2] - 1;
    crosswind::detail::for_each_cell(
        "crosswind::ibm::DirectForcing::wall_distance", exec, region_, KOKKOS_LAMBDA(const int i, const int j, const int k) {
          const double d = math::max(phi(i - l0, j - l1, k - l2), 0.0);
          const double b = static_cast<double>(out(i, j, k));
          out(i, j, k) = static_cast<Scalar>(d < b ? d : b);
        });
  }

  /// \brief The pressure extension into the body (ForcingParams::pressure_extension sweeps,
  /// Jacobi, so the result does not depend on the thread count): a cell whose centre is
  /// inside takes the mean of p over its face neighbours with a larger signed distance
  /// (nearer the surface or outside). Call after the step (the next predictor then sees a
  /// bounded pressure inside); does nothing when the sweeps are 0. Ghosts of p are not
  /// touched (the region keeps a cell clear of the box faces).
  template <class Exec, class PressureField>
  void extend_pressure(const Exec& exec, const PressureField& p) {
    if (params_.pressure_extension <= 0) return;
    if (!distances_current_) fill_distances(exec);
    const auto phi = phi_cell_;
    const auto ext = p_extended_;
    const int l0 = region_.lo[0] - 1, l1 = region_.lo[1] - 1, l2 = region_.lo[2] - 1;
    for (int sweep = 0; sweep < params_.pressure_extension; ++sweep) {
      crosswind::detail::for_each_cell(
          "crosswind::ibm::DirectForcing::extend_pressure", exec, region_, KOKKOS_LAMBDA(const int i, const int j, const int k) {
            const int a = i - l0, b = j - l1, c = k - l2;
            const double here = phi(a, b, c);
            double value = static_cast<double>(p(i, j, k));
            if (here <= 0.0) {
              double sum = 0.0;
              int n = 0;
              for (int d = 0; d < 3; ++d)
                for (int s = -1; s <= 1; s += 2) {
                  const int di = d == 0 ? s : 0, dj = d == 1 ? s : 0, dk = d == 2 ? s : 0;
                  if (phi(a + di, b + dj, c + dk) > here) {
                    sum += static_cast<double>(p(i + di, j + dj, k + dk));
                    ++n;
                  }
                }
              if (n > 0) value = sum / n;
            }
            ext(a, b, c) = value;
          });
      crosswind::detail::for_each_cell(
          "crosswind::ibm::DirectForcing::extend_pressure_copy", exec, region_, KOKKOS_LAMBDA(const int i, const int j, const int k) {
            const int a = i - l0, b = j - l1, c = k - l2;
            if (phi(a, b, c) <= 0.0) p(i, j, k) = static_cast<typename PressureField::value_type>(ext(a, b, c));
          });
    }
  }

  // The members below launch kernels; they are public only because CUDA's extended lambdas
  // may not sit in private member functions. Not part of the interface.

  /// The signed distance at every velocity point and cell centre of the padded region.
  template <class Exec>
  void fill_distances(const Exec& exec) {
    for (int c = -1; c < 3; ++c) {
      const auto X = coordinates(c, 0), Y = coordinates(c, 1), Z = coordinates(c, 2);
      const auto phi = c < 0 ? phi_cell_ : phi_[c];
      const placed_body b = placed_;
      const int o0 = region_.lo[0] - 1, o1 = region_.lo[1] - 1, o2 = region_.lo[2] - 1;
      const crosswind::detail::CellBox box{{0, 0, 0},
                                           {static_cast<int>(phi.extent(0)), static_cast<int>(phi.extent(1)),
                                            static_cast<int>(phi.extent(2))}};
      crosswind::detail::for_each_cell(
          "crosswind::ibm::DirectForcing::distance", exec, box, KOKKOS_LAMBDA(const int a, const int bb, const int cc) {
            phi(a, bb, cc) = b.distance(X(a + o0), Y(bb + o1), Z(cc + o2));
          });
    }
    distances_current_ = true;
  }

  /// Each forced point adds 1 to the last sum, and edge_flag more on the region's edge: both
  /// counts stay exact in a double below 2^32 points and 2^20 edge points.
  static constexpr double edge_flag = 4294967296.0;

  /// Targets of component C into target_[C]; the 7 sums (force, two moment components,
  /// internal momentum, two angular-momentum components, forced and edge counts).
  template <int C, class Exec>
  void force_component(const Exec& exec, const field_type& q, const field_type& p, double dt,
                       std::array<double, 7>& sums) const {
    const auto phi = phi_[C];
    const auto target = target_[C];
    const auto X = coordinates(C, 0), Y = coordinates(C, 1), Z = coordinates(C, 2);
    const auto xc = grid_.centres(C);
    const auto w0 = grid_.widths(0), w1 = grid_.widths(1), w2 = grid_.widths(2);
    const RigidVelocity ub = velocity_;
    const Vec3 xm = moment_centre_;
    const double inv_dt = 1.0 / dt;
    const int lo0 = region_.lo[0], lo1 = region_.lo[1], lo2 = region_.lo[2];
    const int n0 = static_cast<int>(phi.extent(0)) - 2, n1 = static_cast<int>(phi.extent(1)) - 2,
              n2 = static_cast<int>(phi.extent(2)) - 2;
    const std::int64_t n01 = static_cast<std::int64_t>(n0) * n1, n = n01 * n2;
    using Policy = Kokkos::RangePolicy<Exec, Kokkos::IndexType<std::int64_t>>;
    constexpr int A = (C + 1) % 3, B = (C + 2) % 3;
    // Bit 2d: the region's low side along d is watched for the body reaching it; 2d + 1 the high side.
    const int watched = watched_;
    const double ramp = params_.interface_ramp;
    const bool whole0 = whole_[0], whole1 = whole_[1], whole2 = whole_[2];
    const int g = grid_.ghosts(), m0 = grid_.cells(0), m1 = grid_.cells(1), m2 = grid_.cells(2);
    Kokkos::parallel_reduce(
        "crosswind::ibm::DirectForcing::force", Policy(exec, 0, n),
        KOKKOS_LAMBDA(const std::int64_t m, double& F, double& Ma, double& Mb, double& P, double& La, double& Lb,
                      double& flags) {
          const int a = static_cast<int>(m % n0), b = static_cast<int>((m / n0) % n1), c = static_cast<int>(m / n01);
          const int i = lo0 + a, j = lo1 + b, k = lo2 + c;  // array indices of the point
          const int pa = a + 1, pb = b + 1, pc = c + 1;     // in the padded work arrays
          const double here[3] = {X(i), Y(j), Z(k)};
          const Vec3 x{here[0], here[1], here[2]};
          const double ph = phi(pa, pb, pc);
          const double u_now = static_cast<double>(q(i, j, k));
          double t = u_now;
          bool forced = false;
          const bool solid = ph <= 0.0;
          if (solid) {
            t = ub.component(C, x);
            forced = true;
          } else {
            double sum = 0.0;
            int count = 0;
            for (int d = 0; d < 3; ++d)
              for (int s = -1; s <= 1; s += 2) {
                const int di = d == 0 ? s : 0, dj = d == 1 ? s : 0, dk = d == 2 ? s : 0;
                const double pn = phi(pa + di, pb + dj, pc + dk);
                if (!(pn < 0.0)) continue;
                const double xn = d == 0 ? X(i + di) : (d == 1 ? Y(j + dj) : Z(k + dk));
                const double xo = d == 0 ? X(i - di) : (d == 1 ? Y(j - dj) : Z(k - dk));
                const double h = math::abs(xn - here[d]), ho = math::abs(here[d] - xo);
                const double weight = ramp > 0.0 ? math::min(1.0, -pn / (ramp * h)) : 1.0;
                const double delta = h * ph / (ph - pn);
                double xs[3] = {here[0], here[1], here[2]};
                xs[d] += (xn > here[d] ? delta : -delta);
                const double us = ub.component(C, Vec3{xs[0], xs[1], xs[2]});
                const double po = phi(pa - di, pb - dj, pc - dk);
                if (po > 0.0) {
                  // u* at x_o without the old pressure gradient the predictor put there (see
                  // the file comment: it keeps the pressure out of the forced values).
                  // On an axis the region spans whole (periodic), the point beyond its end is
                  // the periodic image inside it, which holds u* already.
                  int io = i - di, jo = j - dj, ko = k - dk;
                  if (whole0) io = io < g ? io + m0 : (io > g + m0 - (C == 0 ? 0 : 1) ? io - m0 : io);
                  if (whole1) jo = jo < g ? jo + m1 : (jo > g + m1 - (C == 1 ? 0 : 1) ? jo - m1 : jo);
                  if (whole2) ko = ko < g ? ko + m2 : (ko > g + m2 - (C == 2 ? 0 : 1) ? ko - m2 : ko);
                  const int so = C == 0 ? io : (C == 1 ? jo : ko);
                  const double grad = (static_cast<double>(p(io, jo, ko)) -
                                       static_cast<double>(p(C == 0 ? io - 1 : io, C == 1 ? jo - 1 : jo,
                                                             C == 2 ? ko - 1 : ko))) /
                                      (xc(so) - xc(so - 1));
                  const double uo = static_cast<double>(q(io, jo, ko)) + dt * grad;
                  sum += weight * (us + (uo - us) * delta / (delta + ho)) + (1.0 - weight) * u_now;
                } else {
                  sum += weight * us + (1.0 - weight) * u_now;
                }
                ++count;
              }
            if (count > 0) {
              t = sum / count;
              forced = true;
            }
          }
          target(pa, pb, pc) = t;
          if (forced) {
            const int sc = C == 0 ? i : (C == 1 ? j : k);
            const double len = xc(sc) - xc(sc - 1);
            const double vol = len * (C == 0 ? 1.0 : w0(i)) * (C == 1 ? 1.0 : w1(j)) * (C == 2 ? 1.0 : w2(k));
            const double r[3] = {here[0] - xm.x, here[1] - xm.y, here[2] - xm.z};
            const double fv = (t - u_now) * inv_dt * vol;
            F += fv;
            Ma += fv * r[B];
            Mb -= fv * r[A];
            if (solid) {
              const double pv = t * vol;
              P += pv;
              La += pv * r[B];
              Lb -= pv * r[A];
            }
            const bool edge = ((watched & 1) && a == 0) || ((watched & 2) && a == n0 - 1) || ((watched & 4) && b == 0) ||
                              ((watched & 8) && b == n1 - 1) || ((watched & 16) && c == 0) ||
                              ((watched & 32) && c == n2 - 1);
            flags += edge ? 1.0 + edge_flag : 1.0;
          }
        },
        Kokkos::Sum<double>(sums[0]), Kokkos::Sum<double>(sums[1]), Kokkos::Sum<double>(sums[2]),
        Kokkos::Sum<double>(sums[3]), Kokkos::Sum<double>(sums[4]), Kokkos::Sum<double>(sums[5]),
        Kokkos::Sum<double>(sums[6]));
  }

  /// q = target on the region (unforced points hold their own value).
  template <class Exec>
  void apply_component(const Exec& exec, const field_type& q, int c) const {
    const auto target = target_[c];
    const int o0 = region_.lo[0] - 1, o1 = region_.lo[1] - 1, o2 = region_.lo[2] - 1;
    crosswind::detail::CellBox box = region_;
    box.hi[c] += 1;
    crosswind::detail::for_each_cell(
        "crosswind::ibm::DirectForcing::apply", exec, box, KOKKOS_LAMBDA(const int i, const int j, const int k) {
          q(i, j, k) = static_cast<Scalar>(target(i - o0, j - o1, k - o2));
        });
  }

  // Public only because it launches a device lambda, which CUDA does not allow in a private
  // member function. Not part of the interface: the constructor calls it.
  void find_region() {
    const int g = grid_.ghosts();
    int lo[3], hi[3];
    const bool given = params_.region_hi.x > params_.region_lo.x && params_.region_hi.y > params_.region_lo.y &&
                       params_.region_hi.z > params_.region_lo.z;
    if (given) {
      const double blo[3] = {params_.region_lo.x, params_.region_lo.y, params_.region_lo.z};
      const double bhi[3] = {params_.region_hi.x, params_.region_hi.y, params_.region_hi.z};
      for (int d = 0; d < 3; ++d) {
        const grid::Axis& ax = grid_.axis(d);
        lo[d] = g + ax.cells();
        hi[d] = g;
        for (int i = 0; i < ax.cells(); ++i)
          if (ax.node(i + 1) > blo[d] && ax.node(i) < bhi[d]) lo[d] = std::min(lo[d], g + i), hi[d] = std::max(hi[d], g + i + 1);
        CROSSWIND_REQUIRE(lo[d] < hi[d], "ibm: the forcing region [{}, {}] m along {} holds no cell of the grid", blo[d],
                          bhi[d], "xyz"[d]);
      }
    } else {
      // The cells whose centre or one of whose corners is inside: a body that reaches into
      // a cell past neither (thinner than the cell) is not resolved by it anyway.
      const typename MemSpace::execution_space exec;
      const int nx = grid_.cells(0), ny = grid_.cells(1), nz = grid_.cells(2);
      const auto cx = grid_.centres(0), cy = grid_.centres(1), cz = grid_.centres(2);
      const auto ox = grid_.nodes(0), oy = grid_.nodes(1), oz = grid_.nodes(2);
      const placed_body b = placed_;
      int m[6];
      Kokkos::parallel_reduce(
          "crosswind::ibm::DirectForcing::region",
          Kokkos::MDRangePolicy<typename MemSpace::execution_space, Kokkos::Rank<3>>(exec, {g, g, g},
                                                                                     {g + nx + 1, g + ny + 1, g + nz + 1}),
          KOKKOS_LAMBDA(const int i, const int j, const int k, int& l0, int& l1, int& l2, int& h0, int& h1, int& h2) {
            // (i, j, k): the cell's centre (when a cell) and its low corner, the node (i, j, k).
            const bool cell = i < g + nx && j < g + ny && k < g + nz;
            if (cell && b.distance(cx(i), cy(j), cz(k)) < 0.0) {
              l0 = i < l0 ? i : l0, l1 = j < l1 ? j : l1, l2 = k < l2 ? k : l2;
              h0 = i + 1 > h0 ? i + 1 : h0, h1 = j + 1 > h1 ? j + 1 : h1, h2 = k + 1 > h2 ? k + 1 : h2;
            }
            if (b.distance(ox(i), oy(j), oz(k)) < 0.0) {  // the cells on both sides of the node
              l0 = i - 1 < l0 ? i - 1 : l0, l1 = j - 1 < l1 ? j - 1 : l1, l2 = k - 1 < l2 ? k - 1 : l2;
              h0 = i + 1 > h0 ? i + 1 : h0, h1 = j + 1 > h1 ? j + 1 : h1, h2 = k + 1 > h2 ? k + 1 : h2;
            }
          },
          Kokkos::Min<int>(m[0]), Kokkos::Min<int>(m[1]), Kokkos::Min<int>(m[2]), Kokkos::Max<int>(m[3]),
          Kokkos::Max<int>(m[4]), Kokkos::Max<int>(m[5]));
      for (int d = 0; d < 3; ++d) lo[d] = m[d], hi[d] = m[3 + d];
      CROSSWIND_REQUIRE(lo[0] < hi[0] && lo[1] < hi[1] && lo[2] < hi[2],
                        "ibm: the body reaches no cell of the grid; it is outside the domain");
    }
    watched_ = 0;
    for (int d = 0; d < 3; ++d) {
      const int n = grid_.cells(d);
      // A periodic axis the region would wrap around (a cylinder spanning it) is taken
      // whole; the ±1 neighbours beyond it are the periodic ghosts.
      if (grid_.periodic(d) && (lo[d] - params_.margin_cells < g + 1 || hi[d] + params_.margin_cells > g + n - 1)) {
        region_.lo[d] = g;
        region_.hi[d] = g + n;
        whole_[d] = true;
        continue;
      }
      // The interpolation reads the points ±1 beyond the region, and a boundary face is the
      // boundary condition's: the region keeps one cell clear of the box's faces. The margin
      // stops there (a body can approach a face, as a truck's underside the road, but not
      // pass it), and that side is then not watched.
      // A given box is the user's word for where the body goes and is only clipped.
      CROSSWIND_REQUIRE(given || (lo[d] >= g + 1 && hi[d] <= g + n - 1),
                        "ibm: the body (cells {} to {} along {}) reaches the cell next to the domain boundary (cells 0 "
                        "to {}); it must stay one cell clear of the box's faces",
                        lo[d] - g, hi[d] - g, "xyz"[d], n);
      lo[d] -= params_.margin_cells;
      hi[d] += params_.margin_cells;
      if (lo[d] >= g + 1) watched_ |= 1 << (2 * d);
      if (hi[d] <= g + n - 1) watched_ |= 2 << (2 * d);
      region_.lo[d] = std::max(lo[d], g + 1);
      region_.hi[d] = std::min(hi[d], g + n - 1);
    }
  }

private:
  // Coordinates along `axis` of the points of component c (−1: cell centres), by array index.
  typename grid_type::metric_view coordinates(int c, int axis) const {
    return c == axis ? grid_.nodes(axis) : grid_.centres(axis);
  }

  // Extents of the padded work arrays of component c (−1: cells): the region's points plus
  // one layer on each side, for the ±1 neighbours.
  std::array<int, 3> padded_extent(int c) const {
    std::array<int, 3> e{};
    for (int d = 0; d < 3; ++d) e[d] = region_.hi[d] - region_.lo[d] + (c == d ? 1 : 0) + 2;
    return e;
  }


  grid_type grid_;
  Body body_;
  ForcingParams params_;
  RigidMotion motion_{};
  placed_body placed_{};
  RigidVelocity velocity_{};
  Vec3 moment_centre_{};
  crosswind::detail::CellBox region_{};
  work_type phi_[3], target_[3], phi_cell_, p_extended_;
  bool whole_[3] = {false, false, false};  // the region spans a periodic axis whole
  int watched_ = 0;                         // the region's sides a body reaching is an error (bits, as in force_component)
  bool distances_current_ = false;
  bool has_previous_ = false;
  double momentum_prev_[3]{}, angular_prev_[3]{};
  BodyLoads loads_{};
};

} // namespace crosswind::ibm
