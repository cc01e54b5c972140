#pragma once
/// \file truck_gust_les.hpp
/// \brief The flow of the truck gust case's LES variants, built from its case (table [les],
/// body.*): the grid around the truck, the paper's boundary conditions and schemes, the
/// body (the simplified truck or the user's STL), and the `aero::Les` provider over them.
///
/// The paper's choices (its "Computational domain" and "Numerical methods"): Dirichlet
/// inflow — still air seen from the truck, plus the crosswind — on the inlet and both side
/// planes; free slip on the road and the top; a convective outlet behind the truck; the
/// third-order upwind scheme upstream of the truck (so the crosswind's step reaches it
/// without overshoots), central differences with 5 % upwinding elsewhere; Smagorinsky with
/// Van Driest damping. docs/theory.md, "The coupled LES", states the rest.
///
/// Grid frame: the origin at the CG, x forward along the truck at zero yaw, y to the left,
/// z up from the road; the relative air comes in through x_hi and leaves through x_lo.

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/aero/les.hpp>
#include <crosswind/aero/replay.hpp>
#include <crosswind/aero/strip_theory.hpp>
#include <crosswind/body/stl_reader.hpp>
#include <crosswind/body/surface_mesher.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/body/truck.hpp>
#include <crosswind/coupling/flow_case_body.hpp>
#include <crosswind/coupling/truck_gust_case.hpp>
#include <crosswind/flow/boundary/gust_inflow.hpp>
#include <crosswind/flow/convection/blended.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/convection/kawamura_kuwahara3.hpp>
#include <crosswind/flow/convection/upwind1.hpp>
#include <crosswind/flow/convection/zoned.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/smagorinsky.hpp>
#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/vehicle/tire/pac2002_file.hpp>
#include <crosswind/vehicle/tire/table.hpp>

