#pragma once
/// \file les.hpp
/// \brief The LES aero-force provider: the side force and yaw moment from a large-eddy
/// simulation of the air around the body, advanced once per coupling step (aero_contract.hpp).
///
/// Each coupling step [t, t + Δt] (`synchronize`, called by coupling::Run before the vehicle
/// advances):
///   1. the mesh-motion policy turns the vehicle's kinematics at t into the grid frame's
///      position and velocity over the ground and the body's yaw in the grid (motion/);
///   2. the flow gets the frame's inertial force f_r = −a (paper eq 2), the origin's
///      acceleration in frame axes, and for a turning frame (RotatingFrame) its rotation
///      Ω(t) and Ω̇ = (Ω(t) − Ω(t − Δt)) / Δt (flow::LesSolver::set_frame_rotation); and the
///      gust inflow of that frame (flow/boundary/gust_inflow.hpp). With W = R(ψ_f)ᵀ V_f the
///      frame's velocity in its own axes, a = dW/dt + Ω ẑ × W, discretely
///        a = (W(t) − W(t − Δt)) / Δt + Ω̄ ẑ × W̄,  Ω̄, W̄ the means of the two instants,
///      exact for a vehicle turning steadily (constant U, V, r: a = r ẑ × (U, V), the
///      centripetal acceleration), so the still air seen from it is a discrete steady state;
///      for a frame that does not turn (ψ_f = 0) it is (V_f(t) − V_f(t − Δt)) / Δt to the bit;
///   3. the body is placed at its pose at t + Δt, ψ_b + r_b Δt (the forcing acts on the velocity
///      of t + Δt), with its rigid velocity r_b ẑ × (x − x_CG); the SGS wall distance follows
///      it (ψ_b = r_b = 0 in the rotating frame: the body and its wall distance stay put);
///   4. one flow step of Δt with the immersed-body forcing (ibm/direct_forcing.hpp);
///   5. the loads of the momentum balance, in the grid's axes, become the body-axis side
///      force and the yaw moment about the CG: Fw = −F_x sin ψ_b + F_y cos ψ_b, Mw = M_z.
///      In a turning frame they first lose the Euler force on the air held inside the body,
///      ρ ∫_B −Ω̇ ẑ × x dV (force) and −ρ Ω̇ ∫_B (x² + y²) dV (moment), which the forcing
///      cancels there and the momentum balance therefore counts: MovingBody's balance has no
///      such term (its inner air turns with the body, and the change of that air's momentum,
///      which the balance adds back, cancels it), so without the correction the two
///      would differ by ρ Ω̇ J_B in Mw (a 12 × 2.5 × 3.3 m box 1.7 m ahead of its centre:
///      J_B ≈ 1 500 m⁵, 1.8 kN m per rad/s²).
///      The body-fixed moments are summed once over the cells whose centre is inside.
///      Both keep the inner air's share of the translation, ρ V_B f_r, and of the turn,
///      ρ Ω² ∫_B x dV (MovingBody: the momentum flux of its turning inner air); body_loads()
///      gives the balance's loads as they are;
///   6. the vehicle gets them through a first-order low-pass filter of time constant τ_f
///      (`load_filter`; 0: none), y ← y + Δt/(τ_f + Δt) (x − y). Why: when the body yaws,
///      velocity points change class (fluid → interface) and their forced value jumps, which
///      puts spikes of one to three steps into the momentum-balance loads (10⁵ N m in the
///      yaw moment on the smoke grid); the default τ_f = 0.02 s removes them and delays the
///      loads by 0.02 s, against the 0.3 s of the entry peaks and the vehicle's 1 s yaw response.
/// The vehicle then sub-steps over [t, t + Δt] with those loads held: an explicit,
/// staggered exchange once per flow step, as the paper's ("their results are explicitly
/// exchanged with each other at every time step"). The flow is one step ahead of the
/// vehicle: the loads used on [t, t + Δt] belong to the flow at t + Δt, computed with the
/// body where the vehicle at t says it will be.
///
/// The grid origin is the CG; the body is defined in its own frame, where the CG sits at
/// `LesCouplingParams::centre_of_gravity` (for the truck: behind and above the nose, body/
/// truck.hpp); its z is kept (the road stays at the grid's z = 0).
///
/// Copies share one flow (the state lives behind a shared pointer): coupling::Run holds the
/// provider by value, and the caller keeps a handle to read the flow for its outputs.

#include <array>
#include <cmath>
#include <memory>
#include <utility>

#include <Kokkos_Core.hpp>

