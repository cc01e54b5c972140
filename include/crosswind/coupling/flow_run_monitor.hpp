#pragma once
/// \file flow_run_monitor.hpp
/// \brief Everything a flow case run does around the solver's steps: the time step, when
/// to stop (end time, step limit, steady state, a flow that is no longer finite), the
/// outputs (history, probes, VTK snapshots and their .pvd, lines), progress, the summary.
///
/// It depends on the memory space only, not on the solver's policies, so it is compiled
/// once however many solver types the case runner instantiates (run_flow_case in
/// flow_case_run.hpp drives it).
///
/// Outputs, in the run's folder (each row flushed as written, so a run that fails keeps
/// them up to its last step):
///   history.csv   step, t, dt, cfl, poisson_iterations, poisson_residual, max_divergence,
///                 kinetic_energy, boundary_imbalance: every output.history_interval steps and
///                 after the last step
///   probes.csv    t, <name>_u, <name>_v, <name>_w, <name>_p … at t = 0 and every
///                 output.probe_interval (io/probes.hpp)
///   vtk/<stem>_<step>.vtr and <stem>.pvd   snapshots at t = 0, every output.vtk_interval
///                 and at the end (io/vtk_rectilinear_writer.hpp, io/pvd_collection.hpp)
///   line_<name>.csv   s, x, y, z, u, v, w, p along each line at the end
///   body_<name>.csv   each immersed body's loads (flow_case_forcing.hpp, written by run_flow_case)
///   summary.csv   one row: steps, t, kinetic_energy, max_divergence, max_poisson_iterations,
///                 mean_poisson_iterations, steady, and, for a case with an exact solution,
///                 velocity_error, pressure_error (written on success)
///   timing.csv    one row: steps, first_step, wall_seconds: the wall time of this process,
///                 which ran from first_step (0, or the checkpoint a restart continued from);
///                 the one output that is not reproducible, so kept out of the others
///   vtk/<stem>_failed_<step>.vtr   the flow of a step the blow-up guard stopped (run_flow_case)
///
/// Checkpoints (run_flow_case, io/checkpoint.hpp): `save_state` writes everything here that
/// later outputs depend on (every CSV's length, the .pvd entries, the next output times, the
/// accumulated results, the steady-state reference fields); a monitor constructed with a
/// checkpoint reader continues from it, its CSVs cut back to the checkpoint's lengths.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/core/log.hpp>
#include <crosswind/core/progress.hpp>
#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/taylor_green.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/io/checkpoint.hpp>
#include <crosswind/io/csv.hpp>
#include <crosswind/io/probes.hpp>
#include <crosswind/io/pvd_collection.hpp>
#include <crosswind/io/vtk_rectilinear_writer.hpp>

namespace crosswind::coupling {

/// How and where a flow case runs.
struct FlowRunOptions {
  std::string out_dir = "out/flow_case";  ///< the outputs' folder (created if missing)
  std::string stem = "flow";             ///< names the .pvd and the snapshots
  bool quiet = false;                    ///< no progress display
  double checkpoint_interval = 0.0;      ///< simulated time between checkpoints [s]; 0: none
  bool restart = false;                  ///< continue from the newest valid checkpoint in out_dir/checkpoints
  std::uint64_t case_hash = 0;           ///< io::text_hash of the resolved case (the checkpoints' header)
};

/// What a flow case run did.
struct FlowRunResult {
  bool ok = true;               ///< false: the run stopped on a failure
  std::string failure;          ///< why, naming the step and the time
  long steps = 0;
  double time = 0.0;            ///< simulated time reached [s]
  double wall_seconds = 0.0;    ///< of this process (a restart: since it continued)
  long first_step = 0;          ///< where this process began: 0, or a restart's checkpoint
  double kinetic_energy = 0.0;  ///< at the end [m⁵/s²]
  double max_divergence = 0.0;  ///< largest max |D u| after any step [1/s]
  int max_poisson_iterations = 0;
  double mean_poisson_iterations = 0.0;
  long unconverged_solves = 0;  ///< pressure solves that stopped at poisson.max_iterations
  bool steady = false;          ///< stopped by the steady-state criterion
  double steady_rate = -1.0;    ///< the last max |du|/dt measured [m/s²]; -1: never checked
  bool has_exact = false;       ///< the errors below are set
  double velocity_error = 0.0;  ///< RMS of u, v, w minus the exact solution over the interior faces [m/s]
  double pressure_error = 0.0;  ///< RMS of p minus the exact one, both means removed, over the cells [m²/s²]
  std::string bodies;           ///< the immersed bodies' last loads, a line each (flow_case_forcing.hpp); "" without
};

namespace detail {

/// max |q − prev| over the index box [lo, hi), and prev = q there (one kernel).
template <class Exec, class Field>
double max_change_and_copy(const Exec& exec, const Field& q, const Field& prev, const int lo[3], const int hi[3]) {
  double m = 0.0;
  Kokkos::parallel_reduce(
      "crosswind::coupling::FlowRunMonitor::steady_change",
      Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(exec, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}),
      KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
        const double d = math::abs(q(i, j, k) - prev(i, j, k));
        if (d > acc) acc = d;
        prev(i, j, k) = q(i, j, k);
      },
      Kokkos::Max<double>(m));
  return m;
}