namespace crosswind::coupling {

/// The paper's convection: third-order upwind in a box upstream, central + upwind share elsewhere.
using TruckGustConvection =
    flow::convection::Zoned<flow::convection::KawamuraKuwahara3,
                            flow::convection::Blended<flow::convection::Central2, flow::convection::Upwind1>>;
using TruckGustSgs = flow::sgs::Smagorinsky<flow::sgs::VanDriest>;
using TruckGustFlow = flow::LesSolver<TruckGustConvection, TruckGustSgs, flow::GustInflow>;
template <class Motion>
using TruckGustLes = aero::Les<TruckGustFlow, Motion, CaseBody>;

/// Where the body sits in the truck frame (body/truck.hpp: origin on the road under the nose).
struct TruckGustBodyFrame {
  body::Vec3 lo, hi;  ///< bounding box [m]
  body::Vec3 cg;      ///< the centre of gravity [m]
};

inline TruckGustBodyFrame truck_gust_body_frame(const TruckGustCase& k) {
  TruckGustBodyFrame f;
  f.lo = {-k.body.length, -0.5 * k.body.width, k.body.ground_clearance};
  f.hi = {0.0, 0.5 * k.body.width, k.body.height};
  f.cg = {-k.x_nose(), 0.0, k.vehicle.cg_height};
  return f;
}

/// The grid: fine cells (les.stretch_ratio times smaller than far away) over the body and
/// les.margin around it, smoothly coarser towards the boundaries (grid::Axis::clustered).
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
grid::RectilinearGrid<MemorySpace> truck_gust_grid(const TruckGustCase& k) {
  const LesSpec& l = k.les;
  const double nose = k.x_nose(), tail = k.x_tail(), m = l.margin, w = 0.5 * k.body.width;
  auto axis = [&](double lo, double hi, int n, double band_lo, double band_hi) {
    if (l.stretch_ratio == 1.0) return grid::Axis::uniform(lo, hi, n);
    return grid::Axis::clustered(lo, hi, n, band_lo, band_hi, l.stretch_ratio, l.transition);
  };
  return grid::RectilinearGrid<MemorySpace>(
      {axis(tail - l.downstream, nose + l.upstream, l.cells_x, tail - m, nose + m),
       axis(-l.half_width, l.half_width, l.cells_y, -w - m, w + m), axis(0.0, l.height, l.cells_z, 0.0, k.body.height + m)},
      flow::convection::KawamuraKuwahara3::stencil_half_width, {false, false, false});
}

/// The paper's boundary conditions in the grid frame.
inline flow::BoxBoundary truck_gust_boundary() {
  flow::BoxBoundary b;
  b.face(0, 0).kind = flow::FaceKind::outflow;    // behind the truck
  b.face(0, 1).kind = flow::FaceKind::dirichlet;  // ahead: the inlet
  b.face(1, 0).kind = flow::FaceKind::dirichlet;  // side planes: the relative air and the crosswind
  b.face(1, 1).kind = flow::FaceKind::dirichlet;
  b.face(2, 0).kind = flow::FaceKind::free_slip;  // the road (paper: free slip)
  b.face(2, 1).kind = flow::FaceKind::free_slip;
  return b;
}

/// The solver with the paper's schemes.
template <class MemorySpace>
TruckGustFlow truck_gust_flow(const TruckGustCase& k, const grid::RectilinearGrid<MemorySpace>& grid) {
  namespace cv = flow::convection;
  const LesSpec& l = k.les;
  cv::Box zone;
  zone.lo[0] = k.x_nose() + l.third_order_gap;
  zone.hi[0] = grid.axis(0).node(grid.cells(0)) + 1.0;
  zone.lo[1] = -l.half_width - 1.0;
  zone.hi[1] = l.half_width + 1.0;
  zone.lo[2] = -1.0;
  zone.hi[2] = l.height + 1.0;
  const TruckGustConvection scheme(zone, cv::KawamuraKuwahara3{},
                                   cv::Blended<cv::Central2, cv::Upwind1>(l.upwind_share));
  TruckGustSgs sgs;
  sgs.cs = l.cs;
  sgs.damping.params.nu = l.nu;
  sgs.damping.params.a_plus = l.a_plus;
  flow::LesParams p;
  p.nu = l.nu;
  p.poisson.relative_tolerance = l.poisson_tolerance;
  return TruckGustFlow(grid, truck_gust_boundary(), p, scheme, sgs);
}

/// \brief The body of the flow and its surface: the simplified truck from body.*, or the
/// user's STL (body.stl) moved so its nose is at x = 0 and its middle at y = 0. Owns the
/// STL's TriangleSurface, which the CaseBody's distance function points into.
class TruckGustBody {
public:
  template <class MemorySpace>
  TruckGustBody(const TruckGustCase& k, const grid::RectilinearGrid<MemorySpace>& grid) {
    if (!k.body.stl.empty()) {
      std::vector<body::Triangle> t = body::read_stl_triangles(k.body.stl);
      const auto [lo, hi] = body::bounding_box(t);
      const body::Vec3 shift{-hi.x, -0.5 * (lo.y + hi.y), 0.0};
      for (auto& tri : t) tri = {tri.a + shift, tri.b + shift, tri.c + shift};
      surface_ = std::make_shared<body::TriangleSurface<>>(t, k.body.stl);
      body_.kind = BodyKind::stl;
      body_.surface = surface_->distance_function();
    } else {
      body::TruckGeometry g;
      g.length = k.body.length;
      g.width = k.body.width;
      g.height = k.body.height;
      g.ground_clearance = k.body.ground_clearance;
      g.front_axle = k.body.front_overhang;
      g.middle_axle = k.x_nose() + k.vehicle.l_middle;
      g.rear_axle = k.x_nose() + k.vehicle.l_rear;
      g.front_track = k.vehicle.track_front;
      g.rear_track = k.vehicle.track_middle;
      body_.kind = BodyKind::truck;
      body_.truck = body::Truck(g);
      // Its surface for the Cp output, meshed at the finest cell width (an odd offset of
      // the lattice keeps its nodes off the truck's flat faces).
      const double h = std::min({grid.axis(0).min_width(), grid.axis(1).min_width(), grid.axis(2).min_width()});
      const TruckGustBodyFrame f = truck_gust_body_frame(k);
      body::SurfaceMeshParams mp;
      mp.spacing = h;
      mp.lo = {f.lo.x - 2.0137 * h, f.lo.y - 2.0137 * h, f.lo.z - 2.0137 * h};
      mp.hi = {f.hi.x + 2.0 * h, f.hi.y + 2.0 * h, f.hi.z + 2.0 * h};
      surface_ = std::make_shared<body::TriangleSurface<>>(body::make_surface(body_.truck, mp, "truck"));
    }
  }

