#pragma once
/// \file flow_case.hpp
/// \brief A flow case file: its schema with the embedded default, the typed `FlowCase`,
/// and its validation (errors name the key).
///
/// As in truck_gust_case.hpp, one table of fields names every key once, with the member it
/// fills and a comment: the default TOML text is written from it (from `FlowCase`'s own
/// member defaults, so a value is written in one place only), and a case is read through
/// it. The schema is documented key by key in docs/cases.md.
///
/// Lists whose length the user chooses (probes, lines, grid nodes) are TOML arrays with
/// an empty default, because a layer may only set keys the default has: a probe is an
/// entry of `output.probe_names` and the point at the same place in `output.probe_points`.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>
#include <crosswind/coupling/flow_case_body.hpp>
#include <crosswind/coupling/flow_case_inflow.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/convection/blended.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/convection/kawamura_kuwahara3.hpp>
#include <crosswind/flow/convection/upwind1.hpp>
#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/io/case_config.hpp>
#include <crosswind/io/case_node.hpp>
#include <crosswind/io/case_schema.hpp>
#include <crosswind/io/probes.hpp>
#include <crosswind/io/vtk_rectilinear_writer.hpp>
#include <crosswind/poisson/conjugate_gradient.hpp>

namespace crosswind::coupling {

/// The convection schemes a case file can name (`scheme.convection`).
enum class ConvectionKind { central2, upwind1, blended, kawamura_kuwahara3, zoned };
/// The SGS models a case file can name (`scheme.sgs`).
enum class SgsKind { none, smagorinsky, smagorinsky_van_driest, wale };
/// The initial fields a case file can name (`initial.kind`).
enum class InitialKind { zero, uniform, taylor_green };

/// The scheme of `[scheme] convection = "blended"`: central differences with a share of
/// first-order upwinding (the paper's 5 %).
using BlendedCentralUpwind = flow::convection::Blended<flow::convection::Central2, flow::convection::Upwind1>;

/// One axis of the grid (`[grid.x]`, `[grid.y]`, `[grid.z]`).
struct AxisSpec {
  int cells = 32;                     ///< cells along the axis (ignored for "nodes")
  std::string stretching = "uniform";  ///< "uniform" | "clustered" | "nodes"
  double band_lo = 0.0;                ///< clustered: start of the fine band [m]
  double band_hi = 0.0;                ///< clustered: end of the fine band [m]
  double ratio = 1.0;                  ///< clustered: far-field to band cell-size ratio (>= 1)
  double transition = 0.0;             ///< clustered: tanh transition width [m]; 0: a tenth of the axis
  std::vector<double> nodes;           ///< nodes: the node coordinates, domain.lo to domain.hi [m]
  bool periodic = false;               ///< periodic axis (both faces "periodic" or "auto")
};

/// One face of the box (`[boundary.x_lo]` …).
struct FaceSpec {
  std::string kind = "auto";              ///< a flow::FaceKind name, or "auto": periodic on a periodic axis, else no_slip
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  ///< no_slip: the wall's; dirichlet + uniform inflow: the inflow [m/s]
};

/// A line of samples written at the end of the run (`output.line_*`).
struct LineSpec {
  std::string name;
  std::array<double, 3> from{}, to{};  ///< end points [m]
  int points = 2;                      ///< samples, end points included (>= 2)
};

/// Everything a flow case says, typed. The string members are as the file spells them;
/// `read_flow_case` resolves them into the enums and structs below them.
struct FlowCase {
  // [domain]
  std::array<double, 3> lo{0.0, 0.0, 0.0};  ///< low corner of the box [m]
  std::array<double, 3> hi{1.0, 1.0, 1.0};  ///< high corner [m]
  // [grid]
  std::array<AxisSpec, 3> axes{};
  // [boundary]
  std::array<FaceSpec, 6> faces{};
  // [inflow], [initial], [flow]
  std::string inflow_name = "uniform";
  std::string initial_name = "zero";
  std::array<double, 3> initial_velocity{0.0, 0.0, 0.0};  ///< initial.kind = "uniform" [m/s]
  double nu = 0.01;                                        ///< kinematic viscosity [m²/s]
  // [scheme]
  std::string convection_name = "central2";
  double upwind_share = 0.05;  ///< blended: share of Upwind1 in [0, 1] (paper: 0.05)
  std::array<double, 3> zone_lo{0.0, 0.0, 0.0};  ///< zoned: low corner of the third-order box [m]
  std::array<double, 3> zone_hi{0.0, 0.0, 0.0};  ///< zoned: high corner [m]
  std::string sgs_name = "none";
  double cs = 0.15;     ///< Smagorinsky constant (paper: 0.15)
  double cw = 0.5;      ///< WALE constant
  double a_plus = 26.0; ///< Van Driest A+
  // [time]
  double t_end = 1.0;               ///< end time [s] (> 0)
  double dt = 0.0;                  ///< fixed step [s]; 0: from the CFL number
  double cfl = 0.5;                 ///< CFL number when dt = 0
  double max_dt = 0.0;              ///< upper bound of the CFL step [s]; 0: none
  double cfl_limit = 1.0;           ///< blow-up guard: a step whose local CFL number exceeds it stops the run
  int max_steps = 0;                ///< stop after this many steps; 0: no limit
  double steady_tolerance = 0.0;    ///< stop when max |Δu|/Δt falls below [m/s²]; 0: off
  double steady_check_interval = 1.0;  ///< simulated time between steady-state checks [s]
  // [poisson]
  poisson::SolverParams poisson{};
  std::string smoother_name = "automatic";
  // [output]
  int history_interval = 1;     ///< steps between history rows
  double vtk_interval = 0.0;    ///< simulated time between snapshots [s]; 0: none
  std::string vtk_precision_name = "float64";
  std::vector<std::string> probe_names;
  std::vector<std::array<double, 3>> probe_points;
  double probe_interval = 0.0;  ///< simulated time between probe rows [s]; 0: every step
  std::vector<std::string> line_names;
  std::vector<std::array<double, 3>> line_from, line_to;
  std::vector<int> line_points;
  double log_interval = 10.0;   ///< wall time between progress log lines when not on a terminal [s]
  // [[body]] tables (flow_case_body.hpp): immersed bodies
  std::vector<BodySpec> bodies;

