// yaw_sweep: the steady yaw sweep of the paper's eqs 13-14 by LES. The truck stands fixed in
// the grid, turned by the aerodynamic yaw angle beta, in a uniform stream of the relative
// speed V_R along the grid's -x; each angle is spun up, then the momentum-balance loads are
// averaged over a window and made into Cs, Cym; the time-averaged surface pressure gives the
// side-force distribution along the truck. Outputs, in --out (default out/yaw_sweep):
//   sweep.csv               beta_deg, Cs, Cym, their standard deviations over the window, samples,
//                           Cs from the surface pressure, centres of pressure
//   coefficients.toml       aero.cs, aero.cym (least-squares odd polynomials), the moment reading
//                           they were made under, and aero.strip.distribution: a case-file
//                           fragment truck_gust reads (quasi-steady and strip variants)
//   strip_distribution.csv  beta_deg, s, f: the side-force density along the body, the table
//                           of aero/strip_theory.hpp
//   case.toml               the whole configuration
// scripts/plot_yaw_sweep.py draws them against the paper's polynomials (Fig 6).
//
// Frames and signs. Grid as the truck gust case's (coupling/truck_gust_les.hpp): origin at
// the CG, x forward at zero yaw, y left, z up. The air comes in through x_hi at (-V_R, 0, 0).
// The body is yawed by +beta (nose turned towards +y): in its axes the air then moves at
// (-V_R cos beta, +V_R sin beta), which aero/relative_wind.hpp calls the yaw angle +beta (air
// moving towards the body's +y). Body-axis side force Fw = -Fx sin beta + Fy cos beta, yaw
// moment Mw = Mz about the CG, as aero/les.hpp reduces them; then, with q = rho V_R^2 / 2 and
// the case's S, L, sigma = aero.moment_sign and x_ref (aero.moment_reference), inverting
// aero/quasi_steady.hpp's Fw = q S Cs, Mw = sigma q S L Cym + x_ref Fw:
//   Cs = Fw / (q S),   Cym = (Mw - x_ref Fw) / (sigma q S L).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/aero/odd_polynomial.hpp>
#include <crosswind/aero/yaw_sweep.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/log.hpp>
#include <crosswind/coupling/truck_gust_case.hpp>
#include <crosswind/coupling/truck_gust_les.hpp>
#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/ibm/surface_loads.hpp>
#include <crosswind/io/case_config.hpp>
#include <crosswind/io/csv.hpp>

#include "../common/driver_options.hpp"

namespace cw = crosswind;
using cw::coupling::TruckGustCase;

