#pragma once
/// \file les_solver.hpp
/// \brief The LES time step on a box with periodic, wall, inflow and outflow faces:
/// Adams–Bashforth 2 for the explicit terms and the SMAC projection (increment form) for
/// the pressure.
///
/// One step from u^n, p^n to u^{n+1}, p^{n+1} (dt_old: the previous step):
///   1. ghosts of u, v, w at t^n (periodic halo, then the boundary conditions of
///      boundary/boundary_conditions.hpp), of p; ν_t from the SGS policy, its ghosts;
///   2. R^n = −C(u^n) + D(u^n) + f + F(u^n), with C the convective term (convective_term.hpp),
///      D the viscous term (diffusion.hpp), f a uniform body force (the hook for a moving
///      frame) and F the inertial terms of a grid frame turning about the z axis through the
///      grid origin at the rate Ω (set_frame_rotation; skipped entirely while Ω = Ω̇ = 0):
///        F = −2Ω ẑ × u − Ω ẑ × (Ω ẑ × x) − Ω̇ ẑ × x,
///      i.e. F_u = 2Ω v̄ + Ω² x + Ω̇ y at the u faces and F_v = −2Ω ū + Ω² y − Ω̇ x at the v
///      faces (v̄, ū: the mean of the four nearest points of the other component; x, y the
///      face's coordinates); part of R^n, so AB2 extrapolates them like the other terms;
///   3. outflow faces: the convective update of their normal velocity, from u^n;
///   4. predictor with variable-step AB2 and the old pressure gradient, on every face that
///      is not a non-periodic boundary face:
///        u* = u^n + dt [ (1 + dt/(2 dt_old)) R^n − dt/(2 dt_old) R^{n−1} − G p^n ];
///      the first step (and the first after set_velocity) is forward Euler: u* = u^n + dt (R^n − G p^n);
///      then the optional forcing (an immersed body) overwrites u* where it acts;
///   5. the normal velocity of the wall and Dirichlet faces at t^{n+1}, then the global
///      mass-flux correction, so the boundary fluxes balance;
///   6. SMAC increment: L φ = D u* / dt, Neumann on every non-periodic face (the normal
///      velocity there is already that of t^{n+1}), solved for ψ = dt φ (L ψ = D u*, which
///      saves a scaled copy) by multigrid-preconditioned CG, warm-started from the previous
///      step's ψ times (dt/dt_old)² (ψ ≈ dt² ∂p/∂t); u^{n+1} = u* − G ψ (boundary faces
///      untouched: G ψ = 0 there); p^{n+1} = p^n + ψ/dt; ghosts at t^{n+1}.
/// G, D, L are those of poisson/projection.hpp, so D u^{n+1} = the residual of the solve,
/// next to the boundaries too. The increment form keeps φ = O(dt) and the pressure
/// continuous in time.
///
/// All fields and work arrays are allocated in the constructor; `step` allocates nothing.
/// `step` launches on `exec` and blocks on the reductions (the Poisson solve's, the
/// divergence's, and one per outflow or Dirichlet face for the fluxes).

#include <array>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/boundary/boundary_conditions.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/boundary/uniform_inflow.hpp>
#include <crosswind/flow/convection/convection_contract.hpp>
#include <crosswind/flow/convective_term.hpp>
#include <crosswind/flow/diffusion.hpp>
#include <crosswind/flow/sgs/eddy_viscosity.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/io/checkpoint.hpp>
#include <crosswind/poisson/conjugate_gradient.hpp>
#include <crosswind/poisson/poisson_operator.hpp>
#include <crosswind/poisson/projection.hpp>