  // Resolved by read_flow_case:
  ConvectionKind convection = ConvectionKind::central2;
  SgsKind sgs = SgsKind::none;
  InflowKind inflow_kind = InflowKind::uniform;
  InitialKind initial = InitialKind::zero;
  flow::BoxBoundary boundary{};
  std::vector<io::Probe> probes;
  std::vector<LineSpec> lines;
  io::VtkPrecision vtk_precision = io::VtkPrecision::float64;

  /// Ghost layers the convection scheme's stencil needs.
  int ghosts() const {
    return convection == ConvectionKind::kawamura_kuwahara3 || convection == ConvectionKind::zoned
               ? flow::convection::KawamuraKuwahara3::stencil_half_width
               : flow::convection::Central2::stencil_half_width;
  }

  /// The host axis d as the case describes it.
  grid::Axis axis(int d) const {
    const AxisSpec& a = axes[static_cast<std::size_t>(d)];
    const double l = lo[static_cast<std::size_t>(d)], h = hi[static_cast<std::size_t>(d)];
    if (a.stretching == "nodes") return grid::Axis::from_nodes(a.nodes);
    if (a.stretching == "clustered")
      return grid::Axis::clustered(l, h, a.cells, a.band_lo, a.band_hi, a.ratio,
                                   a.transition > 0.0 ? a.transition : 0.1 * (h - l));
    return grid::Axis::uniform(l, h, a.cells);
  }

  /// The grid, with the ghost layers of the scheme.
  template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
  grid::RectilinearGrid<MemorySpace> make_grid() const {
    return grid::RectilinearGrid<MemorySpace>({axis(0), axis(1), axis(2)}, ghosts(),
                                              {axes[0].periodic, axes[1].periodic, axes[2].periodic});
  }

  /// The velocity of the Dirichlet faces.
  FlowCaseInflow inflow() const {
    FlowCaseInflow in;
    in.kind = inflow_kind;
    in.taylor_green.nu = nu;
    for (int f = 0; f < 6; ++f)
      for (int c = 0; c < 3; ++c) in.uniform.value[f][c] = faces[static_cast<std::size_t>(f)].velocity[static_cast<std::size_t>(c)];
    return in;
  }