namespace {

const char* usage =
    "usage: yaw_sweep [CASE.toml] [--set key=value]... [--preset default|smoke] [--out DIR] [--print-case] [--quiet]\n"
    "  the truck gust case's keys ([les] grid and step, [body], [aero] reference values) plus [sweep]:\n"
    "  sweep.beta_deg, sweep.speed, sweep.initial_spinup, sweep.turn_rate, sweep.spinup, sweep.average, sweep.fit_degree,\n"
    "  sweep.slices, sweep.surface_interval (yaw_sweep --print-case lists them with their defaults)\n";

// --- the [sweep] keys ------------------------------------------------------------------

struct SweepSpec {
  std::vector<double> beta_deg{0, 5, 10, 15, 20, 25, 30, 35, 40, 45};
  double speed = 0.0;
  double initial_spinup = 0.4;
  double turn_rate = 100.0;
  double spinup = 0.2;
  double average = 0.3;
  int fit_degree = 5;
  int slices = 24;
  int surface_interval = 10;
};

// The [sweep] table of the embedded default, appended to the truck gust case's.
std::string sweep_default_toml() {
  const SweepSpec d{};
  std::string angles = "[";
  for (std::size_t i = 0; i < d.beta_deg.size(); ++i) angles += (i ? ", " : "") + cw::coupling::detail::real(d.beta_deg[i]);
  angles += "]";
  return fmt::format(
      "\n[sweep]\n"
      "beta_deg = {}  # aerodynamic yaw angles [deg], increasing, in [0, 90); each is spun up from the previous\n"
      "speed = {}  # relative speed V_R [m/s]; 0: that of the case, sqrt(initial.U^2 + gust.peak_speed^2)\n"
      "initial_spinup = {}  # flow time from the uniform start before the first angle's own spin-up [s]\n"
      "turn_rate = {}  # the body turns from one angle to the next at this rate [deg/s]\n"
      "spinup = {}  # flow time at each angle, after the turn, before the averaging [s]\n"
      "average = {}  # averaging window of the loads and the surface pressure per angle [s]\n"
      "fit_degree = {}  # odd degree of the fitted Cs, Cym polynomials (paper: 5)\n"
      "slices = {}  # slices along the body of the side-force distribution\n"
      "surface_interval = {}  # flow steps between surface-pressure samples in the window\n",
      angles, cw::coupling::detail::real(d.speed), cw::coupling::detail::real(d.initial_spinup),
      cw::coupling::detail::real(d.turn_rate), cw::coupling::detail::real(d.spinup), cw::coupling::detail::real(d.average), d.fit_degree, d.slices,
      d.surface_interval);
}

SweepSpec read_sweep(const cw::io::CaseConfig& c, const TruckGustCase& k) {
  SweepSpec s;
  s.beta_deg = c.numbers("sweep.beta_deg");
  s.speed = c.number("sweep.speed");
  s.initial_spinup = c.number("sweep.initial_spinup");
  s.spinup = c.number("sweep.spinup");
  s.turn_rate = c.number("sweep.turn_rate");
  s.average = c.number("sweep.average");
  s.fit_degree = c.integer("sweep.fit_degree");
  s.slices = c.integer("sweep.slices");
  s.surface_interval = c.integer("sweep.surface_interval");
  CROSSWIND_REQUIRE(!s.beta_deg.empty(), "sweep.beta_deg must list at least one angle");
  for (std::size_t i = 0; i < s.beta_deg.size(); ++i)
    CROSSWIND_REQUIRE(s.beta_deg[i] >= 0.0 && s.beta_deg[i] < 90.0 && (i == 0 || s.beta_deg[i] > s.beta_deg[i - 1]),
                      "sweep.beta_deg must be increasing and in [0, 90) degrees, entry {} is {}", i + 1, s.beta_deg[i]);
  CROSSWIND_REQUIRE(s.speed >= 0.0 && std::isfinite(s.speed), "sweep.speed must be >= 0 (0: the case's), got {} m/s",
                    s.speed);
  if (s.speed == 0.0) s.speed = std::hypot(k.initial.U, k.gust.peak_speed);
  CROSSWIND_REQUIRE(s.initial_spinup >= 0.0, "sweep.initial_spinup must be >= 0, got {} s", s.initial_spinup);
  CROSSWIND_REQUIRE(s.turn_rate > 0.0 && std::isfinite(s.turn_rate), "sweep.turn_rate must be positive, got {} deg/s",
                    s.turn_rate);
  CROSSWIND_REQUIRE(s.spinup >= 0.0, "sweep.spinup must be >= 0, got {} s", s.spinup);
  CROSSWIND_REQUIRE(s.average >= k.les.dt, "sweep.average must be at least one step (les.dt = {} s), got {} s",
                    k.les.dt, s.average);
  CROSSWIND_REQUIRE(s.fit_degree >= 1 && s.fit_degree % 2 == 1 && s.fit_degree <= 15,
                    "sweep.fit_degree must be odd, in [1, 15], got {}", s.fit_degree);
  int nonzero = 0;
  for (double b : s.beta_deg) nonzero += b > 0.0;
  CROSSWIND_REQUIRE(nonzero >= (s.fit_degree + 1) / 2,
                    "sweep.fit_degree = {} needs at least {} non-zero angles in sweep.beta_deg, it has {}", s.fit_degree,
                    (s.fit_degree + 1) / 2, nonzero);
  CROSSWIND_REQUIRE(s.slices >= 2, "sweep.slices must be >= 2, got {}", s.slices);
  CROSSWIND_REQUIRE(s.surface_interval >= 1, "sweep.surface_interval must be >= 1, got {}", s.surface_interval);
  return s;
}

// Presets change the resolution and the windows, never the physics. The default runs on the
// 96 x 48 x 32 grid (51 cells along the truck), finer than truck_gust's default of 44 800
// cells: a calibration is run once and read many times. Its step is 2 ms with the pressure
// solved to 1e-8, the set-up of the sweep in docs/validation.md; in the uniform stream of V_R
// the local CFL number stays below 0.8 up to 45 deg.
std::string preset_toml(const std::string& name) {
  if (name == "default")
    return "[les]\ncells_x = 96\ncells_y = 48\ncells_z = 32\nstretch_ratio = 8.0\ndt = 0.002\n"
           "poisson_tolerance = 1e-8\n";
  if (name == "smoke")
    return "[les]\ncells_x = 32\ncells_y = 16\ncells_z = 16\nstretch_ratio = 4.0\ndt = 0.004\n"
           "[sweep]\nbeta_deg = [0.0, 15.0, 30.0]\ninitial_spinup = 0.4\nspinup = 0.2\naverage = 0.4\nfit_degree = 3\n"
           "slices = 12\nsurface_interval = 5\n";
  throw cw::examples::unknown_choice("preset", name, {"default", "smoke"});
}

using Options = cw::examples::DriverOptions;

Options parse(int argc, char** argv) {
  Options defaults;
  defaults.out = "out/yaw_sweep";
  defaults.preset = "default";
  return cw::examples::parse_driver_options(argc, argv, usage, defaults);
}

// --- the flow around the yawed truck ----------------------------------------------------

constexpr double deg = cw::math::pi / 180.0;

// The bounding box, in the grid, of the body turned by each yaw about the CG (z unchanged).
struct Box2 {
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
};
Box2 yawed_extent(const TruckGustCase& k, const std::vector<double>& yaw_deg) {
  const cw::coupling::TruckGustBodyFrame f = cw::coupling::truck_gust_body_frame(k);
  Box2 b;
  for (double yd : yaw_deg) {
    const double c = std::cos(yd * deg), s = std::sin(yd * deg);
    for (int corner = 0; corner < 4; ++corner) {
      const double x = (corner & 1 ? f.hi.x : f.lo.x) - f.cg.x, y = (corner & 2 ? f.hi.y : f.lo.y) - f.cg.y;
      const double X = c * x - s * y, Y = s * x + c * y;
      b.xlo = std::min(b.xlo, X), b.xhi = std::max(b.xhi, X), b.ylo = std::min(b.ylo, Y), b.yhi = std::max(b.yhi, Y);
    }
  }
  return b;
}

// Every angle of the sweep, and those between (the box of a turned rectangle is not monotone
// in the angle only at the corners' extremes, so a fine sampling covers it).
std::vector<double> covering_angles(const std::vector<double>& beta) {
  std::vector<double> a;
  for (double b = 0.0; b < beta.back(); b += 1.0) a.push_back(b);
  a.push_back(beta.back());
  return a;
}

// The truck gust case's grid (coupling/truck_gust_les.hpp) with its fine band over the body
// turned by every angle of the sweep, so all angles are computed on one grid.
template <class MemorySpace>
cw::grid::RectilinearGrid<MemorySpace> sweep_grid(const TruckGustCase& k, const Box2& b) {
  const cw::coupling::LesSpec& l = k.les;
  const double m = l.margin;
  auto axis = [&](double lo, double hi, int n, double band_lo, double band_hi) {
    if (l.stretch_ratio == 1.0) return cw::grid::Axis::uniform(lo, hi, n);
    return cw::grid::Axis::clustered(lo, hi, n, band_lo, band_hi, l.stretch_ratio, l.transition);
  };
  const double half_band = std::max(-b.ylo, b.yhi) + m;  // symmetric: beta = 0 stays mirror-symmetric
  CROSSWIND_REQUIRE(half_band < l.half_width,
                    "les.half_width ({} m) must exceed the turned body's half-width plus les.margin ({} m)", l.half_width,
                    half_band);
  return cw::grid::RectilinearGrid<MemorySpace>(
      {axis(k.x_tail() - l.downstream, k.x_nose() + l.upstream, l.cells_x, b.xlo - m, b.xhi + m),
       axis(-l.half_width, l.half_width, l.cells_y, -half_band, half_band),
       axis(0.0, l.height, l.cells_z, 0.0, k.body.height + m)},
      cw::flow::convection::KawamuraKuwahara3::stencil_half_width, {false, false, false});
}

// The body at yaw beta about the CG (at the grid origin), turning at the rate r [rad/s].
cw::ibm::RigidMotion pose(const cw::body::Vec3& cg, double beta, double r = 0.0) {
  const double c = std::cos(beta), s = std::sin(beta);
  cw::ibm::RigidMotion m;
  m.placement.translation = {-(c * cg.x - s * cg.y), -(s * cg.x + c * cg.y), 0.0};
  m.placement.yaw = beta;
  const cw::body::Vec3 t = m.placement.translation;
  m.velocity = {-r * t.y, r * t.x, 0.0};
  m.angular_velocity = {0.0, 0.0, r};
  return m;
}

// Running mean and variance (Welford).
struct Stats {
  long n = 0;
  double mean = 0.0, m2 = 0.0;
  void add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (x - mean);
  }
  double stddev() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : 0.0; }
};