  const CaseBody& body() const { return body_; }
  /// The body's surface in its own frame (for the surface loads and the Cp output).
  const body::TriangleSurface<>& surface() const { return *surface_; }

private:
  CaseBody body_{};
  std::shared_ptr<body::TriangleSurface<>> surface_;
};

/// The coupling parameters of the case; the forcing region covers the body turned by up
/// to ±les.max_yaw_deg about the CG; the gust is averaged over two of the longest cells
/// along x (flow/boundary/gust_inflow.hpp says why).
template <class MemorySpace>
aero::LesCouplingParams truck_gust_coupling(const TruckGustCase& k, const grid::RectilinearGrid<MemorySpace>& grid) {
  aero::LesCouplingParams p;
  p.density = k.aero.rho;
  p.dt = k.les.dt;
  p.cfl_limit = k.les.cfl_limit;
  p.spinup = k.les.spinup;
  p.load_filter = k.les.load_filter;
  const TruckGustBodyFrame f = truck_gust_body_frame(k);
  p.centre_of_gravity = f.cg;
  const double max_yaw = k.les.max_yaw_deg * math::pi / 180.0;
  body::Vec3 lo{1e300, 1e300, f.lo.z}, hi{-1e300, -1e300, f.hi.z};
  for (int a = 0; a <= 32; ++a) {
    const double yaw = max_yaw * (a / 16.0 - 1.0), c = std::cos(yaw), s = std::sin(yaw);
    for (int corner = 0; corner < 4; ++corner) {
      const double x = (corner & 1 ? f.hi.x : f.lo.x) - f.cg.x, y = (corner & 2 ? f.hi.y : f.lo.y) - f.cg.y;
      const double X = c * x - s * y, Y = s * x + c * y;
      lo = {std::min(lo.x, X), std::min(lo.y, Y), lo.z};
      hi = {std::max(hi.x, X), std::max(hi.y, Y), hi.z};
    }
  }
  p.region_lo = lo;
  p.region_hi = hi;
  p.gust_smoothing = 2.0 * grid.axis(0).max_width();
  p.dt_key = "les.dt";
  return p;
}

/// \brief The checks of a truck_gust run that need the LES grid or depend on the variants
/// asked for, made before anything is written (a failed check leaves the output folder as
/// it was). Errors name the key, its value and the allowed range.
///  - the files the variants read (tire.pac2002_file, tire.table_file, aero.strip.distribution
///    for strip, aero.replay_file for replay, which must be given) read and checked;
///  - the LES variants (and a held replay): run.output_interval is a whole number of les.dt;
///  - the LES variants: the grid builds; the CFL number of les.dt estimated before the run,
///    dt (U/Δx + Vcw/Δy + 2ν Σ 1/Δ²) on the finest cells with U = initial.U along the truck
///    and Vcw = gust.peak_speed across it (what the flow carries far from the body; the
///    run's guard, les.cfl_limit, sees the body's accelerations on top), is within
///    les.cfl_limit;
///  - the LES variants: the gust is one the domain can carry. The inflow averages the band
///    over two of the longest cells along x (gust_smoothing), so the band must be wider than
///    its two ramps plus that length, or its plateau never reaches gust.peak_speed in the
///    flow; and its smoothed upstream edge must lie beyond the inlet at t = 0, so the flow
///    spins up in still air and the gust comes in through the inlet as the truck drives on.
inline void check_truck_gust_run(const TruckGustCase& k, const std::vector<std::string>& variants) {
  const auto has = [&](const char* v) { return std::find(variants.begin(), variants.end(), v) != variants.end(); };
  const bool les = has("coupled") || has("one-way");
  // The files the variants read, read now: a malformed one is bad input, not a failed variant.
  const auto read = [](const char* key, const auto& reader) {
    try {
      reader();
    } catch (const Error& e) {
      throw Error(fmt::format("{}: {}", key, e.what()));
    }
  };
  if (k.tire_model == "magic_formula" && !k.pac2002_file.empty())
    read("tire.pac2002_file", [&] { (void)vehicle::tire::load_pac2002(k.pac2002_file); });
  if (k.tire_model == "table" && !k.table_file.empty())
    read("tire.table_file", [&] { (void)vehicle::tire::Table::from_csv(k.table_file); });
  if (has("strip") && !k.strip.distribution_file.empty())
    read("aero.strip.distribution",
         [&] { (void)aero::LoadDistributionTable::read(k.strip.distribution_file, k.x_nose() - k.x_tail()); });
  if (has("replay")) {
    if (k.replay_file.empty()) throw Error("variant 'replay' needs aero.replay_file (a CSV with t,Fw,Mw)");
    detail::require_readable("aero.replay_file", k.replay_file);
    read("aero.replay_file", [&] { (void)aero::Replay(k.replay_file); });
  }
  if (les || (has("replay") && k.replay_mode == "held")) {
    const double n = k.run.output_interval / k.les.dt;
    if (!(std::abs(n - std::round(n)) < 1e-6 && n >= 1.0))
      throw Error(fmt::format("run.output_interval ({} s) must be a whole multiple of les.dt ({} s), the coupling step "
                              "of the LES variants", k.run.output_interval, k.les.dt));
  }
  if (!les) return;
  std::optional<grid::RectilinearGrid<Kokkos::HostSpace>> g;
  try {
    g.emplace(truck_gust_grid<Kokkos::HostSpace>(k));
  } catch (const Error& e) {
    throw Error(fmt::format("the LES grid of [les] cannot be built: {}", e.what()));
  }
  const double hx = g->axis(0).min_width(), hy = g->axis(1).min_width(), hz = g->axis(2).min_width();
  const LesSpec& l = k.les;
  const double U = k.initial.U, V = k.gust.peak_speed;
  const double rate = U / hx + V / hy + 2.0 * l.nu * (1.0 / (hx * hx) + 1.0 / (hy * hy) + 1.0 / (hz * hz));
  if (l.dt * rate > l.cfl_limit)
    throw Error(fmt::format("les.dt = {} s is above the stability limit: with initial.U = {} m/s along and "
                            "gust.peak_speed = {} m/s across the finest cells ({:.3g} x {:.3g} m) its CFL number is "
                            "{:.3g}, above les.cfl_limit = {}; les.dt must be at most {:.3g} s",
                            l.dt, U, V, hx, hy, l.dt * rate, l.cfl_limit, l.cfl_limit / rate));
  const double smoothing = 2.0 * g->axis(0).max_width();
  const wind::CrosswindBandParams& b = k.gust;
  if (b.width < b.rise_length + smoothing)
    throw Error(fmt::format("gust.width = {} m is narrower than the LES grid carries: the inflow averages the band over "
                            "{:.3g} m (two of the longest cells along x), so with gust.rise_length = {} m the width must "
                            "be at least {:.3g} m (or refine the grid: les.cells_x, les.stretch_ratio)",
                            b.width, smoothing, b.rise_length, b.rise_length + smoothing));
  const double inlet = k.initial.X + g->axis(0).node(g->cells(0));
  const double edge = b.x_start - 0.5 * b.rise_length - 0.5 * smoothing;
  if (edge < inlet)
    throw Error(fmt::format("gust.x_start = {} m: the gust is already inside the LES domain at t = 0 (its inlet is at "
                            "X = {:.3g} m, les.upstream ahead of the nose); the flow spins up in still air, so "
                            "gust.x_start must be at least {:.3g} m",
                            b.x_start, inlet, inlet + 0.5 * b.rise_length + 0.5 * smoothing));
}

} // namespace crosswind::coupling