#include <crosswind/aero/aero_contract.hpp>
#include <crosswind/aero/relative_wind.hpp>
#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/flow/boundary/gust_inflow.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/io/checkpoint.hpp>
#include <crosswind/motion/motion_contract.hpp>
#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::aero {

namespace detail {

/// The air volume inside a placed body, over the interior cells whose centre it holds:
/// its first moments ∫ x dV, ∫ y dV and ∫ (x² + y²) dV about the grid's z axis [m⁴, m⁴, m⁵].
/// Launches three reductions and blocks.
template <class Exec, class Grid, class Placed>
std::array<double, 3> inner_air_moments(const Exec& exec, const Grid& grid, const Placed& placed) {
  const auto xc = grid.centres(0), yc = grid.centres(1), zc = grid.centres(2);
  const auto w0 = grid.widths(0), w1 = grid.widths(1), w2 = grid.widths(2);
  const int g = grid.ghosts();
  const crosswind::detail::CellBox box{{g, g, g}, {g + grid.cells(0), g + grid.cells(1), g + grid.cells(2)}};
  std::array<double, 3> m{};
  for (int q = 0; q < 3; ++q)
    m[q] = crosswind::detail::sum_cells(
        "crosswind::aero::inner_air_moments", exec, box, KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double x = xc(i), y = yc(j);
          if (placed.distance(x, y, zc(k)) < 0.0) acc += (q == 0 ? x : (q == 1 ? y : x * x + y * y)) * w0(i) * w1(j) * w2(k);
        });
  return m;
}

} // namespace detail

/// How an aero::Les begins: with its spin-up, or left for the caller to call spin_up()
/// (to handle its failure with the provider in hand) or restore_state (a restart).
enum class LesStart { spin_up, deferred };

/// Parameters of the coupling between the flow and the vehicle.
struct LesCouplingParams {
  double density = 1.2;         ///< ρ of the air [kg/m³] (the flow is kinematic; loads are ρ times it)
  double dt = 2.0e-3;           ///< the flow step, which is the coupling step [s]
  double cfl_limit = 1.0;       ///< a step whose CFL number (LesSolver::local_cfl) exceeds this is an error
  double spinup = 0.0;          ///< flow time before t = 0 with the vehicle held at its initial state [s]
  body::Vec3 centre_of_gravity{};  ///< the CG in the body's own frame [m] (its z: the height of the moments)
  body::Vec3 region_lo{}, region_hi{};  ///< forcing box in the grid [m] (ibm::ForcingParams); empty: automatic
  double gust_smoothing = 0.0;  ///< flow::GustInflow::smoothing [m]
  double load_filter = 0.0;     ///< τ_f of the loads' low-pass filter [s] (0: none)
  double interface_ramp = 0.5;  ///< ibm::ForcingParams::interface_ramp (the body moves)
  int pressure_extension = 3;   ///< ibm::ForcingParams::pressure_extension (the body moves)
  const char* dt_key = "les.dt";  ///< how the case file names dt, for the CFL error
};

/// \brief Aerodynamic loads from an LES (aero_contract.hpp).
/// \tparam Flow   a flow::LesSolver whose Dirichlet faces take a flow::GustInflow
/// \tparam Motion a mesh-motion policy (motion/motion_contract.hpp)
/// \tparam Body   a signed-distance body in its own frame (body/body_contract.hpp)
template <class Flow, class Motion, class Body>
class Les {
public:
  static constexpr const char* name = "les";
  using flow_type = Flow;
  using memory_space = typename Flow::memory_space;
  using execution_space = typename memory_space::execution_space;
  using forcing_type = ibm::DirectForcing<Body, memory_space, typename Flow::scalar_type>;
  using field_type = typename Flow::field_type;

  /// \param flow    the solver, its fields at their initial state (they are set here to
  ///                the still air seen from the initial frame)
  /// \param initial the vehicle's kinematics at t = 0
  /// \param start   `spin_up`: the flow starts as described above; `deferred`: it is left
  ///                as given until spin_up() or restore_state (a restart: the spin-up of a
  ///                large grid would cost hours only to be overwritten)
  Les(Flow flow, const Body& body, const Motion& motion, const wind::CrosswindBand& band,
      const LesCouplingParams& params, const BodyKinematics& initial, LesStart start = LesStart::spin_up)
      : s_(std::make_shared<State>(std::move(flow), body, motion, band, params, initial)) {
    static_assert(motion::check_valid_mesh_motion<Motion>());
    if (start == LesStart::spin_up) s_->start();
  }

