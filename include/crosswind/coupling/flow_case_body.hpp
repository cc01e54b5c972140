#pragma once
/// \file flow_case_body.hpp
/// \brief The `[[body]]` tables of a flow case: their schema (one field table, as for the
/// rest of the case), the typed `BodySpec`, its validation, and `CaseBody`, the one body type
/// every kind becomes.
///
/// A `[[body]]` table is not in the embedded default (its number is the user's), so
/// CaseConfig cannot check its keys; `read_body_specs` does, against `body_fields`: every
/// key names the kinds it belongs to, a key of another kind or an unknown key is an error
/// (with the nearest key as a suggestion), a value of the wrong type names the key and the
/// body. docs/cases.md, "Bodies", lists the keys.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include <crosswind/body/box.hpp>
#include <crosswind/body/cylinder.hpp>
#include <crosswind/body/sphere.hpp>
#include <crosswind/body/surface_distance.hpp>
#include <crosswind/body/truck.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/ibm/rigid_motion.hpp>
#include <crosswind/io/case_config.hpp>
#include <crosswind/io/case_node.hpp>
#include <crosswind/io/probes.hpp>

namespace crosswind::coupling {

/// The kinds of body a case can name (`body.kind`).
enum class BodyKind { sphere, box, cylinder, truck, stl };

inline const std::vector<std::string>& body_kind_names() {
  static const std::vector<std::string> names{"sphere", "box", "cylinder", "truck", "stl"};
  return names;
}

/// One `[[body]]` table, typed. Shapes are in the body frame, centred on its origin
/// (sphere, box, cylinder), the truck in its own frame (body/truck.hpp: origin on the road
/// under the nose), an STL in the file's coordinates.
struct BodySpec {
  std::string name;                                  ///< names body_<name>.csv (required)
  std::string kind_name = "sphere";                  ///< see BodyKind
  double radius = 0.5;                               ///< sphere, cylinder [m]
  std::array<double, 3> size{1.0, 1.0, 1.0};         ///< box: lx, ly, lz [m]
  double length = 1.0;                               ///< cylinder: between the caps [m]
  std::string axis_name = "z";                       ///< cylinder: "x" | "y" | "z" (body frame)
  body::TruckGeometry truck{};                       ///< truck: its dimensions
  std::string path;                                  ///< stl: the file, relative to the case file's folder
  double band = 0.0;                                 ///< stl: narrow band [m]; 0: exact everywhere
  std::array<double, 3> position{0.0, 0.0, 0.0};     ///< body-frame origin in the grid at t = 0 [m]
  double yaw_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;  ///< orientation at t = 0 [deg]
  std::array<double, 3> velocity{0.0, 0.0, 0.0};     ///< of the origin, constant [m/s]
  double yaw_rate = 0.0;                             ///< about the grid z axis, constant [rad/s]
  std::array<double, 3> moment_centre{0.0, 0.0, 0.0};  ///< in the body frame [m]
  double density = 1.0;                              ///< fluid density [kg/m^3]
  double reference_area = 0.0;                       ///< for cx, cy, cz [m^2]; 0: no coefficients
  double reference_velocity = 1.0;                   ///< for cx, cy, cz [m/s]
  std::array<double, 3> region_lo{0.0, 0.0, 0.0};    ///< forcing box [m]; empty: the body's cells at t = 0
  std::array<double, 3> region_hi{0.0, 0.0, 0.0};
  int margin_cells = 3;                              ///< cells added around the forcing box

  // Resolved by read_body_specs:
  BodyKind kind = BodyKind::sphere;
  int axis = 2;
  std::string resolved_path;  ///< stl: `path` against the case file's folder

  bool moving() const { return velocity[0] != 0.0 || velocity[1] != 0.0 || velocity[2] != 0.0 || yaw_rate != 0.0; }
  bool has_coefficients() const { return reference_area > 0.0; }
};

/// \brief One body type for every kind, so that the forcing and the solver are compiled once:
/// the kind and each primitive's data; `distance` switches on the kind.
///
/// The switch runs only where the forcing refills its distances (ibm::DirectForcing::
/// fill_distances: once per step for a moving body, once for a fixed one) and in the wall
/// distance, never in the flow kernels, which read the stored distances. Trivially copyable;
/// an stl body's `surface` points into a TriangleSurface that must outlive it (the run keeps
/// it, flow_case_run.hpp).
struct CaseBody {
  BodyKind kind = BodyKind::sphere;
  body::Sphere sphere{};
  body::Box box{};
  body::Cylinder cylinder{};
  body::Truck truck{};
  body::SurfaceDistance surface{};

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    switch (kind) {
    case BodyKind::box: return box.distance(x, y, z);
    case BodyKind::cylinder: return cylinder.distance(x, y, z);
    case BodyKind::truck: return truck.distance(x, y, z);
    case BodyKind::stl: return surface.distance(x, y, z);
    case BodyKind::sphere: break;
    }
    return sphere.distance(x, y, z);
  }
};