/// The interior points [lo, hi) of a field at `Location`.
template <class Location, class MemorySpace>
void interior_box(const grid::RectilinearGrid<MemorySpace>& grid, int lo[3], int hi[3]) {
  const int g = grid.ghosts();
  for (int d = 0; d < 3; ++d) {
    lo[d] = g;
    hi[d] = g + grid::points_along<Location>(d, grid.cells(d));
  }
}

} // namespace detail

/// \brief Time step, stopping, outputs and progress of one flow case run (see the file comment).
/// \tparam MemorySpace the solver's memory space
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
class FlowRunMonitor {
public:
  using grid_type = grid::RectilinearGrid<MemorySpace>;
  using fields_type = grid::StaggeredFields<double, MemorySpace>;
  using field_type = grid::Field<double, MemorySpace>;

  /// \param resume a checkpoint to continue from (at the monitor's part of it, which is
  ///               read here); null: a new run, whose start() follows
  FlowRunMonitor(const FlowCase& k, const grid_type& grid, const FlowRunOptions& options,
                 io::CheckpointReader* resume = nullptr)
      : case_(k), grid_(grid), options_(options), progress_(k.t_end, !options.quiet, k.log_interval) {
    namespace fs = std::filesystem;
    fs::create_directories(options.out_dir);
    const std::vector<std::string> history{"step", "t", "dt", "cfl", "poisson_iterations", "poisson_residual",
                                           "max_divergence", "kinetic_energy", "boundary_imbalance"};
    if (k.vtk_interval > 0.0) {
      fs::create_directories(file("vtk"));
      pvd_ = std::make_unique<io::PvdCollection>(file(options.stem + ".pvd"));
    }
    if (!resume) {
      history_ = std::make_unique<io::CsvWriter>(file("history.csv"), history);
      if (!k.probes.empty()) probes_ = std::make_unique<io::ProbeRecorder<MemorySpace>>(grid, k.probes, file("probes.csv"));
      return;
    }
    // The order of save_state.
    io::CheckpointReader& in = *resume;
    history_ = std::make_unique<io::CsvWriter>(file("history.csv"), history, 10, in.get<std::uint64_t>());
    const bool probes = in.get<bool>();
    CROSSWIND_REQUIRE(probes == !k.probes.empty(), "{}: the checkpoint {} probes, the case {}", in.origin(),
                      probes ? "has" : "has no", probes ? "none" : "has");
    if (probes)
      probes_ = std::make_unique<io::ProbeRecorder<MemorySpace>>(grid, k.probes, file("probes.csv"), in.get<std::uint64_t>());
    std::vector<io::PvdCollection::Entry> entries(in.get<std::uint64_t>());
    for (auto& e : entries) {
      in.get(e.time);
      in.get(e.file);
    }
    CROSSWIND_REQUIRE(pvd_ || entries.empty(), "{}: the checkpoint has VTK snapshots, the case writes none", in.origin());
    if (pvd_) pvd_->assign(std::move(entries));
    in.get(next_probe_);
    in.get(next_vtk_);
    in.get(last_check_);
    in.get(iterations_);
    in.get(last_row_);
    in.get(row_written_);
    in.get(result_.steps);
    in.get(result_.time);
    in.get(result_.kinetic_energy);
    in.get(result_.max_divergence);
    in.get(result_.max_poisson_iterations);
    in.get(result_.unconverged_solves);
    in.get(result_.steady);
    in.get(result_.steady_rate);
    first_step_ = result_.steps;
    const bool steady = in.get<bool>();
    CROSSWIND_REQUIRE(steady == (k.steady_tolerance > 0.0), "{}: the checkpoint's steady-state check does not match the case's",
                      in.origin());
    if (steady) {
      previous_[0] = grid::make_field<grid::FaceX, double>(grid, "coupling::FlowRunMonitor::previous_u");
      previous_[1] = grid::make_field<grid::FaceY, double>(grid, "coupling::FlowRunMonitor::previous_v");
      previous_[2] = grid::make_field<grid::FaceZ, double>(grid, "coupling::FlowRunMonitor::previous_w");
      for (const field_type& q : previous_) io::get_view(in, q);
    }
  }