namespace crosswind::flow {

/// Outcome of one time step.
struct StepStatus {
  poisson::SolveStatus poisson;           ///< the pressure-increment solve
  double max_divergence = 0.0;            ///< max |D u^{n+1}| over the cells after the correction [1/s]
  double max_divergence_predictor = 0.0;  ///< max |D u*| before it [1/s]
  double boundary_imbalance = 0.0;        ///< net outward boundary flux removed by the mass-flux correction [m³/s]
};

/// The forcing of a step without one (LesSolver::step's default).
struct NoForcing {
  template <class Exec, class Field>
  void operator()(const Exec&, const Field&, const Field&, const Field&, const Field&, double, double) const {}
};

/// Physical and numerical parameters of the LES solver.
struct LesParams {
  double nu = 0.0;                                 ///< molecular kinematic viscosity [m²/s] (>= 0)
  std::array<double, 3> body_force{0.0, 0.0, 0.0};  ///< uniform acceleration f [m/s²]
  double frame_rotation = 0.0;       ///< Ω: the grid frame's rotation rate about z through the origin [rad/s]
  double frame_rotation_rate = 0.0;  ///< Ω̇ [rad/s²]
  poisson::SolverParams poisson{};                 ///< of the pressure solve
  bool warm_start = true;  ///< start each pressure solve from the previous increment (scaled by (dt/dt_old)²)
};

/// \brief LES of incompressible flow on a rectilinear grid.
/// \tparam Convection a convection scheme (convection_contract.hpp)
/// \tparam Sgs        an SGS model (sgs_contract.hpp); one that needs a wall distance gets
///                    the distance to the nearest no-slip face of the box, which
///                    `set_wall_distance` may replace (e.g. by an immersed body's)
/// \tparam Inflow     the velocity of the Dirichlet faces (boundary/inflow_contract.hpp)
/// \tparam MemSpace   where the grid and the fields live
/// \tparam Scalar     the value type of the fields, the AB2 history, the Poisson work vectors
///                    and the multigrid levels (double or float; float halves the bytes each
///                    kernel moves). The kernels compute in Scalar; the reductions (divergence
///                    maxima, fluxes, energy, the solver's inner products) accumulate in
///                    double; the parameters, time and dt stay double on the host. The grid
///                    metrics stay double: they are 1-D Views of n + 2g values per axis, whose
///                    traffic is negligible next to the 3-D fields, and keeping them double
///                    keeps the grid type (and everything built on it) independent of Scalar;
///                    kernels round them to Scalar where they use them. Last, so that every
///                    spelling written before it existed (LesSolver<C>, <C, S>, <C, S, Inflow>,
///                    <C, S, Inflow, Mem>) still means double.
template <class Convection, class Sgs = sgs::NoModel, class Inflow = UniformInflow,
          class MemSpace = Kokkos::DefaultExecutionSpace::memory_space, class Scalar = double>
class LesSolver {
public:
  using memory_space = MemSpace;
  using scalar_type = Scalar;
  using grid_type = grid::RectilinearGrid<MemSpace>;
  using fields_type = grid::StaggeredFields<Scalar, MemSpace>;
  using field_type = grid::Field<Scalar, MemSpace>;
  using boundary_type = BoundaryConditions<Inflow, MemSpace, Scalar>;
  using convection_type = Convection;
  using sgs_type = Sgs;
  using inflow_type = Inflow;

  /// A box whose non-periodic faces are stationary no-slip walls.
  LesSolver(const grid_type& grid, const LesParams& params, const Convection& scheme = {}, const Sgs& model = {})
      : LesSolver(grid, BoxBoundary::for_grid(grid), params, scheme, model) {}

  /// \param boundary the condition on each face (periodic exactly on the grid's periodic axes)
  /// \param inflow   the velocity of the Dirichlet faces
  LesSolver(const grid_type& grid, const BoxBoundary& boundary, const LesParams& params, const Convection& scheme = {},
            const Sgs& model = {}, const Inflow& inflow = {})
      : grid_(grid),
        params_(params),
        scheme_(scheme),
        model_(model),
        fields_(grid),
        halo_(grid),
        bc_(grid, boundary, inflow),
        pressure_boundary_(boundary.pressure()),
        cg_(grid, pressure_boundary_, params.poisson),
        projection_(grid, pressure_boundary_),
        phi_(grid::make_field<grid::Cell, Scalar>(grid, "flow::les_phi")),
        rhs_(grid::make_field<grid::Cell, Scalar>(grid, "flow::les_rhs")) {
    CROSSWIND_REQUIRE(params.nu >= 0.0 && std::isfinite(params.nu), "les: nu must be finite and >= 0, got {}",
                      params.nu);
    static_assert(convection::check_valid_convection_scheme<Convection>());
    CROSSWIND_REQUIRE(grid.ghosts() >= Convection::stencil_half_width,
                      "les: the {} scheme needs {} ghost layers, the grid has {}", Convection::name,
                      Convection::stencil_half_width, grid.ghosts());
    for (int d = 0; d < 3; ++d)  // the halo of face fields and the mirrored wall ghosts read 2g interior points
      CROSSWIND_REQUIRE(grid.cells(d) >= 2 * grid.ghosts(), "les: the {} axis has {} cells, fewer than twice the {} ghost layers",
                        "xyz"[d], grid.cells(d), grid.ghosts());
    if constexpr (Sgs::needs_wall_distance) {
      wall_ = grid::make_field<grid::Cell, Scalar>(grid, "flow::les_wall_distance");
      fill_box_wall_distance();
    }
    rhs_now_[0] = grid::make_field<grid::FaceX, Scalar>(grid, "flow::les_R_u");
    rhs_now_[1] = grid::make_field<grid::FaceY, Scalar>(grid, "flow::les_R_v");
    rhs_now_[2] = grid::make_field<grid::FaceZ, Scalar>(grid, "flow::les_R_w");
    rhs_old_[0] = grid::make_field<grid::FaceX, Scalar>(grid, "flow::les_Rold_u");
    rhs_old_[1] = grid::make_field<grid::FaceY, Scalar>(grid, "flow::les_Rold_v");
    rhs_old_[2] = grid::make_field<grid::FaceZ, Scalar>(grid, "flow::les_Rold_w");
    visc_[0] = grid::make_field<grid::FaceX, Scalar>(grid, "flow::les_D_u");
    visc_[1] = grid::make_field<grid::FaceY, Scalar>(grid, "flow::les_D_v");
    visc_[2] = grid::make_field<grid::FaceZ, Scalar>(grid, "flow::les_D_w");
    for (int d = 0; d < 3; ++d) {
      double m = grid.axis(d).width(0);
      for (int i = 1; i < grid.cells(d); ++i) m = std::min(m, grid.axis(d).width(i));
      min_width_[d] = m;
    }
  }

