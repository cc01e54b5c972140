#pragma once
/// \file flow_case_run.hpp
/// \brief Runs a flow case (flow_case.hpp) with one compiled LesSolver type, and the
/// start-up dispatch from the case's scheme and SGS names to those types.
///
/// The case's `scheme.convection` and `scheme.sgs` are resolved once, before the run, by
/// `with_convection` and `with_sgs` (a switch each, calling a generic callable with the
/// policy object), so every kernel is compiled for its policies and no kernel branches on
/// a name. `run_flow_case<Convection, Sgs>` is the whole run for one combination; a driver
/// that wants fewer instantiations per translation unit calls `with_sgs` with one scheme
/// per file (examples/crosswind_case does).

#include <exception>
#include <optional>
#include <string>
#include <utility>

#include <Kokkos_Core.hpp>

#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/coupling/flow_case_forcing.hpp>
#include <crosswind/coupling/flow_case_inflow.hpp>
#include <crosswind/coupling/flow_run_monitor.hpp>
#include <crosswind/flow/convection/blended.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/convection/kawamura_kuwahara3.hpp>
#include <crosswind/flow/convection/upwind1.hpp>
#include <crosswind/flow/convection/zoned.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/flow/sgs/smagorinsky.hpp>
#include <crosswind/flow/sgs/wale.hpp>
#include <crosswind/flow/taylor_green.hpp>
#include <crosswind/io/checkpoint.hpp>