  /// \brief Writes what the later outputs depend on, in the order the resuming constructor
  /// reads it: the CSVs' lengths, the .pvd's entries, the next probe and snapshot times, the
  /// last steady-state check and its reference fields, the pending history row, and the
  /// accumulated results (not the wall time).
  void save_state(io::CheckpointWriter& out) const {
    out.put(history_->bytes());
    out.put(static_cast<bool>(probes_));
    if (probes_) out.put(probes_->bytes());
    const std::vector<io::PvdCollection::Entry> none;
    const auto& entries = pvd_ ? pvd_->entries() : none;
    out.put(static_cast<std::uint64_t>(entries.size()));
    for (const auto& e : entries) {
      out.put(e.time);
      out.put(e.file);
    }
    out.put(next_probe_);
    out.put(next_vtk_);
    out.put(last_check_);
    out.put(iterations_);
    out.put(last_row_);
    out.put(row_written_);
    out.put(result_.steps);
    out.put(result_.time);
    out.put(result_.kinetic_energy);
    out.put(result_.max_divergence);
    out.put(result_.max_poisson_iterations);
    out.put(result_.unconverged_solves);
    out.put(result_.steady);
    out.put(result_.steady_rate);
    const bool steady = case_.steady_tolerance > 0.0;
    out.put(steady);
    if (steady)
      for (const field_type& q : previous_) io::put_view(out, q);
  }

  /// Writes vtk/<stem>_failed_<step>.vtr with the flow as it is (a failed step's, for
  /// diagnosis; not in the .pvd); its path, or "" when it could not be written (said in the log).
  std::string failure_snapshot(const fields_type& f, long steps) const noexcept {
    const std::string path = file(fmt::format("vtk/{}_failed_{:06d}.vtr", options_.stem, steps));
    try {
      std::filesystem::create_directories(file("vtk"));
      io::write_flow_vtr(path, grid_, f, {}, case_.vtk_precision);
      return path;
    } catch (const std::exception& e) {
      log::error("{}: the diagnostic snapshot could not be written: {}", path, e.what());
      return {};
    }
  }

  const FlowRunResult& result() const { return result_; }

  /// Text appended to the next progress lines (the first body's loads).
  void set_note(std::string note) { note_ = std::move(note); }

  /// The outputs at t = 0 (probes, the first snapshot) and the steady-state reference.
  template <class Exec>
  void start(const Exec& exec, const fields_type& f, double kinetic_energy) {
    result_.kinetic_energy = kinetic_energy;
    if (probes_) probes_->record(exec, 0.0, f);
    next_probe_ = case_.probe_interval;
    if (pvd_) snapshot(f, 0.0, 0);
    next_vtk_ = case_.vtk_interval;
    if (case_.steady_tolerance > 0.0) {
      const field_type* q[3] = {&f.u, &f.v, &f.w};
      for (int c = 0; c < 3; ++c) {
        previous_[c] = field_type("crosswind::coupling::FlowRunMonitor::previous", q[c]->extent(0), q[c]->extent(1),
                                  q[c]->extent(2));
        Kokkos::deep_copy(exec, previous_[c], *q[c]);
      }
    }
  }

  /// True while the run should take another step from time t after `steps` steps.
  bool running(double t, long steps) const {
    if (!result_.ok || result_.steady) return false;
    if (case_.max_steps > 0 && steps >= case_.max_steps) return false;
    return case_.t_end - t > 1e-12 * case_.t_end;
  }

  /// The next step from time t [s]: time.dt, or time.cfl × `stable` (the solver's
  /// max_stable_dt(1)), bounded by time.max_dt, and ending exactly at time.t_end.
  double next_dt(double t, double stable) const {
    double dt = case_.dt > 0.0 ? case_.dt : case_.cfl * stable;
    if (case_.max_dt > 0.0) dt = std::min(dt, case_.max_dt);
    const double left = case_.t_end - t;
    if (dt > left || left - dt < 1e-6 * dt) dt = left;
    return dt;
  }

