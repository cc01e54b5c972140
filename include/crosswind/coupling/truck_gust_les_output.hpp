#pragma once
/// \file truck_gust_les_output.hpp
/// \brief What an LES variant of the truck gust case writes beside the vehicle's CSV:
///   - `<variant>_flow.csv`, a row per flow step: t (the start of the coupling step whose
///     held loads the row gives, as aero::Replay in its `held` mode reads them), the six
///     load components of the momentum balance in grid axes (N, N m about the CG), Fw_raw and
///     Mw_raw from them, Fw and Mw after the low-pass filter (what the vehicle gets),
///     the CFL number, the pressure solver's iterations and the largest divergence, at 17
///     significant digits (a replay reproduces the run bit for bit);
///   - `<variant>_surface.csv`, a row per output interval: Fw and Mw from the surface
///     pressure and shear (ibm/surface_loads.hpp), beside the momentum balance's;
///   - at each time of les.snapshots: `vtk/<variant>_<step>.vtr` (u, p, ν_t) and
///     `vtk/<variant>_surface_<step>.vtp` (surface p and Cp) with a `.pvd` each, and
///     `slices/<variant>_t<time>.csv`: the horizontal slice at les.slice_height of the body's
///     height, cell centres x, y with Cp, u, v and the body's signed distance phi (its zero
///     contour is the outline), which scripts/plot_truck_gust.py turns into the paper's Fig 8.
/// Cp = (p − p_ref) / (½ U_0²), U_0 the initial running speed and p_ref the pressure of the
/// inlet's middle cell.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/body/vtp_writer.hpp>
#include <crosswind/core/log.hpp>
#include <crosswind/coupling/truck_gust_les.hpp>
#include <crosswind/grid/point_interpolation.hpp>
#include <crosswind/ibm/surface_loads.hpp>
#include <crosswind/io/checkpoint.hpp>
#include <crosswind/io/csv.hpp>
#include <crosswind/io/pvd_collection.hpp>
#include <crosswind/io/vtk_rectilinear_writer.hpp>

namespace crosswind::coupling {

template <class Les>
class TruckGustLesOutput {
public:
  using memory_space = typename Les::memory_space;

  /// Where the output stood at a checkpoint: the CSV files' lengths, the snapshots done.
  struct State {
    std::uint64_t flow_bytes = 0, surface_bytes = 0;
    std::uint64_t next_snapshot = 0;
    std::vector<io::PvdCollection::Entry> pvd, surface_pvd;
    void save(io::CheckpointWriter& out) const {
      out.put(flow_bytes);
      out.put(surface_bytes);
      out.put(next_snapshot);
      for (const auto* list : {&pvd, &surface_pvd}) {
        out.put(static_cast<std::uint64_t>(list->size()));
        for (const auto& e : *list) {
          out.put(e.time);
          out.put(e.file);
        }
      }
    }
    void load(io::CheckpointReader& in) {
      in.get(flow_bytes);
      in.get(surface_bytes);
      in.get(next_snapshot);
      for (auto* list : {&pvd, &surface_pvd}) {
        list->resize(in.get<std::uint64_t>());
        for (auto& e : *list) {
          in.get(e.time);
          in.get(e.file);
        }
      }
    }
  };