namespace detail {

using BodyPoint = std::array<double, 3>;

/// One key of a `[[body]]` table: the kinds it belongs to (empty: every kind), the member it
/// fills and what it means.
struct BodyField {
  std::string key;
  std::vector<BodyKind> kinds;
  std::variant<double*, int*, bool*, std::string*, BodyPoint*> target;
  const char* comment;
  const char* unit;
};

/// Every key of a `[[body]]` table, in the order docs/cases.md lists them.
inline std::vector<BodyField> body_fields(BodySpec& b) {
  using K = BodyKind;
  const std::vector<K> all;
  return {
      {"name", all, &b.name, "names DIR/body_<name>.csv (letters, digits, _ . -); required", ""},
      {"kind", all, &b.kind_name, "\"sphere\" | \"box\" | \"cylinder\" | \"truck\" | \"stl\"", ""},
      {"radius", {K::sphere, K::cylinder}, &b.radius, "sphere, cylinder: radius", "m"},
      {"size", {K::box}, &b.size, "box: [lx, ly, lz], centred on the body origin", "m"},
      {"length", {K::cylinder}, &b.length, "cylinder: length between the caps, centred on the body origin", "m"},
      {"axis", {K::cylinder}, &b.axis_name, "cylinder: \"x\" | \"y\" | \"z\" (body frame)", ""},
      {"length", {K::truck}, &b.truck.length, "truck: overall length, nose to tail", "m"},
      {"width", {K::truck}, &b.truck.width, "truck: overall width", "m"},
      {"height", {K::truck}, &b.truck.height, "truck: road to the container roof", "m"},
      {"ground_clearance", {K::truck}, &b.truck.ground_clearance, "truck: road to the chassis underside", "m"},
      {"cab_length", {K::truck}, &b.truck.cab_length, "truck: nose to the back of the cab", "m"},
      {"cab_height", {K::truck}, &b.truck.cab_height, "truck: road to the cab roof", "m"},
      {"gap", {K::truck}, &b.truck.gap, "truck: cab to container gap", "m"},
      {"container_floor", {K::truck}, &b.truck.container_floor, "truck: road to the container underside", "m"},
      {"wheels", {K::truck}, &b.truck.wheels, "truck: add the six wheels", ""},
      {"path", {K::stl}, &b.path, "stl: the STL file (ASCII or binary), relative to the case file's folder", ""},
      {"band", {K::stl}, &b.band, "stl: narrow band of the distance; 0: exact everywhere", "m"},
      {"position", all, &b.position, "the body frame's origin in the grid at t = 0", "m"},
      {"yaw_deg", all, &b.yaw_deg, "yaw about z at t = 0", "deg"},
      {"pitch_deg", all, &b.pitch_deg, "pitch about y", "deg"},
      {"roll_deg", all, &b.roll_deg, "roll about x", "deg"},
      {"velocity", all, &b.velocity, "constant velocity of the origin: position += velocity dt each step", "m/s"},
      {"yaw_rate", all, &b.yaw_rate, "constant yaw rate: yaw += yaw_rate dt each step", "rad/s"},
      {"moment_centre", all, &b.moment_centre, "point the moment is taken about, in the body frame", "m"},
      {"density", all, &b.density, "fluid density: loads are density times the kinematic ones", "kg/m^3"},
      {"reference_area", all, &b.reference_area, "A_ref of cx, cy, cz = F / (0.5 rho U_ref^2 A_ref); 0: none", "m^2"},
      {"reference_velocity", all, &b.reference_velocity, "U_ref of the coefficients", "m/s"},
      {"region_lo", all, &b.region_lo, "low corner of the forcing box; region_hi <= region_lo: the body's cells at t = 0 "
                                        "(give it for a moving body)", "m"},
      {"region_hi", all, &b.region_hi, "high corner of the forcing box", "m"},
      {"margin_cells", all, &b.margin_cells, "cells added around the forcing box on each side (>= 1)", ""},
  };
}

/// Reads and checks one `[[body]]` table; `where` is "body[i]", `base_dir` the case file's folder.
inline BodySpec read_body_spec(const io::CaseNode& t, std::size_t index, const std::string& base_dir) {
  BodySpec b;
  std::string who = fmt::format("body[{}]", index);
  auto fail = [&](const std::string& what) { throw Error(fmt::format("{}: {}", who, what)); };
  if (const io::CaseNode* n = t.get("name")) {
    if (!n->is_string()) fail(fmt::format("name must be a string, it is {}", io::node_kind(*n)));
    b.name = n->string_value();
  }
  if (b.name.empty()) fail("name is required (it names body_<name>.csv)");
  who = fmt::format("body[{}] '{}'", index, b.name);
  if (!io::detail::valid_probe_name(b.name)) fail("name must be letters, digits, _ . or -");
  if (const io::CaseNode* n = t.get("kind")) {
    if (!n->is_string()) fail(fmt::format("kind must be a string, it is {}", io::node_kind(*n)));
    b.kind_name = n->string_value();
  } else {
    fail("kind is required (\"sphere\", \"box\", \"cylinder\", \"truck\" or \"stl\")");
  }
  const auto& kinds = body_kind_names();
  const auto it = std::find(kinds.begin(), kinds.end(), b.kind_name);
  if (it == kinds.end())
    fail(fmt::format("unknown kind \"{}\" (expected \"sphere\", \"box\", \"cylinder\", \"truck\" or \"stl\")", b.kind_name));
  b.kind = static_cast<BodyKind>(it - kinds.begin());

  const std::vector<BodyField> fields = body_fields(b);
  auto applies = [&](const BodyField& f) {
    return f.kinds.empty() || std::find(f.kinds.begin(), f.kinds.end(), b.kind) != f.kinds.end();
  };
  for (const io::CaseEntry& entry : t.entries()) {
    const std::string& key = entry.key;
    if (key == "name" || key == "kind") continue;
    const BodyField* field = nullptr;
    bool other_kind = false;
    for (const BodyField& f : fields) {
      if (f.key != key) continue;
      if (applies(f))
        field = &f;
      else
        other_kind = true;
    }
    if (field == nullptr) {
      if (other_kind) fail(fmt::format("key '{}' does not apply to kind \"{}\"", key, b.kind_name));
      std::vector<std::string> keys;
      for (const BodyField& f : fields)
        if (applies(f)) keys.push_back(f.key);
      fail(fmt::format("unknown key '{}'{}", key, io::did_you_mean(key, keys)));  // as for the case's keys
    }
    struct Reader {
      const io::CaseNode& n;
      const std::string& key;
      const std::function<void(const std::string&)>& fail;
      void operator()(double* x) const {
        if (!n.is_number()) fail(fmt::format("{} must be a number, it is {}", key, io::node_kind(n)));
        *x = io::node_number(n);
        if (!std::isfinite(*x)) fail(fmt::format("{} must be finite", key));
      }
      void operator()(int* x) const {
        const std::optional<int> i = io::node_int(n);
        if (!i) fail(fmt::format("{} must be an integer from {} to {}, it is {}", key, std::numeric_limits<int>::min(),
                                 std::numeric_limits<int>::max(), io::node_kind(n)));
        *x = *i;
      }
      void operator()(bool* x) const {
        if (!n.is_boolean()) fail(fmt::format("{} must be true or false, it is {}", key, io::node_kind(n)));
        *x = n.boolean_value();
      }
      void operator()(std::string* x) const {
        if (!n.is_string()) fail(fmt::format("{} must be a string, it is {}", key, io::node_kind(n)));
        *x = n.string_value();
      }
      void operator()(BodyPoint* p) const {
        const std::vector<io::CaseNode>* a = n.as_array();
        if (a == nullptr || a->size() != 3)
          fail(fmt::format("{} must be a point [x, y, z], it is {}", key, io::node_kind(n)));
        for (std::size_t i = 0; i < 3; ++i) {
          const io::CaseNode* e = &(*a)[i];
          if (!e->is_number()) fail(fmt::format("{} must hold numbers, entry {} is {}", key, i, io::node_kind(*e)));
          (*p)[i] = io::node_number(*e);
          if (!std::isfinite((*p)[i])) fail(fmt::format("{} must be finite", key));
        }
      }
    };
    const std::function<void(const std::string&)> f = fail;
    std::visit(Reader{entry.value, key, f}, field->target);
  }

  auto positive = [&](const char* key, double x) {
    if (!(x > 0.0)) fail(fmt::format("{} must be > 0, got {}", key, x));
  };
  switch (b.kind) {
  case BodyKind::sphere: positive("radius", b.radius); break;
  case BodyKind::box:
    for (int d = 0; d < 3; ++d)
      if (!(b.size[d] > 0.0)) fail(fmt::format("size must be > 0 on every axis, got [{}, {}, {}]", b.size[0], b.size[1], b.size[2]));
    break;
  case BodyKind::cylinder: {
    positive("radius", b.radius);
    positive("length", b.length);
    const std::vector<std::string> axes{"x", "y", "z"};
    const auto a = std::find(axes.begin(), axes.end(), b.axis_name);
    if (a == axes.end()) fail(fmt::format("axis must be \"x\", \"y\" or \"z\", got \"{}\"", b.axis_name));
    b.axis = static_cast<int>(a - axes.begin());
    break;
  }
  case BodyKind::truck:
    try {
      body::Truck check(b.truck);
      (void)check;
    } catch (const Error& e) {
      fail(e.what());
    }
    break;
  case BodyKind::stl: {
    if (b.path.empty()) fail("path is required for kind \"stl\"");
    if (!(b.band >= 0.0)) fail(fmt::format("band must be >= 0 (0: exact), got {}", b.band));
    b.resolved_path = b.path.front() == '/' ? b.path : base_dir + "/" + b.path;
    if (!std::filesystem::is_regular_file(b.resolved_path))
      fail(fmt::format("cannot read the STL file '{}' (path \"{}\", relative to the case file's folder)",
                       b.resolved_path, b.path));
    break;
  }
  }
  positive("density", b.density);
  if (!(b.reference_area >= 0.0)) fail(fmt::format("reference_area must be >= 0 (0: no coefficients), got {}", b.reference_area));
  if (b.reference_area > 0.0) positive("reference_velocity", b.reference_velocity);
  if (b.margin_cells < 1) fail(fmt::format("margin_cells must be >= 1, got {}", b.margin_cells));
  return b;
}

} // namespace detail