  /// Records the step that ended at time t; false when the run must stop (its result says why).
  template <class Exec>
  bool after_step(const Exec& exec, double t, long steps, double dt, double cfl, const flow::StepStatus& st,
                  double kinetic_energy, const fields_type& f) {
    if (!std::isfinite(kinetic_energy) || !std::isfinite(st.max_divergence)) {
      // A fallback: the blow-up guard of run_flow_case (time.cfl_limit) stops a run before this.
      const std::string vtr = failure_snapshot(f, steps);
      fail(steps, t, fmt::format("the flow is no longer finite (kinetic energy {}, max divergence {}); lower the time "
                                 "step or the CFL number{}", kinetic_energy, st.max_divergence,
                                 vtr.empty() ? std::string() : "; the flow as it failed: " + vtr));
      return false;
    }
    last_row_ = {static_cast<double>(steps), t, dt, cfl, static_cast<double>(st.poisson.iterations),
                 st.poisson.relative_residual, st.max_divergence, kinetic_energy, st.boundary_imbalance};
    row_written_ = steps % case_.history_interval == 0;
    if (row_written_) history_->row(last_row_);
    result_.steps = steps;
    result_.time = t;
    result_.kinetic_energy = kinetic_energy;
    result_.max_divergence = std::max(result_.max_divergence, st.max_divergence);
    result_.max_poisson_iterations = std::max(result_.max_poisson_iterations, st.poisson.iterations);
    iterations_ += st.poisson.iterations;
    if (!st.poisson.converged) {
      if (result_.unconverged_solves == 0)
        log::warning("step {} (t = {:.6g} s): the pressure solve stopped at {} iterations with relative residual {:.3g} "
                     "(poisson.max_iterations, poisson.relative_tolerance); reported once, counted in the summary",
                     steps, t, st.poisson.iterations, st.poisson.relative_residual);
      ++result_.unconverged_solves;
    }
    const double eps = 1e-9 * std::max(dt, 1e-300);
    if (probes_ && t >= next_probe_ - eps) {
      probes_->record(exec, t, f);
      while (next_probe_ <= t + eps && case_.probe_interval > 0.0) next_probe_ += case_.probe_interval;
    }
    if (pvd_ && t >= next_vtk_ - eps) {
      snapshot(f, t, steps);
      while (next_vtk_ <= t + eps) next_vtk_ += case_.vtk_interval;
    }
    if (case_.steady_tolerance > 0.0 && t - last_check_ >= case_.steady_check_interval - eps) {
      double change = 0.0;
      int lo[3], hi[3];
      detail::interior_box<grid::FaceX>(grid_, lo, hi);
      change = std::max(change, detail::max_change_and_copy(exec, f.u, previous_[0], lo, hi));
      detail::interior_box<grid::FaceY>(grid_, lo, hi);
      change = std::max(change, detail::max_change_and_copy(exec, f.v, previous_[1], lo, hi));
      detail::interior_box<grid::FaceZ>(grid_, lo, hi);
      change = std::max(change, detail::max_change_and_copy(exec, f.w, previous_[2], lo, hi));
      result_.steady_rate = change / (t - last_check_);
      last_check_ = t;
      if (result_.steady_rate < case_.steady_tolerance) {
        result_.steady = true;
        log::info("steady at t = {:.6g} s (step {}): max |du/dt| = {:.3g} < time.steady_tolerance = {:.3g}", t, steps,
                  result_.steady_rate, case_.steady_tolerance);
      }
    }
    progress_.update(t, steps, fmt::format("CFL {:.3f}, Poisson {} it{}", cfl, st.poisson.iterations, note_));
    return !result_.steady;
  }

  /// Ends the run with a failure at `steps`, t (the outputs so far stay).
  void fail(long steps, double t, const std::string& why) {
    result_.ok = false;
    result_.failure = fmt::format("step {} (t = {:.6g} s): {}", steps, t, why);
  }