  /// \param resume where a checkpoint left the output (null: a new run): the CSV files are
  ///               cut back to their lengths then, and the .pvd files to their snapshots
  TruckGustLesOutput(const TruckGustCase& k, const Les& les, const TruckGustBody& body, const std::string& out_dir,
                     const std::string& variant, const State* resume = nullptr)
      : out_(out_dir),
        variant_(variant),
        snapshots_(k.les.snapshots),
        slice_z_(k.les.slice_height * k.body.height),
        q_(0.5 * k.initial.U * k.initial.U),
        surface_(body.surface()),
        loads_(les.flow().grid(), body.surface(), surface_params(k)),
        flow_csv_(open_csv(out_dir + "/" + variant + "_flow.csv",
                           {"t", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "Fw_raw", "Mw_raw", "Fw", "Mw", "cfl",
                            "poisson_iterations", "max_divergence"},
                           17, resume ? resume->flow_bytes : 0)),
        surface_csv_(open_csv(out_dir + "/" + variant + "_surface.csv", {"t", "Fw", "Mw", "Fw_surface", "Mw_surface"}, 10,
                              resume ? resume->surface_bytes : 0)),
        pvd_(out_dir + "/" + variant + ".pvd"),
        surface_pvd_(out_dir + "/" + variant + "_surface.pvd") {
    if (resume) {
      next_ = static_cast<std::size_t>(resume->next_snapshot);
      pvd_.assign(resume->pvd);
      surface_pvd_.assign(resume->surface_pvd);
    }
    if (!snapshots_.empty()) {
      std::filesystem::create_directories(out_ + "/vtk");
      std::filesystem::create_directories(out_ + "/slices");
    }
  }

  /// After each flow step: the held loads of the coupling step that starts at t.
  void record_step(double t, const Les& les) {
    const ibm::BodyLoads& l = les.body_loads();
    const flow::StepStatus& s = les.last_status();
    const BodyKinematics none{};
    const AeroLoads a = les.evaluate(none);
    flow_csv_->row({t, l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z, les.raw_side_force(),
                   les.raw_yaw_moment(), a.Fw, a.Mw, les.cfl(),
                   static_cast<double>(s.poisson.iterations), s.max_divergence});
  }

  /// At each output time t of the vehicle: the surface loads, and the snapshots that are due.
  void at_output(double t, const Les& les) {
    const typename memory_space::execution_space exec;
    const ibm::BodyLoads s = loads_.evaluate(exec, les.flow().fields(), les.forcing(), les.flow().params().nu);
    const double yaw = les.forcing().motion().placement.yaw;
    const BodyKinematics none{};
    const AeroLoads a = les.evaluate(none);
    surface_csv_->row({t, a.Fw, a.Mw, -s.force.x * std::sin(yaw) + s.force.y * std::cos(yaw), s.moment.z});
    if (next_ < snapshots_.size() && t >= snapshots_[next_] - 1e-9) {
      write_snapshot(t, les);
      while (next_ < snapshots_.size() && t >= snapshots_[next_] - 1e-9) ++next_;
    }
  }

  /// After a failed flow step: the fields as they are, `vtk/<variant>_failed_<step>.vtr`
  /// (not in the .pvd, which lists the run's good snapshots); returns its path. A write
  /// that fails too is reported and swallowed, so the flow's own error is the one that ends
  /// the run.
  std::string write_failure_snapshot(const Les& les) noexcept {
    const std::string vtr = fmt::format("{}/vtk/{}_failed_{:06d}.vtr", out_, variant_, les.flow().steps());
    try {
      std::filesystem::create_directories(out_ + "/vtk");
      io::write_flow_vtr(vtr, les.flow().grid(), les.flow().fields(), {}, io::VtkPrecision::float32);
      return vtr;
    } catch (const std::exception& e) {
      log::error("{}: the diagnostic snapshot could not be written: {}", vtr, e.what());
      return {};
    }
  }

  State state() const {
    return State{flow_csv_->bytes(), surface_csv_->bytes(), next_, pvd_.entries(), surface_pvd_.entries()};
  }

private:
  static std::unique_ptr<io::CsvWriter> open_csv(const std::string& path, const std::vector<std::string>& names, int digits,
                                                 std::uint64_t resume_at) {
    if (resume_at > 0) return std::make_unique<io::CsvWriter>(path, names, digits, resume_at);
    return std::make_unique<io::CsvWriter>(path, names, digits);
  }

  static ibm::SurfaceLoadParams surface_params(const TruckGustCase& k) {
    ibm::SurfaceLoadParams p;
    p.density = k.aero.rho;
    p.moment_centre = truck_gust_body_frame(k).cg;
    return p;
  }

