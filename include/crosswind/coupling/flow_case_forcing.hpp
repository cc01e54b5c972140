#pragma once
/// \file flow_case_forcing.hpp
/// \brief The immersed bodies of a flow case run: one ibm::DirectForcing<CaseBody> per
/// `[[body]]`, called in turn as one forcing (so LesSolver::step takes one), their constant
/// motion, the wall distance they give the SGS model, and their loads, written per body to
/// DIR/body_<name>.csv.
///
/// body_<name>.csv: t, fx, fy, fz, mx, my, mz [s, N, N m] (the force and moment of the fluid
/// on the body, the moment about its moment_centre), and cx, cy, cz = F / (0.5 ρ U_ref² A_ref)
/// when reference_area is given; a row every output.history_interval steps, as history.csv,
/// each flushed as written.
///
/// It depends on the memory space only, not on the solver's policies (compiled once per
/// translation unit of the case runner).

#include <memory>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/body/stl_reader.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/coupling/flow_case_body.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/io/csv.hpp>

namespace crosswind::coupling {

/// \brief Every body of a case as one forcing (see the file comment). Holds the
/// TriangleSurfaces that back the stl bodies, so they live as long as the forcings.
template <class MemorySpace>
class CaseBodies {
public:
  using forcing_type = ibm::DirectForcing<CaseBody, MemorySpace, double>;
  using grid_type = grid::RectilinearGrid<MemorySpace>;
  using field_type = grid::Field<double, MemorySpace>;

  /// Builds the forcings (errors, e.g. a body outside the domain, name the body).
  CaseBodies(const FlowCase& k, const grid_type& grid, const std::string& out_dir) : specs_(k.bodies) {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      const BodySpec& s = specs_[i];
      try {
        body::SurfaceDistance surface{};
        if (s.kind == BodyKind::stl) {
          surfaces_.push_back(std::make_unique<body::TriangleSurface<MemorySpace>>(body::read_stl<MemorySpace>(s.resolved_path)));
          surface = surfaces_.back()->distance_function(s.band);
        }
        ibm::ForcingParams p;
        p.density = s.density;
        p.moment_centre = {s.moment_centre[0], s.moment_centre[1], s.moment_centre[2]};
        p.region_lo = {s.region_lo[0], s.region_lo[1], s.region_lo[2]};
        p.region_hi = {s.region_hi[0], s.region_hi[1], s.region_hi[2]};
        p.margin_cells = s.margin_cells;
        forcings_.emplace_back(grid, make_case_body(s, surface), body_motion(s, 0.0), p);
      } catch (const std::exception& e) {
        throw Error(fmt::format("body[{}] '{}': {}", i, s.name, e.what()));
      }
      std::vector<std::string> names{"t", "fx", "fy", "fz", "mx", "my", "mz"};
      if (s.has_coefficients()) names.insert(names.end(), {"cx", "cy", "cz"});
      csv_.push_back(std::make_unique<io::CsvWriter>(out_dir + "/body_" + s.name + ".csv", names));
    }
  }

  bool empty() const { return forcings_.empty(); }
  bool any_moving() const {
    for (const BodySpec& s : specs_)
      if (s.moving()) return true;
    return false;
  }
  const std::vector<forcing_type>& forcings() const { return forcings_; }

  /// The poses at t + dt of the moving bodies, before the step to it.
  void set_motion(double t_next) {
    for (std::size_t i = 0; i < specs_.size(); ++i)
      if (specs_[i].moving()) forcings_[i].set_motion(body_motion(specs_[i], t_next));
  }

  /// out = min(box walls `base`, each body's distance), cell centres.
  template <class Exec>
  void fill_wall_distance(const Exec& exec, const field_type& base, const field_type& out) {
    for (std::size_t i = 0; i < forcings_.size(); ++i) forcings_[i].fill_wall_distance(exec, i == 0 ? base : out, out);
  }

  /// The forcing LesSolver::step calls: each body's in turn. With the moving bodies' poses
  /// set a step ahead, on their new distances (bodies that overlap: the later one wins).
  template <class Exec, class Field>
  void operator()(const Exec& exec, const Field& u, const Field& v, const Field& w, const Field& p, double t,
                  double dt) {
    for (std::size_t i = 0; i < forcings_.size(); ++i) {
      try {
        forcings_[i](exec, u, v, w, p, t, dt);
      } catch (const std::exception& e) {
        throw Error(fmt::format("body[{}] '{}': {}", i, specs_[i].name, e.what()));
      }
    }
  }

  /// A row of each body's loads after step `steps` (every `interval` steps, or when `last`).
  void record(long steps, int interval, bool last = false) {
    if (steps <= 0 || (steps % interval != 0 && !last) || steps == last_recorded_) return;
    last_recorded_ = steps;
    for (std::size_t i = 0; i < forcings_.size(); ++i) {
      const ibm::BodyLoads& l = forcings_[i].loads();
      std::vector<double> row{l.time, l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z};
      const BodySpec& s = specs_[i];
      if (s.has_coefficients()) {
        const double q = 0.5 * s.density * s.reference_velocity * s.reference_velocity * s.reference_area;
        row.insert(row.end(), {l.force.x / q, l.force.y / q, l.force.z / q});
      }
      csv_[i]->row(row);
    }
  }

  /// For the progress line: the first body's fx, fy ("" without bodies).
  std::string progress_note() const {
    if (forcings_.empty()) return {};
    const ibm::BodyLoads& l = forcings_.front().loads();
    return fmt::format(", {} fx {:.4g} fy {:.4g} N", specs_.front().name, l.force.x, l.force.y);
  }

  /// For the summary: one line per body with its last loads.
  std::string summary() const {
    std::string s;
    for (std::size_t i = 0; i < forcings_.size(); ++i) {
      const ibm::BodyLoads& l = forcings_[i].loads();
      s += fmt::format("  body '{}': force ({:.6g}, {:.6g}, {:.6g}) N, moment ({:.6g}, {:.6g}, {:.6g}) N m at t = {:.6g} s",
                       specs_[i].name, l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z, l.time);
      if (specs_[i].has_coefficients()) {
        const BodySpec& b = specs_[i];
        const double q = 0.5 * b.density * b.reference_velocity * b.reference_velocity * b.reference_area;
        s += fmt::format(", cx {:.4g} cy {:.4g}", l.force.x / q, l.force.y / q);
      }
      s += "\n";
    }
    return s;
  }

private:
  std::vector<BodySpec> specs_;
  std::vector<std::unique_ptr<body::TriangleSurface<MemorySpace>>> surfaces_;
  std::vector<forcing_type> forcings_;
  std::vector<std::unique_ptr<io::CsvWriter>> csv_;
  long last_recorded_ = 0;
};

} // namespace crosswind::coupling