  /// The still air of the initial frame and the spin-up (for LesStart::deferred).
  void spin_up() { s_->start(); }

  /// Writes the flow, the forcing and the coupling's own state (io/checkpoint.hpp): the
  /// frame of the last step (the next inertial force is a difference from it), the held
  /// and filtered loads, the spin-up offset, the wall distance of the body's last yaw.
  void save_state(io::CheckpointWriter& out) const {
    const State& s = *s_;
    s.flow.save_state(out);
    s.forcing.save_state(out);
    out.put(s.frame);
    out.put(s.status);
    const double loads[] = {s.Fw, s.Mw, s.raw_Fw, s.raw_Mw, s.cfl, s.offset, s.wall_yaw};  // no brace list in the
    for (double v : loads) out.put(v);                                                    // range-for: nvcc 11.8
    out.put(s.filtered);
    out.put(s.wall_filled);
    if (s.wall_filled) {
      io::put_view(out, s.box_wall);
      io::put_view(out, s.wall);
    }
    out.put(s.inner_air);
    out.put(s.inner_air_known);
  }
  void restore_state(io::CheckpointReader& in) {
    State& s = *s_;
    s.flow.restore_state(in);
    s.forcing.restore_state(in);
    in.get(s.frame);
    in.get(s.status);
    for (double* v : {&s.Fw, &s.Mw, &s.raw_Fw, &s.raw_Mw, &s.cfl, &s.offset, &s.wall_yaw}) in.get(*v);
    in.get(s.filtered);
    in.get(s.wall_filled);
    if (s.wall_filled) {
      const auto& w0 = s.flow.wall_distance();
      s.box_wall = field_type("crosswind::aero::Les::box_wall", w0.extent(0), w0.extent(1), w0.extent(2));
      s.wall = field_type("crosswind::aero::Les::wall", w0.extent(0), w0.extent(1), w0.extent(2));
      io::get_view(in, s.box_wall);
      io::get_view(in, s.wall);
    }
    in.get(s.inner_air);
    in.get(s.inner_air_known);
  }

  /// Advances the flow over [t, t + dt] with the vehicle's kinematics at t; holds the loads.
  void synchronize(double t, const BodyKinematics& k) { s_->advance(t, k); }

  /// The loads of the last synchronize, and the wind at the CG for the record.
  AeroLoads evaluate(const BodyKinematics& k) const {
    AeroLoads out;
    out.Fw = s_->Fw;
    out.Mw = s_->Mw;
    out.Vcw = s_->band(k.X);
    const RelativeWind w = relative_wind(out.Vcw, std::sin(k.psi), std::cos(k.psi), k.U, k.V);
    out.beta = w.beta;
    out.VR = w.VR;
    return out;
  }

  const Flow& flow() const { return s_->flow; }
  const forcing_type& forcing() const { return s_->forcing; }
  /// The six load components of the last step, grid (ground) axes, moments about the CG [N, N m].
  const ibm::BodyLoads& body_loads() const { return s_->forcing.loads(); }
  /// The grid frame of the last step.
  const motion::FrameKinematics& frame() const { return s_->frame; }
  const flow::StepStatus& last_status() const { return s_->status; }
  /// Fw, Mw of the last step before the low-pass filter [N, N m].
  double raw_side_force() const { return s_->raw_Fw; }
  double raw_yaw_moment() const { return s_->raw_Mw; }
  /// CFL number of the last step.
  double cfl() const { return s_->cfl; }
  const LesCouplingParams& params() const { return s_->params; }
  /// Flow time minus vehicle time: the spin-up [s].
  double time_offset() const { return s_->offset; }

private:
  struct State {
    Flow flow;
    Motion motion;
    wind::CrosswindBand band;
    LesCouplingParams params;
    BodyKinematics initial;
    forcing_type forcing;
    field_type box_wall, wall;
    motion::FrameKinematics frame{};
    flow::StepStatus status{};
    double Fw = 0.0, Mw = 0.0, raw_Fw = 0.0, raw_Mw = 0.0, cfl = 0.0, offset = 0.0;
    bool filtered = false;
    double wall_yaw = 0.0;
    bool wall_filled = false;
    std::array<double, 3> inner_air{};  // detail::inner_air_moments of the body (fixed in a rotating frame)
    bool inner_air_known = false;
    execution_space exec{};