  void write_snapshot(double t, const Les& les) {
    const auto& flow = les.flow();
    const auto& grid = flow.grid();
    const long step = flow.steps();
    const std::string vtr = fmt::format("{}/vtk/{}_{:06d}.vtr", out_, variant_, step);
    io::write_flow_vtr(vtr, grid, flow.fields(), {}, io::VtkPrecision::float32);
    pvd_.add(t, vtr);

    // Surface p and Cp on the placed surface.
    const auto& f = flow.fields();
    auto p_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.p);
    const int g = grid.ghosts();
    const double p_ref = p_host(g + grid.cells(0) - 1, g + grid.cells(1) / 2, g + grid.cells(2) / 2);
    const std::vector<double> ps = loads_.surface_pressure();
    std::vector<double> cp(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) cp[i] = (ps[i] - p_ref) / q_;
    const auto& placed = les.forcing().placed();
    std::vector<body::Triangle> tris;
    tris.reserve(surface_.faces().size());
    for (const auto& face : surface_.faces())
      tris.push_back({placed.to_query_frame(surface_.vertices()[face[0]]), placed.to_query_frame(surface_.vertices()[face[1]]),
                      placed.to_query_frame(surface_.vertices()[face[2]])});
    const std::string vtp = fmt::format("{}/vtk/{}_surface_{:06d}.vtp", out_, variant_, step);
    body::write_surface_vtp(vtp, body::TriangleSurface<Kokkos::HostSpace>(tris, surface_.source()), {{"p", ps}, {"cp", cp}});
    surface_pvd_.add(t, vtp);

    write_slice(t, les, p_host, p_ref);
  }

  template <class HostP>
  void write_slice(double t, const Les& les, const HostP& p, double p_ref) {
    const auto& flow = les.flow();
    const auto& grid = flow.grid();
    const auto& f = flow.fields();
    auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.u);
    auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.v);
    const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
    // The two cell layers around slice_z and the weight between them.
    int k = 0;
    while (k + 1 < nz - 1 && grid.axis(2).centre(k + 1) <= slice_z_) ++k;
    const double z0 = grid.axis(2).centre(k), z1 = grid.axis(2).centre(k + 1);
    const double a = std::min(1.0, std::max(0.0, (slice_z_ - z0) / (z1 - z0)));
    const auto& placed = les.forcing().placed();
    const std::string path = fmt::format("{}/slices/{}_t{:.2f}.csv", out_, variant_, t);
    io::CsvWriter csv(path, {"x", "y", "cp", "u", "v", "phi"});
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        auto lerp = [&](const auto& q, int di, int dj) {
          const int I = g + i, J = g + j, K = g + k;
          const double c0 = 0.5 * (q(I, J, K) + q(I + di, J + dj, K)), c1 = 0.5 * (q(I, J, K + 1) + q(I + di, J + dj, K + 1));
          return (1.0 - a) * c0 + a * c1;
        };
        const double pc = (1.0 - a) * p(g + i, g + j, g + k) + a * p(g + i, g + j, g + k + 1);
        const double x = grid.axis(0).centre(i), y = grid.axis(1).centre(j);
        // The distance is evaluated here on the host; a body whose data live on a GPU reads as far away.
        double phi = 1e3;
        if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, memory_space>::accessible)
          phi = placed.distance(x, y, slice_z_);
        csv.row({x, y, (pc - p_ref) / q_, lerp(u, 1, 0), lerp(v, 0, 1), phi});
      }
  }

  std::string out_, variant_;
  std::vector<double> snapshots_;
  std::size_t next_ = 0;
  double slice_z_, q_;
  const body::TriangleSurface<>& surface_;
  ibm::SurfaceLoads<memory_space> loads_;
  std::unique_ptr<io::CsvWriter> flow_csv_, surface_csv_;
  io::PvdCollection pvd_, surface_pvd_;
};

} // namespace crosswind::coupling
