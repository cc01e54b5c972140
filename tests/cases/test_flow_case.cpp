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