    State(Flow f, const Body& body, const Motion& m, const wind::CrosswindBand& b, const LesCouplingParams& p,
          const BodyKinematics& k0)
        : flow(std::move(f)),
          motion(m),
          band(b),
          params(p),
          initial(k0),
          forcing(flow.grid(), body, pose(m.frame(k0), 0.0, p), forcing_params(p)) {
      CROSSWIND_REQUIRE(p.dt > 0.0 && std::isfinite(p.dt), "{} must be positive, got {} s", p.dt_key, p.dt);
      CROSSWIND_REQUIRE(p.spinup >= 0.0, "les spin-up must be >= 0, got {} s", p.spinup);
      CROSSWIND_REQUIRE(p.cfl_limit > 0.0, "les CFL limit must be positive, got {}", p.cfl_limit);
      CROSSWIND_REQUIRE(p.load_filter >= 0.0, "les load filter must be >= 0, got {} s", p.load_filter);
    }

    static ibm::ForcingParams forcing_params(const LesCouplingParams& p) {
      ibm::ForcingParams f;
      f.density = p.density;
      f.moment_centre = p.centre_of_gravity;
      f.region_lo = p.region_lo;
      f.region_hi = p.region_hi;
      f.interface_ramp = p.interface_ramp;
      f.pressure_extension = p.pressure_extension;
      return f;
    }

    /// The body's pose and rigid velocity in the grid, `ahead` seconds after the frame's instant.
    static ibm::RigidMotion pose(const motion::FrameKinematics& f, double ahead, const LesCouplingParams& p) {
      const double yaw = f.body_yaw + f.body_yaw_rate * ahead, r = f.body_yaw_rate;
      const double c = std::cos(yaw), s = std::sin(yaw);
      const body::Vec3 g = p.centre_of_gravity;
      ibm::RigidMotion m;
      // The body origin sits where the CG (at the grid origin) minus the turned CG offset puts it.
      m.placement.translation = {-(c * g.x - s * g.y), -(s * g.x + c * g.y), 0.0};
      m.placement.yaw = yaw;
      const body::Vec3 t = m.placement.translation;
      m.velocity = {-r * t.y, r * t.x, 0.0};
      m.angular_velocity = {0.0, 0.0, r};
      return m;
    }

    flow::GustInflow inflow(const motion::FrameKinematics& f, bool frozen) const {
      flow::GustInflow in;
      in.band = band;
      in.X_origin = f.X;
      in.t_origin = flow.time();
      in.Vx = f.Vx;
      in.Vy = f.Vy;
      in.frame_yaw = f.frame_yaw;
      in.frame_yaw_rate = f.frame_yaw_rate;
      in.frozen = frozen;
      in.smoothing = params.gust_smoothing;
      return in;
    }

    /// The frame's velocity in its own axes, R(ψ_f)ᵀ (Vx, Vy).
    static std::array<double, 2> own_axes_velocity(const motion::FrameKinematics& f) {
      if (f.frame_yaw == 0.0) return {f.Vx, f.Vy};
      const double c = std::cos(f.frame_yaw), s = std::sin(f.frame_yaw);
      return {c * f.Vx + s * f.Vy, -s * f.Vx + c * f.Vy};
    }

    /// The inertial force of the frame moving from `prev` to `next` over dt, in next's axes
    /// (step 2 above); prev = next: that of a steady turn.
    static std::array<double, 3> inertial_force(const motion::FrameKinematics& prev, const motion::FrameKinematics& next,
                                                double dt) {
      const std::array<double, 2> w0 = own_axes_velocity(prev), w1 = own_axes_velocity(next);
      std::array<double, 3> f{-(w1[0] - w0[0]) / dt, -(w1[1] - w0[1]) / dt, 0.0};
      const double omega = 0.5 * (prev.frame_yaw_rate + next.frame_yaw_rate);
      if (omega != 0.0) {  // − Ω̄ ẑ × W̄, ẑ × W = (−W_y, W_x)
        f[0] += omega * 0.5 * (w0[1] + w1[1]);
        f[1] -= omega * 0.5 * (w0[0] + w1[0]);
      }
      return f;
    }

    /// The frame's inertial terms for the flow step that starts at `next`.
    void set_frame_terms(const motion::FrameKinematics& prev, const motion::FrameKinematics& next) {
      flow.set_body_force(inertial_force(prev, next, params.dt));
      flow.set_frame_rotation(next.frame_yaw_rate, (next.frame_yaw_rate - prev.frame_yaw_rate) / params.dt);
    }