  const grid_type& grid() const { return grid_; }
  const LesParams& params() const { return params_; }
  fields_type& fields() { return fields_; }
  const fields_type& fields() const { return fields_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  /// Sets the uniform body force f (e.g. the frame acceleration of a moving frame).
  void set_body_force(const std::array<double, 3>& f) { params_.body_force = f; }
  /// Sets the rotation of the grid frame about the z axis through the grid origin: its rate
  /// Ω [rad/s] and Ω̇ [rad/s²] (a rotating mesh-motion frame; the velocity is then relative
  /// to the frame, in its axes). Ω = Ω̇ = 0 (the default) skips the terms altogether.
  void set_frame_rotation(double omega, double omega_dot) {
    CROSSWIND_REQUIRE(std::isfinite(omega) && std::isfinite(omega_dot),
                      "les: the frame rotation must be finite, got {} rad/s and {} rad/s^2", omega, omega_dot);
    params_.frame_rotation = omega;
    params_.frame_rotation_rate = omega_dot;
  }
  const boundary_type& boundary() const { return bc_; }
  /// Replaces the inflow of the Dirichlet faces (from the next ghost fill on).
  void set_inflow(const Inflow& inflow) { bc_.set_inflow(inflow); }
  /// The wall distance the SGS model reads (a Cell field; empty when the model needs none).
  const field_type& wall_distance() const { return wall_; }
  /// Replaces the wall distance by `distance` (a Cell field on this grid, ghosts included).
  void set_wall_distance(const field_type& distance) {
    static_assert(Sgs::needs_wall_distance, "les: this SGS model reads no wall distance");
    Kokkos::deep_copy(wall_, distance);
  }

  /// \brief Writes what the next steps depend on (io/checkpoint.hpp): the fields, the AB2
  /// history R^{n-1} and dt^{n-1}, the pressure increment that warm-starts the next solve,
  /// the wall distance, the frame terms, time and step count. The rest of the solver is
  /// scratch rewritten before it is read, or set from the case.
  void save_state(io::CheckpointWriter& out) const {
    for (const field_type* q : {&fields_.u, &fields_.v, &fields_.w, &fields_.p, &fields_.nu_t, &phi_}) io::put_view(out, *q);
    for (int c = 0; c < 3; ++c) io::put_view(out, rhs_old_[c]);
    out.put(static_cast<bool>(wall_.data() != nullptr));
    if (wall_.data() != nullptr) io::put_view(out, wall_);
    out.put(params_.body_force);
    out.put(params_.frame_rotation);
    out.put(params_.frame_rotation_rate);
    out.put(time_);
    out.put(dt_old_);
    out.put(steps_);
  }
  /// Reads what save_state wrote, on a solver built from the same case.
  void restore_state(io::CheckpointReader& in) {
    for (const field_type* q : {&fields_.u, &fields_.v, &fields_.w, &fields_.p, &fields_.nu_t, &phi_}) io::get_view(in, *q);
    for (int c = 0; c < 3; ++c) io::get_view(in, rhs_old_[c]);
    const bool wall = in.get<bool>();
    CROSSWIND_REQUIRE(wall == (wall_.data() != nullptr), "{}: the checkpoint's SGS model {} a wall distance, this one {}",
                      in.origin(), wall ? "reads" : "reads no", wall ? "does not" : "does");
    if (wall) io::get_view(in, wall_);
    in.get(params_.body_force);
    in.get(params_.frame_rotation);
    in.get(params_.frame_rotation_rate);
    in.get(time_);
    in.get(dt_old_);
    in.get(steps_);
  }

  /// \brief Samples u, v, w from host functors f(x, y, z) at the face centres, fills the
  /// ghosts, sets p = 0, t = 0 and restarts AB2 (the next step is forward Euler). The field
  /// should be (discretely) divergence-free; the first step's projection removes the rest.
  template <class FU, class FV, class FW>
  void set_velocity(const FU& fu, const FV& fv, const FW& fw) {
    sample<grid::FaceX>(fields_.u, fu);
    sample<grid::FaceY>(fields_.v, fv);
    sample<grid::FaceZ>(fields_.w, fw);
    Kokkos::deep_copy(fields_.p, Scalar(0));
    const typename MemSpace::execution_space exec;
    bc_.set_normal_velocity(exec, fields_.u, fields_.v, fields_.w, 0.0);
    fill_velocity_ghosts(exec, 0.0);
    exec.fence();
    time_ = 0.0;
    steps_ = 0;
    dt_old_ = 0.0;
  }

  /// \brief Samples p from a host functor f(x, y, z) at the cell centres (e.g. a known
  /// initial pressure, so the first step's increment stays O(dt)); fills its ghosts.
  template <class FP>
  void set_pressure(const FP& fp) {
    sample<grid::Cell>(fields_.p, fp);
    const typename MemSpace::execution_space exec;
    fill_cell_ghosts(exec, fields_.p);
    exec.fence();
  }

  /// \brief Advances by dt [s]; returns the Poisson status and the divergences.
  template <class Exec>
  StepStatus step(const Exec& exec, double dt) {
    NoForcing none;
    return step(exec, dt, none);
  }

  /// \brief Advances by dt [s] with a forcing applied to the predicted velocity: after the
  /// predictor (step 4), `forcing(exec, u, v, w, p, t + dt, dt)` may overwrite u*, v*, w* at
  /// interior faces (an immersed body's direct forcing, ibm/direct_forcing.hpp); p is p^n,
  /// whose gradient the predictor used. The projection follows, so the forced field is made
  /// divergence-free like any other.
  template <class Exec, class Forcing>
  StepStatus step(const Exec& exec, double dt, Forcing& forcing) {
    CROSSWIND_REQUIRE(dt > 0.0 && std::isfinite(dt), "les: time step must be positive, got {}", dt);
    auto& f = fields_;
    // 1. ghosts, eddy viscosity
    fill_velocity_ghosts(exec, time_);
    fill_cell_ghosts(exec, f.p);
    if constexpr (Sgs::needs_wall_distance)
      sgs::eddy_viscosity(exec, grid_, model_, f.u, f.v, f.w, wall_, f.nu_t);
    else
      sgs::eddy_viscosity(exec, grid_, model_, f.u, f.v, f.w, f.nu_t);
    fill_cell_ghosts(exec, f.nu_t);
    // 2. R^n = -C + D + f (C into rhs_now_, D into visc_)
    convective_term(exec, grid_, scheme_, f.u, f.v, f.w, rhs_now_[0], rhs_now_[1], rhs_now_[2]);
    viscous_term(exec, grid_, params_.nu, f.nu_t, f.u, f.v, f.w, visc_[0], visc_[1], visc_[2]);
    if (params_.frame_rotation != 0.0 || params_.frame_rotation_rate != 0.0) {
      frame_terms<0>(exec);  // both from u^n, before the predictor overwrites it
      frame_terms<1>(exec);
    }
    // 3. outflow faces, from u^n
    bc_.advance_outflow(exec, f.u, f.v, f.w, dt);
    // 4. AB2 predictor (forward Euler on the first step)
    double a = 1.0, b = 0.0;
    if (steps_ > 0) {
      const double r = dt / (2.0 * dt_old_);
      a = 1.0 + r;
      b = r;
    }
    predictor<0>(exec, f.u, dt, a, b);
    predictor<1>(exec, f.v, dt, a, b);
    predictor<2>(exec, f.w, dt, a, b);
    forcing(exec, f.u, f.v, f.w, f.p, time_ + dt, dt);
    // 5. boundary normal velocity at t^{n+1}, fluxes balanced
    StepStatus status;
    bc_.set_normal_velocity(exec, f.u, f.v, f.w, time_ + dt);
    status.boundary_imbalance = bc_.correct_mass_flux(exec, f.u, f.v, f.w);
    // 6. SMAC increment, solved for ψ = dt φ: L ψ = D u*, u = u* − G ψ, p += ψ / dt
    projection_.divergence(exec, f.u, f.v, f.w, rhs_);
    status.max_divergence_predictor = max_abs(exec, rhs_);
    if (!params_.warm_start || steps_ == 0)
      Kokkos::deep_copy(exec, phi_, Scalar(0));
    else if (dt != dt_old_)
      add_scaled(exec, phi_, (dt / dt_old_) * (dt / dt_old_) - 1.0, phi_);  // ψ ∝ dt² ∂p/∂t
    status.poisson = cg_.solve(exec, rhs_, phi_);
    projection_.correct(exec, phi_, 1.0, f.u, f.v, f.w);
    add_scaled(exec, phi_, 1.0 / dt, f.p);
    fill_velocity_ghosts(exec, time_ + dt);
    fill_cell_ghosts(exec, f.p);
    projection_.divergence(exec, f.u, f.v, f.w, rhs_);
    status.max_divergence = max_abs(exec, rhs_);
    time_ += dt;
    dt_old_ = dt;
    ++steps_;
    return status;
  }
  StepStatus step(double dt) { return step(typename MemSpace::execution_space(), dt); }

  /// \brief Largest stable step for a CFL number `cfl` (about 0.5 for AB2 + Central2):
  /// dt = cfl / (Σ_d max|u_d| / Δx_d,min + 2 ν_max Σ_d 1/Δx_d,min²), ν_max = ν + max ν_t.
  double max_stable_dt(double cfl) const {
    const typename MemSpace::execution_space exec;
    const double um[3] = {max_abs_all(exec, fields_.u), max_abs_all(exec, fields_.v), max_abs_all(exec, fields_.w)};
    const double nu_max = params_.nu + max_abs_all(exec, fields_.nu_t);
    double rate = 0.0;
    for (int d = 0; d < 3; ++d)
      rate += um[d] / min_width_[d] + 2.0 * nu_max / (min_width_[d] * min_width_[d]);
    return rate > 0.0 ? cfl / rate : 1e300;
  }

  /// \brief The largest local CFL number of a step dt over the interior cells:
  /// max_cells dt (Σ_d |u_d| / Δx_d + 2 (ν + ν_t) Σ_d 1/Δx_d²), |u_d| the larger of the
  /// cell's two faces. Each cell's own widths and eddy viscosity, so unlike max_stable_dt it
  /// does not pair the fastest velocity and the largest ν_t of the far field with the
  /// smallest cell at the body. A cell whose velocities, pressure or ν_t are not finite
  /// counts as `non_finite_cfl` (a max over NaN would skip it), so this one reduction is
  /// also the blow-up check of a step; `diagnose` then finds the cell. Blocks.
  template <class Exec>
  double local_cfl(const Exec& exec, double dt) const {
    const auto u = fields_.u, v = fields_.v, w = fields_.w, nt = fields_.nu_t, p = fields_.p;
    const auto w0 = grid_.widths(0), w1 = grid_.widths(1), w2 = grid_.widths(2);
    const double nu = params_.nu;
    const double rate = crosswind::detail::max_cells(
        "crosswind::flow::LesSolver::local_cfl", exec, cg_.op().interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double au = math::max(math::abs(static_cast<double>(u(i, j, k))), math::abs(static_cast<double>(u(i + 1, j, k))));
          const double av = math::max(math::abs(static_cast<double>(v(i, j, k))), math::abs(static_cast<double>(v(i, j + 1, k))));
          const double aw = math::max(math::abs(static_cast<double>(w(i, j, k))), math::abs(static_cast<double>(w(i, j, k + 1))));
          const double hx = w0(i), hy = w1(j), hz = w2(k);
          double r = au / hx + av / hy + aw / hz +
                     2.0 * (nu + static_cast<double>(nt(i, j, k))) * (1.0 / (hx * hx) + 1.0 / (hy * hy) + 1.0 / (hz * hz));
          // x − x is 0 for a finite x and NaN for ±∞ and NaN (a NaN velocity or ν_t makes r NaN).
          const double all = r + static_cast<double>(p(i, j, k));
          if (!(all - all == 0.0)) r = non_finite_cfl;
          acc = r > acc ? r : acc;
        });
    return dt * rate;
  }