/// \brief The `[[body]]` tables of the resolved configuration `body` (an array, maybe
/// absent or empty), checked; errors name the body and the key.
inline std::vector<BodySpec> read_body_specs(const io::CaseNode* body, const std::string& base_dir) {
  std::vector<BodySpec> out;
  if (body == nullptr) return out;
  const std::vector<io::CaseNode>* a = body->as_array();
  if (a == nullptr) throw Error(fmt::format("case key 'body' must be an array of [[body]] tables, it is {}", io::node_kind(*body)));
  std::set<std::string> names;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const io::CaseNode* t = (*a)[i].is_table() ? &(*a)[i] : nullptr;
    if (t == nullptr) throw Error(fmt::format("body[{}] must be a table ([[body]])", i));
    out.push_back(detail::read_body_spec(*t, i, base_dir));
    if (!names.insert(out.back().name).second)
      throw Error(fmt::format("body[{}] '{}': the name appears twice", i, out.back().name));
  }
  return out;
}

/// The CaseBody of a spec, in its own frame; an stl body takes `surface` (the query view of
/// the TriangleSurface read from `spec.resolved_path`).
inline CaseBody make_case_body(const BodySpec& s, const body::SurfaceDistance& surface = {}) {
  CaseBody b;
  b.kind = s.kind;
  switch (s.kind) {
  case BodyKind::sphere: b.sphere = body::Sphere({0.0, 0.0, 0.0}, s.radius); break;
  case BodyKind::box: b.box = body::Box({0.0, 0.0, 0.0}, {0.5 * s.size[0], 0.5 * s.size[1], 0.5 * s.size[2]}); break;
  case BodyKind::cylinder: {
    body::Vec3 axis{s.axis == 0 ? 1.0 : 0.0, s.axis == 1 ? 1.0 : 0.0, s.axis == 2 ? 1.0 : 0.0};
    b.cylinder = body::Cylinder({0.0, 0.0, 0.0}, axis, s.radius, 0.5 * s.length);
    break;
  }
  case BodyKind::truck: b.truck = body::Truck(s.truck); break;
  case BodyKind::stl: b.surface = surface; break;
  }
  return b;
}

/// The pose and velocity of a body with constant velocity and yaw rate at time t [s].
inline ibm::RigidMotion body_motion(const BodySpec& s, double t) {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  ibm::RigidMotion m;
  m.placement.translation = {s.position[0] + s.velocity[0] * t, s.position[1] + s.velocity[1] * t,
                             s.position[2] + s.velocity[2] * t};
  m.placement.yaw = s.yaw_deg * deg + s.yaw_rate * t;
  m.placement.pitch = s.pitch_deg * deg;
  m.placement.roll = s.roll_deg * deg;
  m.velocity = {s.velocity[0], s.velocity[1], s.velocity[2]};
  m.angular_velocity = {0.0, 0.0, s.yaw_rate};
  return m;
}

} // namespace crosswind::coupling
