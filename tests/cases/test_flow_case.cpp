// The flow case file (coupling/flow_case.hpp): the embedded default reads back, every
// example case parses, the names resolve to the right types and conditions, and bad keys
// and values stop with one message that names the key.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/io/case_config.hpp>

using namespace crosswind;
using coupling::FlowCase;

namespace {

FlowCase read(const std::vector<std::string>& sets, const std::string& file = "") {
  io::CaseConfig c(coupling::default_flow_case_toml());
  if (!file.empty()) c.merge_file(file);
  for (const auto& s : sets) c.set(s);
  return coupling::read_flow_case(c);
}

// The message of the error that reading the case with `sets` raises ("" when none).
std::string error_of(const std::vector<std::string>& sets) {
  try {
    read(sets);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Reading the case with `sets` must fail with a message containing `text`.
void expect_error(const std::vector<std::string>& sets, const std::string& text) {
  const std::string message = error_of(sets);
  EXPECT_NE(message.find(text), std::string::npos) << "expected '" << text << "'\n     got '" << message << "'";
}

} // namespace

TEST(FlowCase, DefaultReadsBackAndDumpRereads) {
  const FlowCase k = read({});
  EXPECT_EQ(k.axes[0].cells, 32);
  EXPECT_EQ(k.convection, coupling::ConvectionKind::central2);
  EXPECT_EQ(k.sgs, coupling::SgsKind::none);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(k.boundary.kind(f), flow::FaceKind::no_slip);
  // The resolved configuration is a complete case file that reads to the same dump.
  io::CaseConfig c(coupling::default_flow_case_toml());
  c.set("scheme.convection=blended");
  c.set("output.probe_names=[\"a\", \"b\"]");
  c.set("output.probe_points=[[0.1, 0.2, 0.3], [0.5, 0.5, 0.5]]");
  const std::string dump = c.dump();
  io::CaseConfig again(coupling::default_flow_case_toml());
  again.merge_text(dump, "dump");
  EXPECT_EQ(again.dump(), dump);
  const FlowCase r = coupling::read_flow_case(again);
  ASSERT_EQ(r.probes.size(), 2u);
  EXPECT_EQ(r.probes[1].name, "b");
  EXPECT_DOUBLE_EQ(r.probes[0].z, 0.3);
}

TEST(FlowCase, EveryExampleCaseParses) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CROSSWIND_CASES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(read({}, entry.path().string()));
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(FlowCase, ExampleCasesResolve) {
  const std::string dir = CROSSWIND_CASES_DIR;
  const FlowCase cavity = read({}, dir + "/cavity_re1000.toml");
  EXPECT_DOUBLE_EQ(cavity.nu, 0.001);
  EXPECT_EQ(cavity.boundary.kind(3), flow::FaceKind::no_slip);
  EXPECT_EQ(cavity.boundary.faces[3].wall_velocity[0], 1.0);
  EXPECT_EQ(cavity.boundary.kind(4), flow::FaceKind::periodic);
  EXPECT_EQ(cavity.lines.size(), 2u);
  EXPECT_EQ(cavity.lines[0].points, 129);
  EXPECT_GT(cavity.steady_tolerance, 0.0);
  EXPECT_FALSE(cavity.has_exact_solution());

  const FlowCase walls = read({}, dir + "/taylor_green_walls.toml");
  EXPECT_TRUE(walls.has_exact_solution());
  EXPECT_EQ(walls.boundary.kind(0), flow::FaceKind::dirichlet);
  EXPECT_EQ(walls.inflow().kind, coupling::InflowKind::taylor_green);
  const FlowCase periodic = read({}, dir + "/taylor_green_periodic.toml");
  EXPECT_TRUE(periodic.has_exact_solution());
  const auto grid = periodic.make_grid();
  EXPECT_TRUE(grid.periodic(0) && grid.periodic(1) && grid.periodic(2));
}

TEST(FlowCase, SchemesAndStretchingResolve) {
  const FlowCase kk = read({"scheme.convection=kawamura_kuwahara3", "scheme.sgs=smagorinsky_van_driest"});
  EXPECT_EQ(kk.ghosts(), 2);
  EXPECT_EQ(kk.sgs, coupling::SgsKind::smagorinsky_van_driest);
  const FlowCase zoned = read({"scheme.convection=zoned", "scheme.zone_hi=[0.3, 1.0, 1.0]"});
  EXPECT_EQ(zoned.convection, coupling::ConvectionKind::zoned);
  EXPECT_EQ(zoned.ghosts(), 2);
  EXPECT_DOUBLE_EQ(zoned.zone_hi[0], 0.3);
  const FlowCase nodes = read({"grid.x.stretching=nodes", "grid.x.nodes=[0.0, 0.1, 0.3, 0.6, 1.0]"});
  EXPECT_EQ(nodes.axis(0).cells(), 4);
  EXPECT_DOUBLE_EQ(nodes.axis(0).node(2), 0.3);
  const FlowCase clustered =
      read({"grid.y.stretching=clustered", "grid.y.band_lo=0.4", "grid.y.band_hi=0.6", "grid.y.ratio=4.0"});
  const grid::Axis y = clustered.axis(1);
  EXPECT_LT(y.width(16), y.width(0) / 2.0);  // finer in the band
  const FlowCase inflow = read({"boundary.x_lo.kind=dirichlet", "boundary.x_lo.velocity=[2.0, 0.5, 0.0]"});
  EXPECT_EQ(inflow.inflow().velocity(0, 0, 0.0, 0.0, 0.5, 0.5), 2.0);
  EXPECT_EQ(inflow.inflow().velocity(0, 1, 0.0, 0.0, 0.5, 0.5), 0.5);
}

TEST(FlowCase, BadKeysAndValuesNameTheKey) {
  expect_error({"grid.x.cell=4"}, "unknown case key 'grid.x.cell'");
  expect_error({"flow.nu=\"thin\""}, "case key 'flow.nu' must be like its default");
  expect_error({"grid.y.cells=-8"}, "case key 'grid.y.cells': the central2 scheme needs at least 2 cells");
  expect_error({"scheme.convection=kawamura_kuwahara3", "grid.z.cells=3"},
               "case key 'grid.z.cells': the kawamura_kuwahara3 scheme needs at least 4 cells along each axis (2 ghost "
               "layers at each end), got 3");
  expect_error({"scheme.convection=quick"},
               "case key 'scheme.convection': unknown value \"quick\" (expected \"central2\", \"upwind1\", \"blended\", "
               "\"kawamura_kuwahara3\" or \"zoned\")");
  expect_error({"scheme.convection=zoned", "scheme.zone_lo=[0.5, 0.0, 0.0]", "scheme.zone_hi=[0.2, 1.0, 1.0]"},
               "case key 'scheme.zone_hi' must not be below 'scheme.zone_lo' (axis x: 0.2 < 0.5)");
  expect_error({"scheme.sgs=dynamic"}, "case key 'scheme.sgs': unknown value \"dynamic\" (expected \"none\", "
                                       "\"smagorinsky\", \"smagorinsky_van_driest\" or \"wale\")");
  expect_error({"initial.kind=vortex"}, "case key 'initial.kind': unknown value \"vortex\" (expected \"zero\", "
                                        "\"uniform\" or \"taylor_green\")");
  expect_error({"inflow.kind=gust"}, "case key 'inflow.kind': unknown value \"gust\"");
  expect_error({"boundary.y_hi.kind=wall"}, "case key 'boundary.y_hi.kind': unknown value \"wall\" (expected \"auto\", "
                                            "\"periodic\", \"no_slip\", \"free_slip\", \"dirichlet\" or \"outflow\")");
  expect_error({"grid.x.stretching=tanh"}, "case key 'grid.x.stretching': unknown value \"tanh\"");
  expect_error({"poisson.smoother=jacobi"}, "case key 'poisson.smoother': unknown value \"jacobi\"");
  expect_error({"output.vtk_precision=float16"}, "case key 'output.vtk_precision'");
  expect_error({"boundary.x_lo.kind=periodic"}, "case key 'boundary.x_lo.kind': periodic on one side only");
  expect_error({"boundary.x_lo.kind=periodic", "boundary.x_hi.kind=periodic"},
               "case key 'boundary.x_lo.kind' is \"periodic\", but grid.x.periodic is false");
  expect_error({"grid.z.periodic=true", "boundary.z_hi.kind=free_slip"},
               "case key 'boundary.z_hi.kind' is \"free_slip\", but grid.z.periodic is true");
  expect_error({"boundary.y_lo.velocity=[0.0, 1.0, 0.0]"},
               "case key 'boundary.y_lo.velocity': a no_slip wall moves within its plane, its v component must be 0");
  expect_error({"domain.hi=[1.0, -1.0, 1.0]"}, "case key 'domain.hi': the y extent [0, -1] is empty");
  expect_error({"domain.lo=[0.0, 0.0]"}, "case key 'domain.lo': the value must be a point [x, y, z]");
  expect_error({"time.t_end=0.0"}, "case key 'time.t_end' must be positive, got 0");
  expect_error({"time.t_end=-1.0"}, "case key 'time.t_end' must be positive, got -1");
  expect_error({"time.cfl=0.0"}, "case key 'time.cfl' must be positive when time.dt is 0");
  expect_error({"time.dt=-0.1"}, "case key 'time.dt' must be >= 0");
  expect_error({"flow.nu=-1.0"}, "case key 'flow.nu' must be finite and >= 0");
  expect_error({"scheme.upwind_share=1.5"}, "case key 'scheme.upwind_share' must be in [0, 1]");
  expect_error({"poisson.relative_tolerance=0.0"}, "case key 'poisson.relative_tolerance' must be in (0, 1)");
  expect_error({"poisson.max_iterations=0"}, "case key 'poisson.max_iterations' must be >= 1");
  expect_error({"grid.x.stretching=nodes", "grid.x.nodes=[0.0, 0.5, 0.4, 1.0]"},
               "case key 'grid.x.nodes': node 2 (0.4) does not exceed node 1 (0.5)");
  expect_error({"grid.x.stretching=nodes", "grid.x.nodes=[0.0, 0.5, 0.9]"},
               "case key 'grid.x.nodes': the nodes must run from domain.lo (0) to domain.hi (1)");
  expect_error({"grid.x.stretching=clustered", "grid.x.band_lo=0.6", "grid.x.band_hi=0.4"},
               "case key 'grid.x.band_hi': the band [0.6, 0.4] is empty");
  expect_error({"output.probe_names=[\"a\"]"}, "case key 'output.probe_points': 0 points for 1 names");
  expect_error({"output.probe_names=[\"a\"]", "output.probe_points=[[0.5, 2.0, 0.5]]"},
               "case key 'output.probe_points': probe \"a\" lies outside the box (y = 2 is not in [0, 1])");
  expect_error({"output.probe_names=[\"a b\"]", "output.probe_points=[[0.5, 0.5, 0.5]]"},
               "case key 'output.probe_names': name \"a b\" must be letters");
  expect_error({"output.probe_names=[\"a\", \"a\"]", "output.probe_points=[[0.5, 0.5, 0.5], [0.1, 0.1, 0.1]]"},
               "case key 'output.probe_names': \"a\" appears twice");
  expect_error({"output.probe_names=[1]"}, "case key 'output.probe_names' must hold strings only");
  expect_error({"output.line_names=[\"l\"]", "output.line_from=[[0.0, 0.0, 0.0]]", "output.line_to=[[1.0, 1.0, 1.0]]"},
               "must have one entry per name in output.line_names (1), they have 1, 1, 0");
  expect_error({"output.line_names=[\"l\"]", "output.line_from=[[0.0, 0.0, 0.0]]", "output.line_to=[[1.0, 1.0, 1.5]]",
                "output.line_points=[5]"},
               "case key 'output.line_to': line \"l\" lies outside the box");
  expect_error({"output.line_names=[\"l\"]", "output.line_from=[[0.0, 0.0, 0.0]]", "output.line_to=[[1.0, 1.0, 1.0]]",
                "output.line_points=[1]"},
               "case key 'output.line_points': line \"l\" needs at least 2 points, got 1");
  expect_error({"output.history_interval=0"}, "case key 'output.history_interval' must be >= 1");
  expect_error({"scheme.sgs=smagorinsky_van_driest", "flow.nu=0.0"}, "case key 'flow.nu' must be positive for");
}

// [[body]] tables (coupling/flow_case_body.hpp): read from a case text, every key checked.
namespace {

FlowCase read_text(const std::string& text) {
  io::CaseConfig c(coupling::default_flow_case_toml());
  c.merge_text(text, "bodies.toml");
  return coupling::read_flow_case(c);
}

std::string body_error(const std::string& body_table) {
  try {
    read_text("[[body]]\n" + body_table);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expect_body_error(const std::string& body_table, const std::string& text) {
  const std::string message = body_error(body_table);
  EXPECT_NE(message.find(text), std::string::npos) << "expected '" << text << "'\n     got '" << message << "'";
}

} // namespace

TEST(FlowCaseBodies, CylinderCaseReadsItsBody) {
  const FlowCase k = read({}, std::string(CROSSWIND_CASES_DIR) + "/cylinder_re40.toml");
  ASSERT_EQ(k.bodies.size(), 1u);
  const coupling::BodySpec& b = k.bodies[0];
  EXPECT_EQ(b.name, "cyl");
  EXPECT_EQ(b.kind, coupling::BodyKind::cylinder);
  EXPECT_EQ(b.axis, 2);
  EXPECT_DOUBLE_EQ(b.radius, 0.5);
  EXPECT_DOUBLE_EQ(b.length, 4.0);
  EXPECT_DOUBLE_EQ(b.reference_area, 2.0);
  EXPECT_FALSE(b.moving());
  // Cell size 0.05 at the body, multiples of 16 cells.
  const auto ax = k.axis(0), ay = k.axis(1);
  for (int i = 0; i < ax.cells(); ++i) {
    if (ax.node(i + 1) > -0.5 && ax.node(i) < 0.5) {
      EXPECT_LE(ax.width(i), 0.05 * 1.0001);
    }
  }
  for (int j = 0; j < ay.cells(); ++j) {
    if (ay.node(j + 1) > -0.5 && ay.node(j) < 0.5) {
      EXPECT_LE(ay.width(j), 0.05 * 1.0001);
    }
  }
  EXPECT_EQ(ax.cells() % 16, 0);
  EXPECT_EQ(ay.cells() % 16, 0);
  // The one body type: the cylinder's distance, in its own frame.
  const coupling::CaseBody cb = coupling::make_case_body(b);
  EXPECT_NEAR(cb.distance(1.0, 0.0, 0.3), 0.5, 1e-12);
  EXPECT_NEAR(cb.distance(0.0, 0.0, 0.0), -0.5, 1e-12);
}

TEST(FlowCaseBodies, EveryKindAndTheDumpRereads) {
  const std::string text = R"(
[[body]]
name = "ball"
kind = "sphere"
radius = 0.25
position = [0.5, 0.5, 0.5]
velocity = [0.1, 0.0, 0.0]
[[body]]
name = "brick"
kind = "box"
size = [0.2, 0.1, 0.3]
yaw_deg = 30.0
yaw_rate = 0.5
[[body]]
name = "lorry"
kind = "truck"
length = 10.0
wheels = true
moment_centre = [-5.0, 0.0, 0.0]
)";
  const FlowCase k = read_text(text);
  ASSERT_EQ(k.bodies.size(), 3u);
  EXPECT_EQ(k.bodies[0].kind, coupling::BodyKind::sphere);
  EXPECT_TRUE(k.bodies[0].moving());
  EXPECT_EQ(k.bodies[1].kind, coupling::BodyKind::box);
  EXPECT_DOUBLE_EQ(k.bodies[1].size[2], 0.3);
  EXPECT_TRUE(k.bodies[1].moving());
  EXPECT_EQ(k.bodies[2].kind, coupling::BodyKind::truck);
  EXPECT_DOUBLE_EQ(k.bodies[2].truck.length, 10.0);
  EXPECT_DOUBLE_EQ(k.bodies[2].truck.width, body::TruckGeometry{}.width);  // its default
  EXPECT_TRUE(k.bodies[2].truck.wheels);
  EXPECT_NEAR(coupling::make_case_body(k.bodies[0]).distance(0.25, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(coupling::make_case_body(k.bodies[1]).distance(0.0, 0.0, 0.2), 0.05, 1e-12);
  // The motion: the pose at t, the rigid velocity.
  const ibm::RigidMotion m = coupling::body_motion(k.bodies[1], 2.0);
  EXPECT_NEAR(m.placement.yaw, 30.0 * 3.14159265358979323846 / 180.0 + 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.angular_velocity.z, 0.5);
  // The resolved configuration (bodies as inline tables) reads back to the same bodies.
  io::CaseConfig c(coupling::default_flow_case_toml());
  c.merge_text(text, "bodies.toml");
  io::CaseConfig again(coupling::default_flow_case_toml());
  again.merge_text(c.dump(), "dump");
  EXPECT_EQ(again.dump(), c.dump());
  const FlowCase r = coupling::read_flow_case(again);
  ASSERT_EQ(r.bodies.size(), 3u);
  EXPECT_EQ(r.bodies[2].name, "lorry");
  // --set takes an inline array of tables too.
  io::CaseConfig s(coupling::default_flow_case_toml());
  s.set("body=[{name = \"b\", kind = \"sphere\", radius = 0.1}]");
  EXPECT_EQ(coupling::read_flow_case(s).bodies.at(0).radius, 0.1);
}

TEST(FlowCaseBodies, BadBodiesNameTheBodyAndTheKey) {
  expect_body_error("name = \"wing\"\nkind = \"aerofoil\"\n",
                    "body[0] 'wing': unknown kind \"aerofoil\" (expected \"sphere\", \"box\", \"cylinder\", \"truck\" or \"stl\")");
  expect_body_error("name = \"wing\"\nkind = \"sphere\"\nradius = -1\n", "body[0] 'wing': radius must be > 0, got -1");
  expect_body_error("name = \"c\"\nkind = \"cylinder\"\nlength = 0.0\n", "body[0] 'c': length must be > 0, got 0");
  expect_body_error("name = \"c\"\nkind = \"cylinder\"\naxis = \"w\"\n", "body[0] 'c': axis must be \"x\", \"y\" or \"z\", got \"w\"");
  expect_body_error("name = \"hull\"\nkind = \"stl\"\npath = \"no_such_hull.stl\"\n",
                    "body[0] 'hull': cannot read the STL file './no_such_hull.stl' (path \"no_such_hull.stl\"");
  expect_body_error("name = \"hull\"\nkind = \"stl\"\n", "body[0] 'hull': path is required for kind \"stl\"");
  expect_body_error("name = \"b\"\nkind = \"sphere\"\nposition = \"here\"\n",
                    "body[0] 'b': position must be a point [x, y, z], it is the string \"here\"");
  expect_body_error("name = \"b\"\nkind = \"sphere\"\nposition = [1.0, \"a\", 0.0]\n",
                    "body[0] 'b': position must hold numbers, entry 1 is the string \"a\"");
  expect_body_error("name = \"b\"\nkind = \"sphere\"\nraduis = 0.5\n",
                    "body[0] 'b': unknown key 'raduis' (did you mean 'radius'?)");
  expect_body_error("name = \"b\"\nkind = \"sphere\"\nsize = [1.0, 1.0, 1.0]\n",
                    "body[0] 'b': key 'size' does not apply to kind \"sphere\"");
  expect_body_error("kind = \"sphere\"\n", "body[0]: name is required");
  expect_body_error("name = \"a b\"\nkind = \"sphere\"\n", "body[0] 'a b': name must be letters, digits, _ . or -");
  expect_body_error("name = \"b\"\nkind = \"sphere\"\ndensity = 0.0\n", "body[0] 'b': density must be > 0, got 0");
  expect_body_error("name = \"b\"\nkind = \"sphere\"\nyaw_deg = \"ten\"\n", "body[0] 'b': yaw_deg must be a number");
  expect_body_error("name = \"t\"\nkind = \"truck\"\nground_clearance = 2.0\n",
                    "body[0] 't': truck: ground_clearance 2 m must lie between 0 and container_floor");
  const std::string twice = [] {
    try {
      read_text("[[body]]\nname = \"b\"\nkind = \"sphere\"\n[[body]]\nname = \"b\"\nkind = \"box\"\n");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(twice.find("body[1] 'b': the name appears twice"), std::string::npos) << twice;
}