  /// What local_cfl returns for a dt of 1 s when a value is not finite.
  static constexpr double non_finite_cfl = 1e300;

  /// Where a step went wrong: the first interior cell with a value that is not finite,
  /// or else the cell of the largest local CFL number (local_cfl).
  struct CellDiagnosis {
    int i = 0, j = 0, k = 0;      ///< interior cell indices (0-based, ghosts not counted)
    double x = 0, y = 0, z = 0;   ///< its centre [m]
    std::string quantity;         ///< "u", "v", "w", "p", "nu_t", or "CFL"
    double value = 0.0;           ///< the offending value (the CFL number for "CFL")
    double cfl = 0.0;             ///< the cell's local CFL number
    double speed = 0.0;           ///< its largest face velocity magnitude [m/s]
    /// "in cell (i, j, k) at (x, y, z) = (…) m (largest face velocity … m/s)"
    std::string where() const {
      return fmt::format("in cell ({}, {}, {}) at (x, y, z) = ({:.3f}, {:.3f}, {:.3f}) m (largest face velocity {:.4g} m/s)",
                         i, j, k, x, y, z, speed);
    }
  };
  /// Finds that cell on the host (it copies the fields: call it after a failure only).
  CellDiagnosis diagnose(double dt) const {
    const auto to_host = [](const field_type& q) { return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q); };
    const auto u = to_host(fields_.u), v = to_host(fields_.v), w = to_host(fields_.w), p = to_host(fields_.p),
               nt = to_host(fields_.nu_t);
    const int g = grid_.ghosts();
    CellDiagnosis worst, bad;
    bool found_bad = false;
    worst.cfl = -1.0;
    for (int k = g; k < g + grid_.cells(2) && !found_bad; ++k)
      for (int j = g; j < g + grid_.cells(1) && !found_bad; ++j)
        for (int i = g; i < g + grid_.cells(0) && !found_bad; ++i) {
          const double values[8] = {double(u(i, j, k)), double(u(i + 1, j, k)), double(v(i, j, k)), double(v(i, j + 1, k)),
                                    double(w(i, j, k)), double(w(i, j, k + 1)), double(p(i, j, k)), double(nt(i, j, k))};
          static const char* names[8] = {"u", "u", "v", "v", "w", "w", "p", "nu_t"};
          const double hx = grid_.axis(0).width(i - g), hy = grid_.axis(1).width(j - g), hz = grid_.axis(2).width(k - g);
          const double au = std::max(std::abs(values[0]), std::abs(values[1])),
                       av = std::max(std::abs(values[2]), std::abs(values[3])),
                       aw = std::max(std::abs(values[4]), std::abs(values[5]));
          const double cfl = dt * (au / hx + av / hy + aw / hz +
                                   2.0 * (params_.nu + values[7]) * (1.0 / (hx * hx) + 1.0 / (hy * hy) + 1.0 / (hz * hz)));
          CellDiagnosis here;
          here.i = i - g;
          here.j = j - g;
          here.k = k - g;
          here.x = grid_.axis(0).centre(i - g);
          here.y = grid_.axis(1).centre(j - g);
          here.z = grid_.axis(2).centre(k - g);
          here.cfl = cfl;
          here.speed = std::max({au, av, aw});
          for (int q = 0; q < 8; ++q)
            if (!std::isfinite(values[q])) {
              bad = here;
              bad.quantity = names[q];
              bad.value = values[q];
              found_bad = true;
              break;
            }
          if (!found_bad && cfl > worst.cfl) {
            worst = here;
            worst.quantity = "CFL";
            worst.value = cfl;
          }
        }
    return found_bad ? bad : worst;
  }