struct AngleResult {
  double beta_deg = 0.0;
  Stats cs, cym;
  double cs_surface = 0.0;          // from the averaged surface pressure (pressure only)
  double x_cp = 0.0, x_cp_surface = 0.0;  // centre of pressure, body x from the CG [m]
  std::vector<double> slice_force;  // averaged lateral pressure force per slice [N], nose first
  int surface_samples = 0;
};

std::string toml_array(const cw::aero::OddPolynomial& p) {
  std::string s = "[";
  for (int j = 1; j <= p.degree(); j += 2) s += fmt::format("{}{:.10g}", j == 1 ? "" : ", ", p.coefficient(j));
  return s + "]";
}

} // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  try {
    const auto wall_start = std::chrono::steady_clock::now();
    const Options o = parse(argc, argv);
    cw::io::CaseConfig config(cw::coupling::default_truck_gust_toml() + sweep_default_toml());
    const std::string preset = preset_toml(o.preset);
    if (!preset.empty()) config.merge_text(preset, "preset " + o.preset);
    if (!o.case_file.empty()) config.merge_file(o.case_file);
    for (const auto& s : o.sets) config.set(s);
    const TruckGustCase k = cw::coupling::read_truck_gust_case(config);
    const SweepSpec sw = read_sweep(config, k);
    if (o.print_case) {
      fmt::print("{}\n", config.dump());
      return 0;
    }

    using Flow = cw::coupling::TruckGustFlow;
    using Mem = Flow::memory_space;
    using Exec = Mem::execution_space;
    using Forcing = cw::ibm::DirectForcing<cw::coupling::CaseBody, Mem, Flow::scalar_type>;

    const Box2 extent = yawed_extent(k, covering_angles(sw.beta_deg));
    const auto grid = sweep_grid<Mem>(k, extent);
    const double h[3] = {grid.axis(0).min_width(), grid.axis(1).min_width(), grid.axis(2).min_width()};
    cw::log::info("yaw sweep: LES on {} x {} x {} = {} cells, finest cells {:.3f} x {:.3f} x {:.3f} m, dt {} s, "
                  "V_R {:.3f} m/s, {} angles",
                  grid.cells(0), grid.cells(1), grid.cells(2), grid.cells(0) * grid.cells(1) * grid.cells(2), h[0], h[1],
                  h[2], k.les.dt, sw.speed, sw.beta_deg.size());
    // The CFL number of les.dt in the uniform stream, before the run (its guard, les.cfl_limit,
    // also sees the body's accelerations): V_R turned by each angle over the finest cells.
    double rate = 0.0;
    for (double b : sw.beta_deg)
      rate = std::max(rate, sw.speed * (std::cos(b * deg) / h[0] + std::sin(b * deg) / h[1]) +
                                2.0 * k.les.nu * (1.0 / (h[0] * h[0]) + 1.0 / (h[1] * h[1]) + 1.0 / (h[2] * h[2])));
    if (k.les.dt * rate > k.les.cfl_limit)
      throw cw::Error(fmt::format("les.dt = {} s is above the stability limit: the stream of V_R = {:.3g} m/s over the "
                                  "finest cells ({:.3g} x {:.3g} m) gives a CFL number of {:.3g}, above les.cfl_limit = "
                                  "{}; les.dt must be at most {:.3g} s",
                                  k.les.dt, sw.speed, h[0], h[1], k.les.dt * rate, k.les.cfl_limit,
                                  k.les.cfl_limit / rate));
    const cw::coupling::TruckGustBody body(k, grid);
    const cw::coupling::TruckGustBodyFrame frame = cw::coupling::truck_gust_body_frame(k);
    Flow flow = cw::coupling::truck_gust_flow(k, grid);

    // The uniform stream: the gust inflow of a grid moving at V_R over still air, no gust.
    cw::wind::CrosswindBandParams calm = k.gust;
    calm.peak_speed = 0.0;
    cw::flow::GustInflow in;
    in.band = cw::wind::CrosswindBand(calm);
    in.Vx = sw.speed;
    in.frozen = true;
    flow.set_inflow(in);
    const double VR = sw.speed;
    flow.set_velocity([VR](double, double, double) { return -VR; }, [](double, double, double) { return 0.0; },
                      [](double, double, double) { return 0.0; });

    // One forcing over the box of every angle (the body is turned between angles, not rebuilt).
    cw::ibm::ForcingParams fp;
    fp.density = k.aero.rho;
    fp.moment_centre = frame.cg;
    fp.region_lo = {extent.xlo, extent.ylo, frame.lo.z};
    fp.region_hi = {extent.xhi, extent.yhi, frame.hi.z};
    // As the coupled truck's (aero/les.hpp): the body turns from angle to angle.
    fp.interface_ramp = 0.5;
    fp.pressure_extension = 3;
    Forcing forcing(grid, body.body(), pose(frame.cg, sw.beta_deg.front() * deg), fp);

    cw::ibm::SurfaceLoadParams sp;
    sp.density = k.aero.rho;
    sp.moment_centre = frame.cg;
    cw::ibm::SurfaceLoads<Mem> surface_loads(grid, body.surface(), sp);
    // The surface in the body frame: per triangle, s from the nose, lateral area vector.
    const auto& verts = body.surface().vertices();
    const auto& faces = body.surface().faces();
    const double length = k.body.length, ds = length / sw.slices;
    std::vector<int> slice_of(faces.size());
    std::vector<double> area_y(faces.size()), tri_x(faces.size());
    for (std::size_t t = 0; t < faces.size(); ++t) {
      const cw::body::Vec3 a = verts[faces[t][0]], b = verts[faces[t][1]], c = verts[faces[t][2]];
      const double cx = (a.x + b.x + c.x) / 3.0;  // body frame: the nose at x = 0
      const int i = static_cast<int>(std::floor(-cx / ds));
      slice_of[t] = std::clamp(i, 0, sw.slices - 1);
      area_y[t] = 0.5 * cw::body::cross(b - a, c - a).y;  // n_y A, outward
      tri_x[t] = cx - frame.cg.x;                          // body x from the CG
    }

    // Every check passed (the grid, the body, the forcing built): the first output.
    cw::examples::prepare_output_folder(o.out);
    std::ofstream(o.out + "/case.toml") << config.dump();

    Exec exec;
    Flow::field_type box_wall("yaw_sweep::box_wall", flow.wall_distance().extent(0), flow.wall_distance().extent(1),
                              flow.wall_distance().extent(2));
    Flow::field_type wall("yaw_sweep::wall", box_wall.extent(0), box_wall.extent(1), box_wall.extent(2));
    Kokkos::deep_copy(exec, box_wall, flow.wall_distance());

    const double dt = k.les.dt;
    const double q = 0.5 * k.aero.rho * VR * VR;
    const double S = k.aero.S;
    const auto steps_of = [dt](double t) { return static_cast<long>(std::llround(t / dt)); };
    const int g = grid.ghosts();
    const int ref_i = g + grid.cells(0) - 1, ref_j = g + grid.cells(1) / 2, ref_k = g + grid.cells(2) / 2;

    auto step = [&]() {
      const cw::flow::StepStatus status = flow.step(exec, dt, forcing);
      forcing.extend_pressure(exec, flow.fields().p);
      // The blow-up guard: local_cfl's one reduction also trips on a value that is not finite.
      const double cfl = flow.local_cfl(exec, dt);
      if (!(cfl <= k.les.cfl_limit)) {
        const auto d = flow.diagnose(dt);
        const std::string what = d.quantity == "CFL" ? fmt::format("the CFL number reached {:.3g} (limit les.cfl_limit = {})",
                                                                   cfl, k.les.cfl_limit)
                                                     : fmt::format("the flow blew up: {} = {}", d.quantity, d.value);
        throw cw::Error(fmt::format("yaw sweep: {} in flow step {} (flow time {} s) {}; lower les.dt (now {} s) or refine less",
                                    what, flow.steps(), flow.time(), d.where(), dt));
      }
      return status;
    };

    std::vector<AngleResult> results;
    for (std::size_t a = 0; a < sw.beta_deg.size(); ++a) {
      const auto angle_start = std::chrono::steady_clock::now();
      AngleResult r;
      r.beta_deg = sw.beta_deg[a];
      const double beta = r.beta_deg * deg, sb = std::sin(beta), cb = std::cos(beta);
      // Turn from the previous angle at sweep.turn_rate (a jump of the body by degrees in one
      // step sends the CFL number past 2 on the smoke grid), then hold.
      const double from = a == 0 ? beta : sw.beta_deg[a - 1] * deg;
      const long turn = a == 0 ? 0 : std::max(1L, steps_of((beta - from) / (sw.turn_rate * deg)));
      for (long n = 1; n <= turn; ++n) {
        forcing.set_motion(pose(frame.cg, from + (beta - from) * n / turn, (beta - from) / (turn * dt)));
        forcing.fill_wall_distance(exec, box_wall, wall);
        flow.set_wall_distance(wall);
        step();
      }
      forcing.set_motion(pose(frame.cg, beta));
      forcing.fill_wall_distance(exec, box_wall, wall);
      flow.set_wall_distance(wall);
      const long spin = steps_of(sw.spinup + (a == 0 ? sw.initial_spinup : 0.0));
      const long avg = std::max(1L, steps_of(sw.average));
      for (long n = 0; n < spin; ++n) step();
      std::vector<double> p_sum(faces.size(), 0.0);
      double p_ref_sum = 0.0, fw_sum = 0.0, mw_sum = 0.0;
      for (long n = 0; n < avg; ++n) {
        step();
        const cw::ibm::BodyLoads& l = forcing.loads();
        const double Fw = -l.force.x * sb + l.force.y * cb, Mw = l.moment.z;
        const cw::aero::SweepCoefficients c = cw::aero::sweep_coefficients(k.aero, VR, Fw, Mw);
        r.cs.add(c.Cs);
        r.cym.add(c.Cym);
        fw_sum += Fw;
        mw_sum += Mw;
        if ((n + 1) % sw.surface_interval == 0 || n + 1 == avg) {
          surface_loads.evaluate(exec, flow.fields(), forcing, k.les.nu);
          const std::vector<double> ps = surface_loads.surface_pressure();
          for (std::size_t t = 0; t < ps.size(); ++t) p_sum[t] += ps[t];
          double p_ref = 0.0;
          Kokkos::deep_copy(p_ref, Kokkos::subview(flow.fields().p, ref_i, ref_j, ref_k));
          p_ref_sum += p_ref;
          ++r.surface_samples;
        }
      }
      // The averaged lateral pressure force per slice (p relative to the inlet's middle cell;
      // a closed surface integrates a constant to nothing, a slice of it nearly so).
      r.slice_force.assign(static_cast<std::size_t>(sw.slices), 0.0);
      const double p_ref = p_ref_sum / r.surface_samples;
      double F = 0.0, M = 0.0;
      for (std::size_t t = 0; t < faces.size(); ++t) {
        const double dF = -k.aero.rho * (p_sum[t] / r.surface_samples - p_ref) * area_y[t];
        r.slice_force[static_cast<std::size_t>(slice_of[t])] += dF;
        F += dF;
        M += tri_x[t] * dF;
      }
      r.cs_surface = F / (q * S);
      // Centres of pressure (body x from the CG): 0/0 at beta = 0, written as 0 there.
      r.x_cp_surface = r.beta_deg > 0.0 && F != 0.0 ? M / F : 0.0;
      r.x_cp = r.beta_deg > 0.0 && fw_sum != 0.0 ? mw_sum / fw_sum : 0.0;
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - angle_start).count();
      if (!o.quiet)
        cw::log::info("beta {:5.1f} deg: Cs {:.4f} (sd {:.4f})  Cym {:.4f} (sd {:.4f})  Cs from p {:.4f}  "
                      "x_cp {:.2f} m  {} + {} + {} steps, {:.0f} s",
                      r.beta_deg, r.cs.mean, r.cs.stddev(), r.cym.mean, r.cym.stddev(), r.cs_surface, r.x_cp, turn, spin, avg,
                      wall_s);
      results.push_back(std::move(r));
    }

    // sweep.csv
    {
      cw::io::CsvWriter csv(o.out + "/sweep.csv", {"beta_deg", "Cs", "Cym", "Cs_std", "Cym_std", "samples", "Cs_surface",
                                                   "x_cp", "x_cp_surface"});
      for (const auto& r : results)
        csv.row({r.beta_deg, r.cs.mean, r.cym.mean, r.cs.stddev(), r.cym.stddev(), static_cast<double>(r.cs.n),
                 r.cs_surface, r.x_cp, r.x_cp_surface});
    }

    // strip_distribution.csv (aero/yaw_sweep.hpp): rows for beta > 0 with a positive side
    // force only (at beta = 0 the shape of a vanishing force is undefined; the loader gives
    // |beta| below the first row that row's shape).
    int rows = 0;
    {
      cw::io::CsvWriter csv(o.out + "/strip_distribution.csv", {"beta_deg", "s", "f"}, 12);
      for (const auto& r : results) {
        if (r.beta_deg <= 0.0) continue;
        std::vector<double> s_nodes, f;
        if (!cw::aero::side_force_density(r.slice_force, length, s_nodes, f)) {
          cw::log::warning("beta {} deg: the surface pressure's side force is not positive; no distribution row",
                           r.beta_deg);
          continue;
        }
        for (std::size_t n = 0; n < f.size(); ++n) csv.row({r.beta_deg, s_nodes[n], f[n]});
        ++rows;
      }
    }

    // coefficients.toml
    std::vector<double> beta, cs, cym;
    for (const auto& r : results) {
      beta.push_back(r.beta_deg);
      cs.push_back(r.cs.mean);
      cym.push_back(r.cym.mean);
    }
    const auto cs_fit = cw::aero::fit_odd_polynomial(beta, cs, sw.fit_degree);
    const auto cym_fit = cw::aero::fit_odd_polynomial(beta, cym, sw.fit_degree);
    {
      std::ofstream t(o.out + "/coefficients.toml");
      t << "# yaw_sweep: odd polynomials of degree " << sw.fit_degree << " fitted to the LES yaw sweep in sweep.csv\n"
        << fmt::format("# ({} angles, {:g} to {:g} deg, V_R = {:.4g} m/s, {} x {} x {} cells, dt {} s).\n",
                       beta.size(), beta.front(), beta.back(), VR, grid.cells(0), grid.cells(1), grid.cells(2), dt)
        << "# A case-file fragment: truck_gust coefficients.toml --variants quasi-steady,strip\n"
        << "# Cym was formed under the moment reading below; the two belong together.\n"
        << "aero.cs = " << toml_array(cs_fit) << "\n"
        << "aero.cym = " << toml_array(cym_fit) << "\n"
        << "aero.moment_sign = " << cw::coupling::detail::real(k.aero.moment_sign) << "\n"
        << "aero.moment_reference = \"" << k.moment_reference << "\"\n"
        << "aero.beta_limit = " << cw::coupling::detail::real(std::max(beta.back(), 1.0)) << "\n";
      if (rows > 0) t << "aero.strip.distribution = \"strip_distribution.csv\"\n";
    }
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    cw::log::info("fit of degree {}: aero.cs = {}, aero.cym = {}", sw.fit_degree, toml_array(cs_fit), toml_array(cym_fit));
    cw::log::info("outputs in {}/ (sweep.csv, coefficients.toml, strip_distribution.csv with {} rows of beta); "
                  "{:.0f} s; plot them: scripts/plot_yaw_sweep.py {}",
                  o.out, rows, total_s, o.out);
    return 0;
  } catch (const std::exception& e) {
    cw::log::error("{}", e.what());
    return 1;
  }
}