    /// Still air seen from the initial frame, then the spin-up (in the initial frame's steady motion).
    void start() {
      BodyKinematics k0 = initial;
      k0.t = 0.0;
      frame = motion.frame(k0);
      set_frame_terms(frame, frame);
      const flow::GustInflow in = inflow(frame, true);
      flow.set_inflow(in);
      flow.set_velocity([in](double x, double y, double z) { return in.velocity(0, 0, in.t_origin, x, y, z); },
                        [in](double x, double y, double z) { return in.velocity(0, 1, in.t_origin, x, y, z); },
                        [](double, double, double) { return 0.0; });
      const auto steps = static_cast<long>(std::llround(params.spinup / params.dt));
      for (long n = 0; n < steps; ++n) step(frame, true);
      offset = flow.time();
    }

    void advance(double t, const BodyKinematics& k) {
      CROSSWIND_REQUIRE(std::abs(flow.time() - offset - t) < 1e-3 * params.dt,
                        "les: the vehicle is at t = {} s but the flow at t = {} s; the coupling step must be {} = {} s",
                        t, flow.time() - offset, params.dt_key, params.dt);
      const motion::FrameKinematics next = motion.frame(k);
      set_frame_terms(frame, next);
      frame = next;
      step(frame, false);
      const ibm::BodyLoads& l = forcing.loads();
      const double yaw = forcing.motion().placement.yaw;
      double Fx = l.force.x, Fy = l.force.y, Mz = l.moment.z;
      const double omega_dot = flow.params().frame_rotation_rate;
      if (omega_dot != 0.0) {  // step 5: the turning frame's Euler force on the inner air
        if (!inner_air_known) {
          inner_air = detail::inner_air_moments(exec, flow.grid(), forcing.placed());
          inner_air_known = true;
        }
        const double rho = params.density;
        Fx -= rho * omega_dot * inner_air[1];
        Fy += rho * omega_dot * inner_air[0];
        Mz += rho * omega_dot * inner_air[2];
      }
      raw_Fw = -Fx * std::sin(yaw) + Fy * std::cos(yaw);
      raw_Mw = Mz;
      const double a = filtered ? params.dt / (params.load_filter + params.dt) : 1.0;
      Fw += a * (raw_Fw - Fw);
      Mw += a * (raw_Mw - Mw);
      filtered = true;
      CROSSWIND_REQUIRE(std::isfinite(Fw) && std::isfinite(Mw),
                        "les: the loads are not finite at t = {} s (flow step {}); the flow has blown up", t + params.dt,
                        flow.steps());
    }

    void step(const motion::FrameKinematics& f, bool frozen) {
      flow.set_inflow(inflow(f, frozen));
      forcing.set_motion(pose(f, params.dt, params));
      if constexpr (Flow::sgs_type::needs_wall_distance) {
        const double yaw = forcing.motion().placement.yaw;
        if (!wall_filled || yaw != wall_yaw) {
          if (!wall_filled) {
            const auto& w0 = flow.wall_distance();
            box_wall = field_type("crosswind::aero::Les::box_wall", w0.extent(0), w0.extent(1), w0.extent(2));
            wall = field_type("crosswind::aero::Les::wall", w0.extent(0), w0.extent(1), w0.extent(2));
            Kokkos::deep_copy(exec, box_wall, w0);
          }
          forcing.fill_wall_distance(exec, box_wall, wall);
          flow.set_wall_distance(wall);
          wall_filled = true;
          wall_yaw = yaw;
        }
      }
      status = flow.step(exec, params.dt, forcing);
      forcing.extend_pressure(exec, flow.fields().p);
      // The blow-up guard: one reduction per step, which a value that is not finite also trips.
      cfl = flow.local_cfl(exec, params.dt);
      if (!(cfl <= params.cfl_limit)) {
        const auto d = flow.diagnose(params.dt);
        const double t = flow.time() - params.spinup;  // the vehicle's time (negative: in the spin-up)
        if (d.quantity != "CFL")
          throw Error(fmt::format("les: the flow blew up in flow step {} (t = {:.6g} s): {} = {} {}; lower {} (now {} s) or "
                                  "refine less",
                                  flow.steps(), t, d.quantity, d.value, d.where(), params.dt_key, params.dt));
        throw Error(fmt::format("les: the CFL number reached {:.3g} (limit {}) in flow step {} (t = {:.6g} s) {}; lower {} "
                                "(now {} s) or refine less",
                                cfl, params.cfl_limit, flow.steps(), t, d.where(), params.dt_key, params.dt));
      }
    }
  };

  std::shared_ptr<State> s_;
};

} // namespace crosswind::aero