  /// \brief Kinetic energy ½ Σ u_c² V_c over the staggered control volumes [m⁵/s²]
  /// (V_c: centre distance along c times the cell widths across; on a periodic axis face n,
  /// the image of face 0, is not counted twice; on a non-periodic one the two boundary faces
  /// have half a cell). Blocks.
  template <class Exec>
  double kinetic_energy(const Exec& exec) const {
    return 0.5 * (energy_part<0>(exec, fields_.u) + energy_part<1>(exec, fields_.v) + energy_part<2>(exec, fields_.w));
  }
  double kinetic_energy() const { return kinetic_energy(typename MemSpace::execution_space()); }

  // The members below launch kernels; they are public only because CUDA's extended lambdas
  // may not sit in private member functions. Not part of the interface.
  template <class Exec>
  void fill_velocity_ghosts(const Exec& exec, double t) const {
    halo_.template exchange<grid::FaceX>(exec, fields_.u);
    halo_.template exchange<grid::FaceY>(exec, fields_.v);
    halo_.template exchange<grid::FaceZ>(exec, fields_.w);
    bc_.fill_velocity_ghosts(exec, fields_.u, fields_.v, fields_.w, t);
  }

  template <class Exec>
  void fill_cell_ghosts(const Exec& exec, const field_type& q) const {
    halo_.template exchange<grid::Cell>(exec, q);
    bc_.fill_cell_ghosts(exec, q);
  }