  /// True when the flow has a known exact solution to measure the error against: the
  /// Taylor–Green vortex from the start, every non-periodic face given its exact velocity.
  bool has_exact_solution() const {
    if (initial != InitialKind::taylor_green) return false;
    for (int f = 0; f < 6; ++f) {
      const flow::FaceKind k = boundary.kind(f);
      if (k != flow::FaceKind::periodic && !(k == flow::FaceKind::dirichlet && inflow_kind == InflowKind::taylor_green))
        return false;
    }
    return true;
  }
};

namespace detail {

using io::toml_real;

using Point = std::array<double, 3>;

/// One case-file key of the flow case, the member it fills and what it means.
struct FlowField {
  std::string key;
  std::variant<double*, int*, bool*, std::string*, Point*, std::vector<double>*, std::vector<std::string>*,
               std::vector<Point>*, std::vector<int>*>
      target;
  const char* comment;
};

/// Every key of the flow case, grouped by table, in the order the default lists them.
inline std::vector<FlowField> flow_fields(FlowCase& k) {
  std::vector<FlowField> f = {
      {"domain.lo", &k.lo, "low corner of the box [m]"},
      {"domain.hi", &k.hi, "high corner of the box [m]"},
  };
  for (int d = 0; d < 3; ++d) {
    const std::string t = std::string("grid.") + "xyz"[d] + ".";
    AxisSpec& a = k.axes[static_cast<std::size_t>(d)];
    f.push_back({t + "cells", &a.cells, "cells along the axis (not read for \"nodes\")"});
    f.push_back({t + "stretching", &a.stretching, "\"uniform\" | \"clustered\" | \"nodes\""});
    f.push_back({t + "band_lo", &a.band_lo, "clustered: start of the fine band [m]"});
    f.push_back({t + "band_hi", &a.band_hi, "clustered: end of the fine band [m]"});
    f.push_back({t + "ratio", &a.ratio, "clustered: far-field to band cell-size ratio (>= 1)"});
    f.push_back({t + "transition", &a.transition, "clustered: tanh transition width [m]; 0: a tenth of the axis"});
    f.push_back({t + "nodes", &a.nodes, "nodes: every node coordinate, from domain.lo to domain.hi [m]"});
    f.push_back({t + "periodic", &a.periodic, "periodic axis"});
  }
  for (int face = 0; face < 6; ++face) {
    const std::string t = std::string("boundary.") + flow::face_name(face) + ".";
    FaceSpec& s = k.faces[static_cast<std::size_t>(face)];
    f.push_back({t + "kind", &s.kind,
                 "\"auto\" (periodic axis: periodic, else no_slip) | \"periodic\" | \"no_slip\" | \"free_slip\" | "
                 "\"dirichlet\" | \"outflow\""});
    f.push_back({t + "velocity", &s.velocity, "no_slip: wall velocity; dirichlet with inflow \"uniform\": inflow [m/s]"});
  }
  const std::vector<FlowField> rest = {
      {"inflow.kind", &k.inflow_name, "velocity of the dirichlet faces: \"uniform\" | \"taylor_green\" (exact)"},
      {"initial.kind", &k.initial_name, "\"zero\" | \"uniform\" | \"taylor_green\" (with its exact pressure)"},
      {"initial.velocity", &k.initial_velocity, "uniform: the velocity [m/s]"},
      {"flow.nu", &k.nu, "kinematic viscosity [m^2/s]"},
      {"scheme.convection", &k.convection_name,
       "\"central2\" | \"upwind1\" | \"blended\" | \"kawamura_kuwahara3\" | \"zoned\" (kawamura_kuwahara3 in the zone box, "
       "blended elsewhere: the paper's)"},
      {"scheme.upwind_share", &k.upwind_share, "blended, zoned: share of upwind1 in [0, 1] (paper: 0.05)"},
      {"scheme.zone_lo", &k.zone_lo, "zoned: low corner of the box where kawamura_kuwahara3 applies [m]"},
      {"scheme.zone_hi", &k.zone_hi, "zoned: its high corner [m]"},
      {"scheme.sgs", &k.sgs_name, "\"none\" | \"smagorinsky\" | \"smagorinsky_van_driest\" | \"wale\""},
      {"scheme.cs", &k.cs, "Smagorinsky constant (paper: 0.15)"},
      {"scheme.cw", &k.cw, "WALE constant"},
      {"scheme.a_plus", &k.a_plus, "Van Driest damping constant A+"},
      {"time.t_end", &k.t_end, "end time [s]"},
      {"time.dt", &k.dt, "fixed time step [s]; 0: from time.cfl every step"},
      {"time.cfl", &k.cfl, "CFL number (convective and viscous) when dt = 0"},
      {"time.max_dt", &k.max_dt, "upper bound of the CFL time step [s]; 0: none"},
      {"time.cfl_limit", &k.cfl_limit, "blow-up guard: a step whose largest local CFL number exceeds it stops the run"},
      {"time.max_steps", &k.max_steps, "stop after this many steps; 0: no limit"},
      {"time.steady_tolerance", &k.steady_tolerance, "stop when max |du|/dt over u, v, w is below it [m/s^2]; 0: off"},
      {"time.steady_check_interval", &k.steady_check_interval, "simulated time between steady-state checks [s]"},
      {"poisson.relative_tolerance", &k.poisson.relative_tolerance, "of the pressure solve's residual"},
      {"poisson.max_iterations", &k.poisson.max_iterations, "CG iterations per solve"},
      {"poisson.smoother", &k.smoother_name, "multigrid smoother: \"automatic\" | \"line\" | \"point\""},
      {"output.history_interval", &k.history_interval, "steps between rows of history.csv"},
      {"output.vtk_interval", &k.vtk_interval, "simulated time between VTK snapshots [s]; 0: none"},
      {"output.vtk_precision", &k.vtk_precision_name, "\"float64\" | \"float32\""},
      {"output.probe_names", &k.probe_names, "probe names (letters, digits, _ . -)"},
      {"output.probe_points", &k.probe_points, "[[x, y, z], ...], one per name [m]"},
      {"output.probe_interval", &k.probe_interval, "simulated time between rows of probes.csv [s]; 0: every step"},
      {"output.line_names", &k.line_names, "lines sampled at the end into line_<name>.csv"},
      {"output.line_from", &k.line_from, "[[x, y, z], ...]: first point of each line [m]"},
      {"output.line_to", &k.line_to, "[[x, y, z], ...]: last point of each line [m]"},
      {"output.line_points", &k.line_points, "samples along each line, end points included"},
      {"output.log_interval", &k.log_interval, "wall time between progress lines when not on a terminal [s]"},
  };
  f.insert(f.end(), rest.begin(), rest.end());
  return f;
}

inline std::string flow_toml_value(const FlowField& f) {
  struct Writer {
    std::string point(const Point& p) const {
      return fmt::format("[{}, {}, {}]", toml_real(p[0]), toml_real(p[1]), toml_real(p[2]));
    }
    std::string operator()(double* x) const { return toml_real(*x); }
    std::string operator()(int* x) const { return fmt::format("{}", *x); }
    std::string operator()(bool* x) const { return *x ? "true" : "false"; }
    std::string operator()(std::string* x) const { return fmt::format("\"{}\"", *x); }
    std::string operator()(Point* p) const { return point(*p); }
    std::string operator()(std::vector<double>* v) const {
      std::vector<std::string> t;
      for (double x : *v) t.push_back(toml_real(x));
      return fmt::format("[{}]", fmt::join(t, ", "));
    }
    std::string operator()(std::vector<std::string>* v) const {
      std::vector<std::string> t;
      for (const auto& x : *v) t.push_back(fmt::format("\"{}\"", x));
      return fmt::format("[{}]", fmt::join(t, ", "));
    }
    std::string operator()(std::vector<Point>* v) const {
      std::vector<std::string> t;
      for (const auto& x : *v) t.push_back(point(x));
      return fmt::format("[{}]", fmt::join(t, ", "));
    }
    std::string operator()(std::vector<int>* v) const { return fmt::format("[{}]", fmt::join(*v, ", ")); }
  };
  return std::visit(Writer{}, f.target);
}

/// A point [x, y, z] of finite numbers; `where` says which element of `key` it is.
inline Point read_point(const io::CaseNode* n, const std::string& key, const std::string& where) {
  const std::vector<io::CaseNode>* a = n ? n->as_array() : nullptr;
  if (a == nullptr || a->size() != 3) throw Error(fmt::format("case key '{}': {} must be a point [x, y, z]", key, where));
  Point p{};
  for (std::size_t i = 0; i < 3; ++i) {
    const io::CaseNode* e = &(*a)[i];
    if (!e->is_number()) throw Error(fmt::format("case key '{}': {} must hold numbers", key, where));
    p[i] = io::node_number(*e);
    if (!std::isfinite(p[i])) throw Error(fmt::format("case key '{}': {} must be finite", key, where));
  }
  return p;
}

/// Reads one key. CaseConfig has already checked that the key exists and that its value is
/// of the default's kind; arrays are checked here, element by element, from `table` (the
/// resolved configuration: CaseConfig has no accessor for arrays of strings or of points).
inline void read_flow_field(const io::CaseConfig& c, const io::CaseNode& table, const FlowField& f) {
  struct Reader {
    const io::CaseConfig& c;
    const io::CaseNode& table;
    const std::string& key;
    const std::vector<io::CaseNode>& array() const {
      const io::CaseNode* n = table.at_path(key);
      const std::vector<io::CaseNode>* a = n ? n->as_array() : nullptr;
      if (a == nullptr) throw Error(fmt::format("case key '{}' must be an array", key));
      return *a;
    }
    void operator()(double* x) const { *x = c.number(key); }
    void operator()(int* x) const { *x = c.integer(key); }
    void operator()(bool* x) const { *x = c.boolean(key); }
    void operator()(std::string* x) const { *x = c.string(key); }
    void operator()(Point* p) const { *p = read_point(table.at_path(key), key, "the value"); }
    void operator()(std::vector<double>* v) const { *v = c.numbers(key); }
    void operator()(std::vector<std::string>* v) const {
      v->clear();
      for (const auto& e : array()) {
        if (!e.is_string()) throw Error(fmt::format("case key '{}' must hold strings only", key));
        v->push_back(e.string_value());
      }
    }
    void operator()(std::vector<Point>* v) const {
      v->clear();
      const std::vector<io::CaseNode>& a = array();
      for (std::size_t i = 0; i < a.size(); ++i) v->push_back(read_point(&a[i], key, fmt::format("entry {}", i)));
    }
    void operator()(std::vector<int>* v) const {
      v->clear();
      for (const auto& e : array()) {
        const std::optional<int> i = io::node_int(e);
        if (!i) throw Error(fmt::format("case key '{}' must hold integers only (from {} to {})", key,
                                        std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
        v->push_back(*i);
      }
    }
  };
  std::visit(Reader{c, table, f.key}, f.target);
}

/// "a", "a or b", "a, b or c": the valid names for a message.
inline std::string one_of(const std::vector<std::string>& names) {
  std::string t;
  for (std::size_t i = 0; i < names.size(); ++i)
    t += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + fmt::format("\"{}\"", names[i]);
  return t;
}

/// The index of `value` in `names`, or an error naming the key and the valid values.
inline std::size_t choose(const std::string& key, const std::string& value, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (value == names[i]) return i;
  throw Error(fmt::format("case key '{}': unknown value \"{}\" (expected {})", key, value, one_of(names)));
}

/// Throws an Error with the message unless `ok`.
template <class... Args>
void check(bool ok, fmt::format_string<Args...> format, Args&&... args) {
  if (!ok) throw Error(fmt::format(format, std::forward<Args>(args)...));
}

inline void validate_grid(FlowCase& k) {
  for (int d = 0; d < 3; ++d) {
    const auto i = static_cast<std::size_t>(d);
    const char axis = "xyz"[d];
    check(std::isfinite(k.lo[i]) && std::isfinite(k.hi[i]) && k.lo[i] < k.hi[i],
          "case key 'domain.hi': the {} extent [{}, {}] is empty (domain.hi must exceed domain.lo)", axis, k.lo[i],
          k.hi[i]);
    AxisSpec& a = k.axes[i];
    const std::string t = fmt::format("grid.{}.", axis);
    choose(t + "stretching", a.stretching, {"uniform", "clustered", "nodes"});
    const int need = 2 * k.ghosts();
    if (a.stretching == "nodes") {
      check(a.nodes.size() >= 2, "case key '{}nodes': stretching \"nodes\" needs at least 2 node coordinates, got {}", t,
            a.nodes.size());
      for (std::size_t n = 1; n < a.nodes.size(); ++n)
        check(a.nodes[n] > a.nodes[n - 1], "case key '{}nodes': node {} ({}) does not exceed node {} ({})", t, n,
              a.nodes[n], n - 1, a.nodes[n - 1]);
      const double tol = 1e-12 * (k.hi[i] - k.lo[i]);
      check(std::abs(a.nodes.front() - k.lo[i]) <= tol && std::abs(a.nodes.back() - k.hi[i]) <= tol,
            "case key '{}nodes': the nodes must run from domain.lo ({}) to domain.hi ({}), they run from {} to {}", t,
            k.lo[i], k.hi[i], a.nodes.front(), a.nodes.back());
      a.cells = static_cast<int>(a.nodes.size()) - 1;
    }
    check(a.cells >= need, "case key '{}cells': the {} scheme needs at least {} cells along each axis ({} ghost "
          "layer{} at each end), got {}", t, k.convection_name, need, k.ghosts(), k.ghosts() == 1 ? "" : "s", a.cells);
    if (a.stretching == "clustered") {
      check(a.band_lo < a.band_hi, "case key '{}band_hi': the band [{}, {}] is empty", t, a.band_lo, a.band_hi);
      check(a.ratio >= 1.0, "case key '{}ratio' must be >= 1, got {}", t, a.ratio);
      check(a.transition >= 0.0, "case key '{}transition' must be >= 0, got {}", t, a.transition);
    }
  }
}

inline void validate_boundary(FlowCase& k) {
  const std::vector<std::string> kinds{"auto", "periodic", "no_slip", "free_slip", "dirichlet", "outflow"};
  for (int f = 0; f < 6; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    const std::string key = fmt::format("boundary.{}.kind", flow::face_name(f));
    choose(key, k.faces[fi].kind, kinds);
    const int d = f / 2;
    const bool periodic_axis = k.axes[static_cast<std::size_t>(d)].periodic;
    const std::string& mine = k.faces[fi].kind;
    const std::string& other = k.faces[fi ^ 1u].kind;
    const bool periodic = mine == "periodic" || (mine == "auto" && periodic_axis);
    if (mine == "periodic" && !periodic_axis) {
      check(other == "periodic",
            "case key '{}': periodic on one side only (boundary.{}.kind is \"{}\"); both faces of a periodic axis "
            "are periodic, and grid.{}.periodic is true", key, flow::face_name(f ^ 1), other, "xyz"[d]);
      throw Error(fmt::format("case key '{}' is \"periodic\", but grid.{}.periodic is false", key, "xyz"[d]));
    }
    check(!(periodic_axis && !periodic), "case key '{}' is \"{}\", but grid.{}.periodic is true (both faces of a "
          "periodic axis are periodic)", key, mine, "xyz"[d]);
    flow::FaceCondition& c = k.boundary.faces[fi];
    c.kind = periodic ? flow::FaceKind::periodic
                      : (mine == "auto" ? flow::FaceKind::no_slip : flow::face_kind_from_string(mine, key));
    const auto& v = k.faces[fi].velocity;
    for (double x : v)
      check(std::isfinite(x), "case key 'boundary.{}.velocity' must be finite", flow::face_name(f));
    if (c.kind == flow::FaceKind::no_slip) {
      check(v[static_cast<std::size_t>(d)] == 0.0,
            "case key 'boundary.{}.velocity': a no_slip wall moves within its plane, its {} component must be 0, got {}",
            flow::face_name(f), "uvw"[d], v[static_cast<std::size_t>(d)]);
      c.wall_velocity = v;
    }
  }
}

inline void validate_points(const std::string& what, const std::vector<std::string>& names,
                            const std::vector<std::pair<const char*, const std::vector<Point>*>>& lists,
                            const FlowCase& k) {
  std::set<std::string> seen;
  for (const std::string& name : names) {
    check(io::detail::valid_probe_name(name), "case key 'output.{}_names': name \"{}\" must be letters, digits, _ . or -",
          what, name);
    check(seen.insert(name).second, "case key 'output.{}_names': \"{}\" appears twice", what, name);
  }
  for (const auto& [key, list] : lists)
    for (std::size_t n = 0; n < list->size() && n < names.size(); ++n)
      for (std::size_t d = 0; d < 3; ++d)
        check((*list)[n][d] >= k.lo[d] && (*list)[n][d] <= k.hi[d],
              "case key 'output.{}': {} \"{}\" lies outside the box ({} = {} is not in [{}, {}])", key, what,
              names[n], "xyz"[d], (*list)[n][d], k.lo[d], k.hi[d]);
}

inline void validate_output(FlowCase& k) {
  check(k.history_interval >= 1, "case key 'output.history_interval' must be >= 1, got {}", k.history_interval);
  check(k.vtk_interval >= 0.0, "case key 'output.vtk_interval' must be >= 0 (0: no snapshots), got {}", k.vtk_interval);
  k.vtk_precision = choose("output.vtk_precision", k.vtk_precision_name, {"float64", "float32"}) == 0
                        ? io::VtkPrecision::float64
                        : io::VtkPrecision::float32;
  check(k.probe_interval >= 0.0, "case key 'output.probe_interval' must be >= 0, got {}", k.probe_interval);
  check(k.log_interval > 0.0, "case key 'output.log_interval' must be positive, got {}", k.log_interval);
  check(k.probe_points.size() == k.probe_names.size(),
        "case key 'output.probe_points': {} points for {} names in output.probe_names", k.probe_points.size(),
        k.probe_names.size());
  validate_points("probe", k.probe_names, {{"probe_points", &k.probe_points}}, k);
  k.probes.clear();
  for (std::size_t n = 0; n < k.probe_names.size(); ++n)
    k.probes.push_back({k.probe_names[n], k.probe_points[n][0], k.probe_points[n][1], k.probe_points[n][2]});
  const std::size_t lines = k.line_names.size();
  check(k.line_from.size() == lines && k.line_to.size() == lines && k.line_points.size() == lines,
        "case keys 'output.line_from', 'output.line_to', 'output.line_points' must have one entry per name in "
        "output.line_names ({}), they have {}, {}, {}", lines, k.line_from.size(), k.line_to.size(),
        k.line_points.size());
  validate_points("line", k.line_names, {{"line_from", &k.line_from}, {"line_to", &k.line_to}}, k);
  k.lines.clear();
  for (std::size_t n = 0; n < lines; ++n) {
    check(k.line_points[n] >= 2, "case key 'output.line_points': line \"{}\" needs at least 2 points, got {}",
          k.line_names[n], k.line_points[n]);
    k.lines.push_back({k.line_names[n], k.line_from[n], k.line_to[n], k.line_points[n]});
  }
}

/// \brief A fixed step (time.dt > 0) must be within the stability limit of the flow at the
/// start: dt (Σ_d U_d / Δx_d + 2 ν Σ_d 1/Δx_d²) <= 1 on the finest cells, the CFL number the
/// solver's adaptive step and history.csv's cfl column use (LesSolver::max_stable_dt), with
/// U_d the largest speed along d the case sets: the initial field, the velocities of the
/// dirichlet faces and moving walls, the bodies' velocities (the eddy viscosity, not known
/// yet, is left out). A flow that speeds up later is the run's to watch (exit code 2).
inline void validate_fixed_dt(const FlowCase& k) {
  if (k.dt <= 0.0) return;
  std::array<double, 3> u{0.0, 0.0, 0.0};
  const auto at_least = [&](int d, double x) { u[static_cast<std::size_t>(d)] = std::max(u[static_cast<std::size_t>(d)], std::abs(x)); };
  for (int d = 0; d < 3; ++d) {
    const auto i = static_cast<std::size_t>(d);
    if (k.initial == InitialKind::uniform) at_least(d, k.initial_velocity[i]);
    if (k.initial == InitialKind::taylor_green && d < 2) at_least(d, 1.0);
    for (int f = 0; f < 6; ++f) {
      const flow::FaceKind kind = k.boundary.kind(f);
      if (kind == flow::FaceKind::dirichlet)
        at_least(d, k.inflow_kind == InflowKind::taylor_green ? (d < 2 ? 1.0 : 0.0) : k.faces[static_cast<std::size_t>(f)].velocity[i]);
      if (kind == flow::FaceKind::no_slip) at_least(d, k.faces[static_cast<std::size_t>(f)].velocity[i]);
    }
    for (const BodySpec& b : k.bodies) at_least(d, b.velocity[i]);
  }
  double rate = 0.0;
  std::array<double, 3> h{};
  for (int d = 0; d < 3; ++d) {
    const auto i = static_cast<std::size_t>(d);
    h[i] = k.axis(d).min_width();
    rate += u[i] / h[i] + 2.0 * k.nu / (h[i] * h[i]);
  }
  if (rate <= 0.0) return;
  check(k.dt * rate <= 1.0,
        "case key 'time.dt' = {} s is above the stability limit of the flow at the start: on the finest cells ({:.3g} x "
        "{:.3g} x {:.3g} m), with speeds up to ({:.3g}, {:.3g}, {:.3g}) m/s and flow.nu = {} m^2/s, its CFL number is "
        "{:.3g}; time.dt must be at most {:.3g} s (or 0: from time.cfl)",
        k.dt, h[0], h[1], h[2], u[0], u[1], u[2], k.nu, k.dt * rate, 1.0 / rate);
}

} // namespace detail

/// The embedded default flow case: every key of the schema with its default (a closed box
/// at rest; a case file sets what it changes).
inline std::string default_flow_case_toml() {
  FlowCase d;
  std::vector<io::SchemaLine> lines;
  // First, so that it sits before the first [table]: the [[body]] tables (flow_case_body.hpp),
  // whose keys are checked by read_body_specs, not by the default.
  lines.push_back({"body", "[]", "immersed bodies: [[body]] tables (docs/cases.md, \"Bodies\")"});
  for (const detail::FlowField& f : detail::flow_fields(d)) lines.push_back({f.key, detail::flow_toml_value(f), f.comment});
  return io::schema_toml("crosswind flow case (crosswind_case). SI units; docs/cases.md describes every key.", lines);
}

/// \brief Reads a CaseConfig built on default_flow_case_toml() into a FlowCase and
/// validates it; every error names the key.
inline FlowCase read_flow_case(const io::CaseConfig& c) {
  using detail::check;
  using detail::choose;
  FlowCase k;
  const io::CaseNode& table = c.root();
  for (const detail::FlowField& f : detail::flow_fields(k)) detail::read_flow_field(c, table, f);

  k.convection = static_cast<ConvectionKind>(
      choose("scheme.convection", k.convection_name, {"central2", "upwind1", "blended", "kawamura_kuwahara3", "zoned"}));
  k.sgs = static_cast<SgsKind>(choose("scheme.sgs", k.sgs_name, {"none", "smagorinsky", "smagorinsky_van_driest", "wale"}));
  k.inflow_kind = static_cast<InflowKind>(choose("inflow.kind", k.inflow_name, {"uniform", "taylor_green"}));
  k.initial = static_cast<InitialKind>(choose("initial.kind", k.initial_name, {"zero", "uniform", "taylor_green"}));
  {
    static const poisson::Smoother smoothers[] = {poisson::Smoother::automatic, poisson::Smoother::line,
                                                  poisson::Smoother::point};
    k.poisson.multigrid.smoother = smoothers[choose("poisson.smoother", k.smoother_name, {"automatic", "line", "point"})];
  }

  detail::validate_grid(k);
  detail::validate_boundary(k);

  check(std::isfinite(k.nu) && k.nu >= 0.0, "case key 'flow.nu' must be finite and >= 0, got {}", k.nu);
  check(k.upwind_share >= 0.0 && k.upwind_share <= 1.0, "case key 'scheme.upwind_share' must be in [0, 1], got {}",
        k.upwind_share);
  for (int d = 0; d < 3; ++d)
    check(std::isfinite(k.zone_lo[d]) && std::isfinite(k.zone_hi[d]) && k.zone_lo[d] <= k.zone_hi[d],
          "case key 'scheme.zone_hi' must not be below 'scheme.zone_lo' (axis {}: {} < {})", "xyz"[d], k.zone_hi[d],
          k.zone_lo[d]);
  check(k.cs > 0.0, "case key 'scheme.cs' must be positive, got {}", k.cs);
  check(k.cw > 0.0, "case key 'scheme.cw' must be positive, got {}", k.cw);
  check(k.a_plus > 0.0, "case key 'scheme.a_plus' must be positive, got {}", k.a_plus);
  check(k.sgs != SgsKind::smagorinsky_van_driest || k.nu > 0.0,
        "case key 'flow.nu' must be positive for scheme.sgs = \"smagorinsky_van_driest\" (y+ divides by it)");
  for (double x : k.initial_velocity) check(std::isfinite(x), "case key 'initial.velocity' must be finite");

  check(std::isfinite(k.t_end) && k.t_end > 0.0, "case key 'time.t_end' must be positive, got {}", k.t_end);
  check(std::isfinite(k.dt) && k.dt >= 0.0, "case key 'time.dt' must be >= 0 (0: from time.cfl), got {}", k.dt);
  check(k.dt > 0.0 || (std::isfinite(k.cfl) && k.cfl > 0.0),
        "case key 'time.cfl' must be positive when time.dt is 0, got {}", k.cfl);
  check(k.max_dt >= 0.0, "case key 'time.max_dt' must be >= 0 (0: no bound), got {}", k.max_dt);
  check(std::isfinite(k.cfl_limit) && k.cfl_limit > 0.0, "case key 'time.cfl_limit' must be positive, got {}",
        k.cfl_limit);
  check(k.max_steps >= 0, "case key 'time.max_steps' must be >= 0 (0: no limit), got {}", k.max_steps);
  check(k.steady_tolerance >= 0.0, "case key 'time.steady_tolerance' must be >= 0 (0: off), got {}", k.steady_tolerance);
  check(k.steady_check_interval > 0.0, "case key 'time.steady_check_interval' must be positive, got {}",
        k.steady_check_interval);

  check(k.poisson.relative_tolerance > 0.0 && k.poisson.relative_tolerance < 1.0,
        "case key 'poisson.relative_tolerance' must be in (0, 1), got {}", k.poisson.relative_tolerance);
  check(k.poisson.max_iterations >= 1, "case key 'poisson.max_iterations' must be >= 1, got {}",
        k.poisson.max_iterations);

  detail::validate_output(k);
  k.bodies = read_body_specs(table.get("body"), c.base_dir());
  detail::validate_fixed_dt(k);
  return k;
}

} // namespace crosswind::coupling