  /// The last outputs (history row, snapshot, lines, summary.csv) and the result.
  /// `exact`: the exact solution to measure the errors against, when the case has one.
  template <class Exec>
  FlowRunResult finish(const Exec& exec, const fields_type& f, double t, long steps,
                       const std::optional<flow::TaylorGreen>& exact) {
    progress_.finish();
    result_.wall_seconds = progress_.elapsed();
    result_.first_step = first_step_;
    result_.mean_poisson_iterations = steps > 0 ? static_cast<double>(iterations_) / static_cast<double>(steps) : 0.0;
    if (!result_.ok) return result_;
    if (!row_written_ && steps > 0) history_->row(last_row_);
    if (pvd_ && (pvd_->entries().empty() || pvd_->entries().back().time < t)) snapshot(f, t, steps);
    for (const LineSpec& line : case_.lines) write_line(exec, line, f);
    std::vector<std::string> names{"steps", "t", "kinetic_energy", "max_divergence", "max_poisson_iterations",
                                   "mean_poisson_iterations", "steady"};
    std::vector<double> row{static_cast<double>(steps), t, result_.kinetic_energy, result_.max_divergence,
                            static_cast<double>(result_.max_poisson_iterations), result_.mean_poisson_iterations,
                            result_.steady ? 1.0 : 0.0};
    if (exact) {
      exact_errors(exec, f, *exact, t);
      names.insert(names.end(), {"velocity_error", "pressure_error"});
      row.insert(row.end(), {result_.velocity_error, result_.pressure_error});
    }
    io::CsvWriter(file("summary.csv"), names).row(row);
    io::CsvWriter(file("timing.csv"), {"steps", "first_step", "wall_seconds"})
        .row({static_cast<double>(steps), static_cast<double>(first_step_), result_.wall_seconds});
    return result_;
  }

  /// The path of an output file.
  std::string file(const std::string& name) const { return options_.out_dir + "/" + name; }
  /// VTK snapshots written so far (0 without VTK output).
  std::size_t snapshots() const { return pvd_ ? pvd_->entries().size() : 0; }

  // Public only because CUDA's extended lambdas may not sit in private member functions.
  template <class Exec>
  void write_line(const Exec& exec, const LineSpec& line, const fields_type& f) const {
    std::vector<io::Probe> points;
    for (int n = 0; n < line.points; ++n) {
      const double s = static_cast<double>(n) / (line.points - 1);
      io::Probe p{fmt::format("{}_{}", line.name, n), 0.0, 0.0, 0.0};
      p.x = line.from[0] + s * (line.to[0] - line.from[0]);
      p.y = line.from[1] + s * (line.to[1] - line.from[1]);
      p.z = line.from[2] + s * (line.to[2] - line.from[2]);
      points.push_back(p);
    }
    const io::ProbeSet<MemorySpace> set(grid_, points);
    const auto values = set.sample(exec, f);
    io::CsvWriter csv(file("line_" + line.name + ".csv"), {"s", "x", "y", "z", "u", "v", "w", "p"});
    const double length = std::hypot(line.to[0] - line.from[0], line.to[1] - line.from[1], line.to[2] - line.from[2]);
    for (std::size_t n = 0; n < points.size(); ++n)
      csv.row({length * static_cast<double>(n) / (line.points - 1), points[n].x, points[n].y, points[n].z, values[n].u,
               values[n].v, values[n].w, values[n].p});
  }

  /// Σ (q − exact component c)² over the interior points of q at `Location` (blocks).
  template <class Location, class Exec>
  double squared_error(const Exec& exec, const field_type& q, int c, const flow::TaylorGreen& tg, double t) const {
    int lo[3], hi[3];
    detail::interior_box<Location>(grid_, lo, hi);
    const auto x = Location::normal == 0 ? grid_.nodes(0) : grid_.centres(0);
    const auto y = Location::normal == 1 ? grid_.nodes(1) : grid_.centres(1);
    double sum = 0.0;
    Kokkos::parallel_reduce(
        "crosswind::coupling::FlowRunMonitor::velocity_error",
        Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(exec, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double e = q(i, j, k) - tg.component(c, t, x(i), y(j));
          acc += e * e;
        },
        Kokkos::Sum<double>(sum));
    return sum;
  }