  /// The faces of component C the predictor updates.
  template <int C>
  crosswind::detail::CellBox predicted_faces() const {
    const int g = grid_.ghosts();
    int lo[3] = {g, g, g}, hi[3] = {g + grid_.cells(0), g + grid_.cells(1), g + grid_.cells(2)};
    if (grid_.periodic(C))
      hi[C] += 1;  // face n, the image of face 0
    else
      lo[C] += 1;  // faces 1 … n−1: the boundary faces get their condition afterwards
    return crosswind::detail::CellBox{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
  }

  /// The rotating frame's terms F_C (C = 0, 1) of u^n, subtracted from the convective term
  /// in rhs_now_[C] (which holds C, entering R as −C).
  template <int C, class Exec>
  void frame_terms(const Exec& exec) {
    static_assert(C == 0 || C == 1, "the frame turns about z: no term in w");
    const Scalar two_omega = static_cast<Scalar>(2.0 * params_.frame_rotation);
    const Scalar omega2 = static_cast<Scalar>(params_.frame_rotation * params_.frame_rotation);
    const Scalar omega_dot = static_cast<Scalar>(params_.frame_rotation_rate);
    const auto R = rhs_now_[C];
    const auto other = C == 0 ? fields_.v : fields_.u;
    // The face's own coordinate along C is a node, the other one a cell centre.
    const auto xs = C == 0 ? grid_.nodes(0) : grid_.centres(0);
    const auto ys = C == 0 ? grid_.centres(1) : grid_.nodes(1);
    static const char* labels[2] = {"crosswind::flow::LesSolver::frame_terms_u", "crosswind::flow::LesSolver::frame_terms_v"};
    crosswind::detail::for_each_cell(
        labels[C], exec, predicted_faces<C>(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
          const Scalar x = static_cast<Scalar>(xs(i)), y = static_cast<Scalar>(ys(j));
          if (C == 0) {  // v̄ from the v faces j, j+1 of cells i−1, i
            const Scalar vbar = Scalar(0.25) * (other(i - 1, j, k) + other(i, j, k) + other(i - 1, j + 1, k) + other(i, j + 1, k));
            R(i, j, k) -= two_omega * vbar + omega2 * x + omega_dot * y;
          } else {  // ū from the u faces i, i+1 of cells j−1, j
            const Scalar ubar = Scalar(0.25) * (other(i, j - 1, k) + other(i + 1, j - 1, k) + other(i, j, k) + other(i + 1, j, k));
            R(i, j, k) -= -two_omega * ubar + omega2 * y - omega_dot * x;
          }
        });
  }

  template <int C, class Exec>
  void predictor(const Exec& exec, const field_type& q, double dt_in, double a_in, double b_in) {
    const Scalar dt = static_cast<Scalar>(dt_in), a = static_cast<Scalar>(a_in), b = static_cast<Scalar>(b_in);
    const auto R = rhs_now_[C], Rold = rhs_old_[C], Dv = visc_[C];
    const auto p = fields_.p;
    const auto xc = grid_.centres(C);
    const Scalar force = static_cast<Scalar>(params_.body_force[C]);
    static const char* labels[3] = {"crosswind::flow::LesSolver::predictor_u", "crosswind::flow::LesSolver::predictor_v",
                                    "crosswind::flow::LesSolver::predictor_w"};
    crosswind::detail::for_each_cell(
        labels[C], exec, predicted_faces<C>(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
          const int s = C == 0 ? i : (C == 1 ? j : k);
          const int im = C == 0 ? i - 1 : i, jm = C == 1 ? j - 1 : j, km = C == 2 ? k - 1 : k;
          const Scalar grad_p = (p(i, j, k) - p(im, jm, km)) / static_cast<Scalar>(xc(s) - xc(s - 1));
          const Scalar r = -R(i, j, k) + Dv(i, j, k) + force;
          q(i, j, k) += dt * (a * r - b * Rold(i, j, k) - grad_p);
          Rold(i, j, k) = r;
        });
  }

  /// to += scale · from on the interior cells.
  template <class Exec>
  void add_scaled(const Exec& exec, const field_type& from, double scale_in, const field_type& to) const {
    const Scalar scale = static_cast<Scalar>(scale_in);
    crosswind::detail::for_each_cell(
        "crosswind::flow::LesSolver::add_scaled", exec, cg_.op().interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { to(i, j, k) += scale * from(i, j, k); });
  }

  template <class Exec>
  double max_abs(const Exec& exec, const field_type& a) const {
    return crosswind::detail::max_cells(
        "crosswind::flow::LesSolver::max_abs", exec, cg_.op().interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double x = static_cast<double>(math::abs(a(i, j, k)));
          acc = x > acc ? x : acc;
        });
  }