namespace crosswind::coupling {

/// The convection scheme object of kind K with the case's parameters.
template <ConvectionKind K>
auto convection_scheme(const FlowCase& k) {
  if constexpr (K == ConvectionKind::central2)
    return flow::convection::Central2{};
  else if constexpr (K == ConvectionKind::upwind1)
    return flow::convection::Upwind1{};
  else if constexpr (K == ConvectionKind::blended)
    return BlendedCentralUpwind(k.upwind_share);
  else if constexpr (K == ConvectionKind::zoned) {
    flow::convection::Box box;
    for (int d = 0; d < 3; ++d) {
      box.lo[d] = k.zone_lo[static_cast<std::size_t>(d)];
      box.hi[d] = k.zone_hi[static_cast<std::size_t>(d)];
    }
    return flow::convection::Zoned<flow::convection::KawamuraKuwahara3, BlendedCentralUpwind>(
        box, flow::convection::KawamuraKuwahara3{}, BlendedCentralUpwind(k.upwind_share));
  } else
    return flow::convection::KawamuraKuwahara3{};
}

/// Calls next(scheme) with the case's convection scheme (every scheme is instantiated).
template <class Next>
decltype(auto) with_convection(const FlowCase& k, Next&& next) {
  switch (k.convection) {
  case ConvectionKind::upwind1: return next(convection_scheme<ConvectionKind::upwind1>(k));
  case ConvectionKind::blended: return next(convection_scheme<ConvectionKind::blended>(k));
  case ConvectionKind::kawamura_kuwahara3: return next(convection_scheme<ConvectionKind::kawamura_kuwahara3>(k));
  case ConvectionKind::zoned: return next(convection_scheme<ConvectionKind::zoned>(k));
  case ConvectionKind::central2: break;
  }
  return next(convection_scheme<ConvectionKind::central2>(k));
}

/// Calls next(model) with the case's SGS model and its parameters.
template <class Next>
decltype(auto) with_sgs(const FlowCase& k, Next&& next) {
  namespace sgs = flow::sgs;
  switch (k.sgs) {
  case SgsKind::smagorinsky: {
    sgs::Smagorinsky<sgs::NoDamping> m;
    m.cs = k.cs;
    return next(m);
  }
  case SgsKind::smagorinsky_van_driest: {
    sgs::Smagorinsky<sgs::VanDriest> m;
    m.cs = k.cs;
    m.damping.params.nu = k.nu;
    m.damping.params.a_plus = k.a_plus;
    return next(m);
  }
  case SgsKind::wale: {
    sgs::Wale m;
    m.cw = k.cw;
    return next(m);
  }
  case SgsKind::none: break;
  }
  return next(sgs::NoModel{});
}

/// Sets the solver's initial velocity (and the exact pressure where there is one).
template <class Solver>
void set_initial_field(Solver& s, const FlowCase& k) {
  if (k.initial == InitialKind::taylor_green) {
    const flow::TaylorGreen tg{k.nu};
    s.set_velocity([tg](double x, double y, double) { return tg.component(0, 0.0, x, y); },
                   [tg](double x, double y, double) { return tg.component(1, 0.0, x, y); },
                   [](double, double, double) { return 0.0; });
    s.set_pressure([tg](double x, double y, double) { return tg.pressure(0.0, x, y); });
    return;
  }
  const auto v = k.initial == InitialKind::uniform ? k.initial_velocity : std::array<double, 3>{0.0, 0.0, 0.0};
  s.set_velocity([v](double, double, double) { return v[0]; }, [v](double, double, double) { return v[1]; },
                 [v](double, double, double) { return v[2]; });
}

/// The tag of a flow case run's checkpoints: <out_dir>/checkpoints/flow.<step>.ckpt.
inline constexpr const char* flow_checkpoint_tag = "flow";

/// \brief Runs the case with LesSolver<Convection, Sgs, FlowCaseInflow> and writes its
/// outputs (flow_run_monitor.hpp). Errors in the input throw crosswind::Error; a run that
/// fails ends with `ok = false` and the outputs so far.
///
/// Blow-up guard: after every step one reduction, LesSolver::local_cfl, which a value that
/// is not finite also trips; a step whose local CFL number exceeds time.cfl_limit stops the
/// run with a failure naming the step, the time, the quantity (u, v, w, p, nu_t or CFL),
/// the cell and its position (LesSolver::diagnose), after writing the flow as it failed
/// into vtk/<stem>_failed_<step>.vtr. The checkpoints, all of good steps, stay.
///
/// Checkpoints (options.checkpoint_interval > 0): every checkpoint_interval of simulated
/// time, and once after the last step (before the final outputs), into
/// <out_dir>/checkpoints (io::CheckpointFolder, the newest two kept). The payload: the
/// monitor's state (FlowRunMonitor::save_state), the bodies' (CaseBodies::save_state), the
/// solver's (LesSolver::save_state). options.restart continues from the newest valid one
/// (one refused is named in the log, and the one before it tried); with none, the run
/// starts from the beginning. The continued run writes the same bytes as an uninterrupted
/// one (same build, same thread count).
template <class Convection, class Sgs>
FlowRunResult run_flow_case(const FlowCase& k, const Convection& scheme, const Sgs& model,
                            const FlowRunOptions& options) {
  using Solver = flow::LesSolver<Convection, Sgs, FlowCaseInflow>;
  using Memory = typename Solver::memory_space;
  const typename Memory::execution_space exec;
  const auto grid = k.make_grid<Memory>();
  flow::LesParams params;
  params.nu = k.nu;
  params.poisson = k.poisson;
  Solver s(grid, k.boundary, params, scheme, model, k.inflow());
  set_initial_field(s, k);

  const io::CheckpointFolder checkpoints(options.out_dir + "/checkpoints", flow_checkpoint_tag, options.case_hash);
  std::optional<io::CheckpointReader> resume;
  if (options.restart) {
    auto found = checkpoints.newest_valid([](const std::string& why) { log::warning("{}; trying the one before it", why); });
    if (found.found) {
      log::info("continuing from the checkpoint of step {} (t = {} s)", found.header.step, found.header.time);
      resume.emplace(std::move(found.reader));
    } else {
      log::warning("no valid checkpoint in {}: the run starts from the beginning", checkpoints.folder());
    }
  }
  io::CheckpointReader* from = resume ? &*resume : nullptr;

  FlowRunMonitor<Memory> monitor(k, grid, options, from);
  // The immersed bodies ([[body]]), one forcing for all; none: it does nothing.
  CaseBodies<Memory> bodies(k, grid, options.out_dir, from);
  // SGS models with wall damping see the bodies' walls too (refreshed every step when a body moves).
  typename Solver::field_type box_wall, wall;
  if constexpr (Sgs::needs_wall_distance) {
    if (!bodies.empty()) {
      const auto& w0 = s.wall_distance();
      box_wall = typename Solver::field_type("crosswind::coupling::box_wall_distance", w0.extent(0), w0.extent(1), w0.extent(2));
      wall = typename Solver::field_type("crosswind::coupling::wall_distance", w0.extent(0), w0.extent(1), w0.extent(2));
      Kokkos::deep_copy(exec, box_wall, w0);
      bodies.fill_wall_distance(exec, box_wall, wall);
      s.set_wall_distance(wall);
    }
  }
  double last_checkpoint = 0.0;
  long checkpoint_step = -1;
  if (resume) {
    s.restore_state(*resume);  // the fields, and the wall distance the SGS model reads
    CROSSWIND_REQUIRE(resume->at_end(), "{}: the checkpoint holds more than this build reads (another version?)",
                      resume->origin());
    resume.reset();
    last_checkpoint = s.time();
    checkpoint_step = s.steps();
  } else {
    monitor.start(exec, s.fields(), s.kinetic_energy(exec));
    if (monitor.snapshots() > 0) bodies.write_surfaces(exec, grid, s.fields(), k.nu, s.time(), s.steps(), options.out_dir);
  }
  auto checkpoint = [&] {
    io::CheckpointWriter w;
    monitor.save_state(w);
    bodies.save_state(w);
    s.save_state(w);
    checkpoints.write(s.steps(), s.time(), w);
    last_checkpoint = s.time();
    checkpoint_step = s.steps();
  };
  const bool checkpointing = options.checkpoint_interval > 0.0;
  while (monitor.running(s.time(), s.steps())) {
    const double stable = s.max_stable_dt(1.0);
    const double dt = monitor.next_dt(s.time(), stable);
    flow::StepStatus st;
    try {
      if (bodies.any_moving()) {
        bodies.set_motion(s.time() + dt);
        if constexpr (Sgs::needs_wall_distance) {
          bodies.fill_wall_distance(exec, box_wall, wall);
          s.set_wall_distance(wall);
        }
      }
      st = s.step(exec, dt, bodies);
    } catch (const std::exception& e) {
      monitor.fail(s.steps() + 1, s.time() + dt, e.what());
      break;
    }
    // The blow-up guard: one reduction, which a value that is not finite also trips.
    const double cfl = s.local_cfl(exec, dt);
    if (!(cfl <= k.cfl_limit)) {
      const auto d = s.diagnose(dt);
      std::string why =
          d.quantity != "CFL"
              ? fmt::format("the flow blew up: {} = {} {}", d.quantity, d.value, d.where())
              : fmt::format("the CFL number reached {:.3g} (limit time.cfl_limit = {}) {}", cfl, k.cfl_limit, d.where());
      why += k.dt > 0.0 ? fmt::format("; lower time.dt (now {} s)", k.dt)
                        : fmt::format("; lower time.cfl (now {}) or time.max_dt", k.cfl);
      const std::string vtr = monitor.failure_snapshot(s.fields(), s.steps());
      if (!vtr.empty()) why += fmt::format("; the flow as it failed: {}", vtr);
      monitor.fail(s.steps(), s.time(), why);
      break;
    }
    bodies.record(exec, s.fields(), k.nu, s.steps(), k.history_interval);
    monitor.set_note(bodies.progress_note());
    const std::size_t snapshots = monitor.snapshots();
    const bool go = monitor.after_step(exec, s.time(), s.steps(), dt, dt / stable, st, s.kinetic_energy(exec), s.fields());
    if (monitor.snapshots() != snapshots) bodies.write_surfaces(exec, grid, s.fields(), k.nu, s.time(), s.steps(), options.out_dir);
    if (!go) break;
    if (checkpointing && s.time() >= last_checkpoint + options.checkpoint_interval - 1e-9 * options.checkpoint_interval)
      checkpoint();
  }
  // The state after the last step, before the final outputs: a restart of a finished run
  // writes those again, the same.
  if (checkpointing && monitor.result().ok && checkpoint_step != s.steps()) checkpoint();
  if (monitor.result().ok) bodies.record(exec, s.fields(), k.nu, s.steps(), k.history_interval, true);
  std::optional<flow::TaylorGreen> exact;
  if (k.has_exact_solution()) exact = flow::TaylorGreen{k.nu};
  const std::size_t snapshots = monitor.snapshots();
  FlowRunResult r = monitor.finish(exec, s.fields(), s.time(), s.steps(), exact);
  if (monitor.snapshots() != snapshots) bodies.write_surfaces(exec, grid, s.fields(), k.nu, s.time(), s.steps(), options.out_dir);
  r.bodies = bodies.summary();
  return r;
}

} // namespace crosswind::coupling