  /// The RMS errors against the exact Taylor–Green field at time t (a few reductions; once,
  /// at the end): velocity over every interior face point of u, v, w; pressure over the
  /// cells, each pressure with its volume-weighted mean removed.
  template <class Exec>
  void exact_errors(const Exec& exec, const fields_type& f, const flow::TaylorGreen& tg, double t) {
    double points = 0.0;
    for (int d = 0; d < 3; ++d)
      points += static_cast<double>(grid_.cell_count()) / grid_.cells(d) * (grid_.cells(d) + 1);
    const double sum = squared_error<grid::FaceX>(exec, f.u, 0, tg, t) + squared_error<grid::FaceY>(exec, f.v, 1, tg, t) +
                       squared_error<grid::FaceZ>(exec, f.w, 2, tg, t);
    result_.velocity_error = std::sqrt(sum / points);
    int lo[3], hi[3];
    detail::interior_box<grid::Cell>(grid_, lo, hi);
    const auto x = grid_.centres(0), y = grid_.centres(1);
    const auto wx = grid_.widths(0), wy = grid_.widths(1), wz = grid_.widths(2);
    const auto p = f.p;
    const Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>> cells(exec, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]});
    double mean_num = 0.0, mean_exact = 0.0, volume = 0.0;
    Kokkos::parallel_reduce(
        "crosswind::coupling::FlowRunMonitor::pressure_means", cells,
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& a, double& b, double& v) {
          const double dv = wx(i) * wy(j) * wz(k);
          a += dv * p(i, j, k);
          b += dv * tg.pressure(t, x(i), y(j));
          v += dv;
        },
        Kokkos::Sum<double>(mean_num), Kokkos::Sum<double>(mean_exact), Kokkos::Sum<double>(volume));
    const double shift = (mean_num - mean_exact) / volume;
    double ep = 0.0;
    Kokkos::parallel_reduce(
        "crosswind::coupling::FlowRunMonitor::pressure_error", cells,
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          const double e = p(i, j, k) - tg.pressure(t, x(i), y(j)) - shift;
          acc += e * e;
        },
        Kokkos::Sum<double>(ep));
    result_.pressure_error = std::sqrt(ep / static_cast<double>(grid_.cell_count()));
    result_.has_exact = true;
  }

private:
  void snapshot(const fields_type& f, double t, long steps) {
    const std::string path = file(fmt::format("vtk/{}_{:06d}.vtr", options_.stem, steps));
    io::write_flow_vtr(path, grid_, f, {}, case_.vtk_precision);
    pvd_->add(t, path);
  }

  const FlowCase& case_;
  grid_type grid_;
  FlowRunOptions options_;
  Progress progress_;
  std::unique_ptr<io::CsvWriter> history_;
  std::unique_ptr<io::ProbeRecorder<MemorySpace>> probes_;
  std::unique_ptr<io::PvdCollection> pvd_;
  field_type previous_[3];
  std::vector<double> last_row_;
  bool row_written_ = true;
  double next_probe_ = 0.0, next_vtk_ = 0.0, last_check_ = 0.0;
  long iterations_ = 0;
  long first_step_ = 0;  // where this process began (a restart's checkpoint)
  std::string note_;
  FlowRunResult result_;
};

/// The summary printed at the end of a run.
inline std::string flow_run_summary(const FlowCase& k, const FlowRunResult& r, const std::string& out_dir) {
  const long taken = r.steps - r.first_step;
  std::string s = fmt::format("{} steps to t = {:.6g} s{} in {} ({:.3g} steps/s); scheme {}, sgs {}\n", r.steps, r.time,
                              r.first_step > 0 ? fmt::format(" (continued from step {})", r.first_step) : std::string(),
                              Progress::duration(r.wall_seconds), r.wall_seconds > 0 ? taken / r.wall_seconds : 0.0,
                              k.convection_name, k.sgs_name);
  s += fmt::format("  kinetic energy {:.6g} m^5/s^2, worst max |div u| {:.3g} 1/s, Poisson iterations mean {:.2f} max {}",
                   r.kinetic_energy, r.max_divergence, r.mean_poisson_iterations, r.max_poisson_iterations);
  if (r.unconverged_solves > 0) s += fmt::format(" ({} solves not converged)", r.unconverged_solves);
  s += "\n";
  if (k.steady_tolerance > 0.0)
    s += r.steady ? fmt::format("  steady: max |du/dt| = {:.3g} m/s^2\n", r.steady_rate)
                  : (r.steady_rate < 0.0 ? std::string("  not steady by the end (no steady-state check was due yet)\n")
                                         : fmt::format("  not steady by the end (last max |du/dt| = {:.3g} m/s^2)\n",
                                                       r.steady_rate));
  if (r.has_exact)
    s += fmt::format("  error against the exact Taylor-Green solution: velocity {:.6e} m/s, pressure {:.6e} m^2/s^2 (RMS)\n",
                     r.velocity_error, r.pressure_error);
  s += r.bodies;
  if (!r.ok) s += fmt::format("  FAILED at {}\n", r.failure);
  s += fmt::format("  outputs in {}/", out_dir);
  return s;
}

} // namespace crosswind::coupling