  template <class Exec>
  static double max_abs_all(const Exec& exec, const field_type& a) {
    const crosswind::detail::CellBox all{
        {0, 0, 0}, {static_cast<int>(a.extent(0)), static_cast<int>(a.extent(1)), static_cast<int>(a.extent(2))}};
    return crosswind::detail::max_cells(
        "crosswind::flow::LesSolver::max_abs_all", exec, all, KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double x = static_cast<double>(math::abs(a(i, j, k)));
          acc = x > acc ? x : acc;
        });
  }

  template <int C, class Exec>
  double energy_part(const Exec& exec, const field_type& q) const {
    const auto xc = grid_.centres(C), w0 = grid_.widths(0), w1 = grid_.widths(1), w2 = grid_.widths(2);
    const auto wc = grid_.widths(C);
    const int g = grid_.ghosts(), n = grid_.cells(C);
    const bool wall = !grid_.periodic(C);
    auto box = cg_.op().interior_box();
    if (wall) box.hi[C] += 1;  // face n too
    return crosswind::detail::sum_cells(
        "crosswind::flow::LesSolver::kinetic_energy", exec, box,
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const int t = C == 0 ? i : (C == 1 ? j : k);
          const double len = !wall ? xc(t) - xc(t - 1)
                                   : (t == g ? 0.5 * wc(g) : (t == g + n ? 0.5 * wc(g + n - 1) : xc(t) - xc(t - 1)));
          const double vol = len * (C == 0 ? 1.0 : w0(i)) * (C == 1 ? 1.0 : w1(j)) * (C == 2 ? 1.0 : w2(k));
          const double qv = static_cast<double>(q(i, j, k));
          acc += vol * qv * qv;
        });
  }

