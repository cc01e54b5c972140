#pragma once
/// \file flow_case_forcing.hpp
/// \brief The immersed bodies of a flow case run: one ibm::DirectForcing<CaseBody> per
/// `[[body]]`, called in turn as one forcing (so LesSolver::step takes one), their constant
/// motion, the wall distance they give the SGS model, and their loads, written per body to
/// DIR/body_<name>.csv.
///
/// body_<name>.csv: t, fx, fy, fz, mx, my, mz [s, N, N m] (the force and moment of the fluid
/// on the body from the momentum balance of the forcing, the moment about its
/// moment_centre), then fx_surface, fy_surface, fz_surface (the same force from the surface
/// pressure and shear, ibm/surface_loads.hpp; not for a body cut by the domain, which has
/// no closed surface in it), and cx, cy, cz = F / (0.5 ρ U_ref² A_ref)
/// when reference_area is given; a row every output.history_interval steps, as history.csv,
/// each flushed as written.
///
/// At every VTK snapshot, vtk/body_<name>_<step>.vtp with the surface's per-triangle `p`
/// (kinematic surface pressure, m²/s²) and `cp` = (p − p_ref) / (0.5 U_ref²), p_ref the
/// pressure at the centre of the x_lo face (half a cell in), and body_<name>.pvd collecting
/// them. The surface is the STL's own, or, for the other kinds, the marching-tetrahedra
/// surface of the body (body/surface_mesher.hpp) at the finest cell width of the grid near
/// it (at least 1/200 of the body's extent).
///
/// Checkpoints (run_flow_case): `save_state` writes each body's CSV length, .pvd entries and
/// forcing state (ibm::DirectForcing::save_state: pose, last loads, momentum of the forced
/// points) and the last step recorded; constructed with a checkpoint reader, the bodies
/// continue from it. Their distance fields are not saved: the forcing's are recomputed from
/// the restored pose at its next call, and the wall distance the SGS model reads is the
/// solver's (LesSolver::save_state writes it).
///
/// It depends on the memory space only, not on the solver's policies (compiled once per
/// translation unit of the case runner).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/body/stl_reader.hpp>
#include <crosswind/body/surface_mesher.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/body/vtp_writer.hpp>
#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/coupling/flow_case_body.hpp>
#include <crosswind/core/log.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/point_interpolation.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/ibm/surface_loads.hpp>
#include <crosswind/io/checkpoint.hpp>
#include <crosswind/io/csv.hpp>
#include <crosswind/io/pvd_collection.hpp>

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
  /// \param resume a checkpoint to continue from, at the bodies' part of it (read here)
  CaseBodies(const FlowCase& k, const grid_type& grid, const std::string& out_dir, io::CheckpointReader* resume = nullptr)
      : specs_(k.bodies) {
    if (resume) {
      const auto n = resume->get<std::uint64_t>();
      CROSSWIND_REQUIRE(n == specs_.size(), "{}: the checkpoint has {} bodies, the case {}", resume->origin(), n,
                        specs_.size());
    }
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
        ibm::SurfaceLoadParams sp;
        sp.density = s.density;
        sp.moment_centre = p.moment_centre;
        if (s.kind == BodyKind::stl) {
          loads_.push_back(std::make_unique<ibm::SurfaceLoads<MemorySpace>>(grid, *surfaces_.back(), sp));
          meshes_.push_back(nullptr);
        } else {
          // A body cut by the domain (a cylinder through a periodic axis) has no closed
          // surface inside it: no surface loads or .vtp then, said once.
          try {
            meshes_.push_back(std::make_unique<body::TriangleSurface<MemorySpace>>(mesh_body(grid, forcings_.back())));
            loads_.push_back(std::make_unique<ibm::SurfaceLoads<MemorySpace>>(grid, *meshes_.back(), sp));
          } catch (const Error& e) {
            log::warning("body[{}] '{}': no surface loads or surface output ({})", i, s.name, e.what());
            meshes_.push_back(nullptr);
            loads_.push_back(nullptr);
          }
        }
        surface_of_.push_back(s.kind == BodyKind::stl ? surfaces_.back().get() : meshes_.back().get());  // may be null
      } catch (const std::exception& e) {
        throw Error(fmt::format("body[{}] '{}': {}", i, s.name, e.what()));
      }
    }
    // The outputs only once every body is built: a body that fails leaves the folder as it
    // was. No out_dir: a check of the bodies only (check_case_bodies), no outputs.
    if (out_dir.empty()) return;
    if (!specs_.empty()) std::filesystem::create_directories(out_dir);
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      const BodySpec& s = specs_[i];
      pvd_.push_back(std::make_unique<io::PvdCollection>(out_dir + "/body_" + s.name + ".pvd"));
      std::vector<std::string> names{"t", "fx", "fy", "fz", "mx", "my", "mz"};
      if (loads_[i]) names.insert(names.end(), {"fx_surface", "fy_surface", "fz_surface"});
      if (s.has_coefficients()) names.insert(names.end(), {"cx", "cy", "cz"});
      const std::string csv = out_dir + "/body_" + s.name + ".csv";
      if (!resume) {
        csv_.push_back(std::make_unique<io::CsvWriter>(csv, names));
        continue;
      }
      csv_.push_back(std::make_unique<io::CsvWriter>(csv, names, 10, resume->get<std::uint64_t>()));
      std::vector<io::PvdCollection::Entry> entries(resume->get<std::uint64_t>());
      for (auto& e : entries) {
        resume->get(e.time);
        resume->get(e.file);
      }
      pvd_.back()->assign(std::move(entries));
      forcings_.back().restore_state(*resume);
    }
    if (resume) resume->get(last_recorded_);
  }

  /// Writes each body's CSV length, .pvd entries and forcing state, then the last step
  /// recorded, in the order the resuming constructor reads them.
  void save_state(io::CheckpointWriter& out) const {
    out.put(static_cast<std::uint64_t>(forcings_.size()));
    for (std::size_t i = 0; i < forcings_.size(); ++i) {
      out.put(csv_[i]->bytes());
      const auto& entries = pvd_[i]->entries();
      out.put(static_cast<std::uint64_t>(entries.size()));
      for (const auto& e : entries) {
        out.put(e.time);
        out.put(e.file);
      }
      forcings_[i].save_state(out);
    }
    out.put(last_recorded_);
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

  /// A row of each body's loads after step `steps` (every `interval` steps, or when `last`);
  /// the surface integration runs for the rows only.
  template <class Exec>
  void record(const Exec& exec, const grid::StaggeredFields<double, MemorySpace>& f, double nu, long steps, int interval,
              bool last = false) {
    if (steps <= 0 || (steps % interval != 0 && !last) || steps == last_recorded_) return;
    last_recorded_ = steps;
    surface_loads_.resize(forcings_.size());
    for (std::size_t i = 0; i < forcings_.size(); ++i)
      if (loads_[i]) surface_loads_[i] = loads_[i]->evaluate(exec, f, forcings_[i], nu);
    for (std::size_t i = 0; i < forcings_.size(); ++i) {
      const ibm::BodyLoads& l = forcings_[i].loads();
      std::vector<double> row{l.time, l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z};
      if (loads_[i]) row.insert(row.end(), {surface_loads_[i].force.x, surface_loads_[i].force.y, surface_loads_[i].force.z});
      const BodySpec& s = specs_[i];
      if (s.has_coefficients()) {
        const double q = 0.5 * s.density * s.reference_velocity * s.reference_velocity * s.reference_area;
        row.insert(row.end(), {l.force.x / q, l.force.y / q, l.force.z / q});
      }
      csv_[i]->row(row);
    }
  }

  /// Each body's surface with its p and cp at a snapshot (vtk/body_<name>_<step>.vtp).
  template <class Exec>
  void write_surfaces(const Exec& exec, const grid_type& grid, const grid::StaggeredFields<double, MemorySpace>& f,
                      double nu, double t, long steps, const std::string& out_dir) {
    if (forcings_.empty()) return;
    const double p_ref = reference_pressure(grid, f);
    for (std::size_t i = 0; i < forcings_.size(); ++i) {
      if (!loads_[i]) continue;
      loads_[i]->evaluate(exec, f, forcings_[i], nu);
      const std::vector<double> p = loads_[i]->surface_pressure();
      const double q = 0.5 * specs_[i].reference_velocity * specs_[i].reference_velocity;
      std::vector<double> cp(p.size());
      for (std::size_t t_ = 0; t_ < p.size(); ++t_) cp[t_] = (p[t_] - p_ref) / q;
      const std::string path = fmt::format("{}/vtk/body_{}_{:06d}.vtp", out_dir, specs_[i].name, steps);
      body::write_surface_vtp(path, placed_surface(i), {{"p", p}, {"cp", cp}});
      pvd_[i]->add(t, path);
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
  // The body's own surface, meshed at the grid's finest width near it (its forcing box
  // taken back into the body frame gives the lattice box).
  static body::TriangleSurface<MemorySpace> mesh_body(const grid_type& grid, const forcing_type& forcing) {
    const auto& r = forcing.region();
    const int g = grid.ghosts();
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, h = 1e300;
    for (int corner = 0; corner < 8; ++corner) {
      const body::Vec3 x{grid.axis(0).node(corner & 1 ? r.hi[0] - g : r.lo[0] - g),
                         grid.axis(1).node(corner & 2 ? r.hi[1] - g : r.lo[1] - g),
                         grid.axis(2).node(corner & 4 ? r.hi[2] - g : r.lo[2] - g)};
      const body::Vec3 b = forcing.placed().to_body_frame(x);
      const double c[3] = {b.x, b.y, b.z};
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
    }
    double extent = 0.0;
    for (int d = 0; d < 3; ++d) {
      extent = std::max(extent, hi[d] - lo[d]);
      for (int i = r.lo[d] - g; i < r.hi[d] - g; ++i) h = std::min(h, grid.axis(d).width(i));
    }
    body::SurfaceMeshParams m;
    m.spacing = std::max(h, extent / 200.0);
    // An odd fraction of a step off the round numbers, so that no part's face lies on a
    // lattice plane (surface_mesher.hpp: touching parts would leave a crack inside).
    m.lo = {lo[0] - 0.3713 * m.spacing, lo[1] - 0.3713 * m.spacing, lo[2] - 0.3713 * m.spacing};
    m.hi = {hi[0], hi[1], hi[2]};
    return body::make_surface<CaseBody, MemorySpace>(forcing.placed().body, m, "the body's surface");
  }

  // The surface of body i at its current pose, for the .vtp (the vertices moved, the order
  // of the triangles kept).
  body::TriangleSurface<Kokkos::HostSpace> placed_surface(std::size_t i) const {
    const auto* s = surface_of_[i];
    const auto& tr = forcings_[i].placed();
    std::vector<body::Triangle> tris;
    tris.reserve(s->faces().size());
    for (const auto& f : s->faces())
      tris.push_back({tr.to_query_frame(s->vertices()[f[0]]), tr.to_query_frame(s->vertices()[f[1]]),
                      tr.to_query_frame(s->vertices()[f[2]])});
    return body::TriangleSurface<Kokkos::HostSpace>(tris, s->source());
  }

  // p at the centre of the x_lo face, half a cell in (host: one value).
  static double reference_pressure(const grid_type& grid, const grid::StaggeredFields<double, MemorySpace>& f) {
    const int g = grid.ghosts();
    const int j = g + grid.cells(1) / 2, k = g + grid.cells(2) / 2;
    auto one = Kokkos::subview(f.p, g, j, k);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), one);
    return h();
  }

  std::vector<BodySpec> specs_;
  std::vector<std::unique_ptr<body::TriangleSurface<MemorySpace>>> surfaces_;
  std::vector<forcing_type> forcings_;
  std::vector<std::unique_ptr<io::CsvWriter>> csv_;
  std::vector<std::unique_ptr<body::TriangleSurface<MemorySpace>>> meshes_;  // of the non-STL bodies
  std::vector<const body::TriangleSurface<MemorySpace>*> surface_of_;
  std::vector<std::unique_ptr<ibm::SurfaceLoads<MemorySpace>>> loads_;
  std::vector<ibm::BodyLoads> surface_loads_;
  std::vector<std::unique_ptr<io::PvdCollection>> pvd_;
  long last_recorded_ = 0;
};

/// \brief Builds every `[[body]]` of the case on the host, as the run will (the STL read and
/// checked, each forcing placed in the grid), and drops them: the run's body errors (an
/// unreadable or open STL, a body outside the domain or at its boundary) raised before the
/// driver writes anything. Needs Kokkos started.
inline void check_case_bodies(const FlowCase& k) {
  if (k.bodies.empty()) return;
  const auto grid = k.make_grid<Kokkos::HostSpace>();
  const CaseBodies<Kokkos::HostSpace> check(k, grid, "");
  (void)check;
}

} // namespace crosswind::coupling