private:
  // Distance from each cell centre (ghosts included) to the nearest no-slip face plane of
  // the box; 1e30 m when there is none.
  void fill_box_wall_distance() {
    auto h = Kokkos::create_mirror_view(wall_);
    const auto& box = bc_.boundary();
    std::array<std::vector<double>, 3> xc;
    for (int d = 0; d < 3; ++d) {
      auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid_.centres(d));
      xc[d].assign(c.data(), c.data() + c.extent(0));
    }
    for (std::size_t k = 0; k < h.extent(2); ++k)
      for (std::size_t j = 0; j < h.extent(1); ++j)
        for (std::size_t i = 0; i < h.extent(0); ++i) {
          const double x[3] = {xc[0][i], xc[1][j], xc[2][k]};
          double dist = 1e30;
          for (int f = 0; f < 6; ++f) {
            if (box.kind(f) != FaceKind::no_slip) continue;
            const grid::Axis& a = grid_.axis(f / 2);
            const double plane = f % 2 ? a.node(a.cells()) : a.node(0);
            dist = std::min(dist, std::abs(x[f / 2] - plane));
          }
          h(i, j, k) = static_cast<Scalar>(dist);
        }
    Kokkos::deep_copy(wall_, h);
  }

  template <class Location, class F>
  void sample(const field_type& q, const F& fn) {
    auto h = Kokkos::create_mirror_view(q);
    Kokkos::deep_copy(h, q);
    const int g = grid_.ghosts();
    int n[3];
    for (int d = 0; d < 3; ++d) n[d] = grid::points_along<Location>(d, grid_.cells(d));
    auto coord = [&](int d, int i) {
      return Location::normal == d ? grid_.axis(d).node(i) : grid_.axis(d).centre(i);
    };
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) h(i + g, j + g, k + g) = static_cast<Scalar>(fn(coord(0, i), coord(1, j), coord(2, k)));
    Kokkos::deep_copy(q, h);
  }

  grid_type grid_;
  LesParams params_;
  Convection scheme_;
  Sgs model_;
  fields_type fields_;
  grid::LocalHalo<MemSpace> halo_;
  boundary_type bc_;
  poisson::PoissonBoundary pressure_boundary_;
  poisson::ConjugateGradient<MemSpace, Scalar> cg_;
  poisson::Projection<MemSpace, Scalar> projection_;
  field_type phi_, rhs_, wall_;  // ψ = dt φ (kept: the next step's first guess), D u*, wall distance
  field_type rhs_now_[3], rhs_old_[3], visc_[3];
  double min_width_[3]{};
  double time_ = 0.0, dt_old_ = 0.0;
  long steps_ = 0;
};

} // namespace crosswind::flow
