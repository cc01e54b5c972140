// The case runner end to end, through the executable: a small Taylor–Green vortex with
// Dirichlet faces (examples/cases/taylor_green_walls.toml at 16 cells) gives the same
// error against the exact solution as LesSolver set up by hand here, and a rerun from the
// case.toml the run wrote reproduces its history.csv to the last digit.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/taylor_green.hpp>
#include <crosswind/io/csv.hpp>
#include <report.hpp>

using namespace crosswind;

namespace {

const std::string out_dir = CROSSWIND_CASE_OUT;

// Runs crosswind_case with `args`, its output into <out_dir>/<log>.log; returns its exit code.
int run_case(const std::string& log, const std::string& args) {
  const std::string command =
      std::string("\"") + CROSSWIND_CASE_EXE + "\" " + args + " > \"" + out_dir + "/" + log + ".log\" 2>&1";
  std::filesystem::create_directories(out_dir);
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Errors {
  double velocity, pressure;
};

// RMS of u, v, w minus the exact field over every interior face point, and of p minus the
// exact pressure over the cells with both volume-weighted means removed.
template <class Solver>
Errors errors(const Solver& s, double nu) {
  const auto& grid = s.grid();
  const double t = s.time(), f = std::exp(-2 * nu * t);
  const int g = grid.ghosts();
  const auto &ax = grid.axis(0), &ay = grid.axis(1), &az = grid.axis(2);
  const auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().u);
  const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().v);
  const auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().w);
  const auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().p);
  const int nx = ax.cells(), ny = ay.cells(), nz = az.cells();
  double e = 0.0, count = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i <= nx; ++i, ++count)
        e += std::pow(u(i + g, j + g, k + g) - std::sin(ax.node(i)) * std::cos(ay.centre(j)) * f, 2);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i < nx; ++i, ++count)
        e += std::pow(v(i + g, j + g, k + g) + std::cos(ax.centre(i)) * std::sin(ay.node(j)) * f, 2);
  for (int k = 0; k <= nz; ++k)  // w = 0 exactly
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++count) e += std::pow(w(i + g, j + g, k + g), 2);
  auto exact_p = [&](int i, int j) { return 0.25 * (std::cos(2 * ax.centre(i)) + std::cos(2 * ay.centre(j))) * f * f; };
  double mn = 0.0, me = 0.0, vol = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double dv = ax.width(i) * ay.width(j) * az.width(k);
        mn += dv * p(i + g, j + g, k + g);
        me += dv * exact_p(i, j);
        vol += dv;
      }
  double ep = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) ep += std::pow((p(i + g, j + g, k + g) - mn / vol) - (exact_p(i, j) - me / vol), 2);
  return {std::sqrt(e / count), std::sqrt(ep / (nx * ny * nz))};
}

const char* small_walls =
    "--set grid.x.cells=16 --set grid.y.cells=16 --set \"domain.hi=[2.4, 1.7, 0.25]\" --set time.dt=0.025 "
    "--set time.t_end=0.25";

} // namespace

TEST(FlowCaseRunner, TaylorGreenWallsMatchesTheLibrarySolver) {
  const std::string dir = out_dir + "/tg_walls";
  ASSERT_EQ(run_case("tg_walls", std::string(CROSSWIND_CASES_DIR) + "/taylor_green_walls.toml --quiet --out \"" + dir + "\" " +
                     small_walls),
            0);
  const auto summary = io::CsvTable::read(dir + "/summary.csv");
  const double runner_u = summary.column("velocity_error").at(0);
  const double runner_p = summary.column("pressure_error").at(0);
  EXPECT_EQ(summary.column("steps").at(0), 10.0);

  // The library solver, set up by hand as the case file says.
  using Grid = grid::RectilinearGrid<>;
  const double nu = 0.01;
  const Grid grid({grid::Axis::uniform(0.4, 2.4, 16), grid::Axis::uniform(-0.3, 1.7, 16),
                   grid::Axis::uniform(0.0, 0.25, 2)},
                  1, {false, false, true});
  flow::LesParams params;
  params.nu = nu;
  params.poisson.relative_tolerance = 1e-10;
  // Every Dirichlet face gets the exact velocity (as in tests/les/test_les_boundaries.cpp).
  flow::LesSolver<flow::convection::Central2, flow::sgs::NoModel, flow::TaylorGreen> s(
      grid, flow::BoxBoundary::for_grid(grid, flow::FaceKind::dirichlet), params, {}, {}, flow::TaylorGreen{nu});
  s.set_velocity([](double x, double y, double) { return std::sin(x) * std::cos(y); },
                 [](double x, double y, double) { return -std::cos(x) * std::sin(y); },
                 [](double, double, double) { return 0.0; });
  s.set_pressure([](double x, double y, double) { return 0.25 * (std::cos(2 * x) + std::cos(2 * y)); });
  for (int m = 0; m < 10; ++m) s.step(0.025);
  const Errors lib = errors(s, nu);
  std::printf("[case] TG walls 16^2 to t = 0.25: runner velocity %.10e pressure %.10e; library %.10e %.10e\n", runner_u,
              runner_p, lib.velocity, lib.pressure);
  crosswind::test::report("case_runner_tg_walls_velocity_error", runner_u);
  crosswind::test::report("case_runner_tg_walls_pressure_error", runner_p);
  // summary.csv keeps 10 significant digits.
  EXPECT_NEAR(runner_u, lib.velocity, 1e-9 * lib.velocity);
  EXPECT_NEAR(runner_p, lib.pressure, 1e-9 * lib.pressure);
  // The 16-cell errors of this flow (measured 1.02e-4 and 6.86e-4; 32 cells give about a
  // quarter: second order).
  EXPECT_LT(lib.velocity, 1.5e-4);
  EXPECT_LT(lib.pressure, 1e-3);
}

// The CFL-adaptive step (time.dt = 0, the runner's default) against a reference solution.
// On the uniform periodic grid the discrete Taylor–Green mode is an exact solution of the
// semi-discrete equations: the central convective term of the mode is a discrete gradient
// that the projection removes, and its discrete Laplacian is λ = −2 · 2(1 − cos h)/h² times
// itself (LesViscousTerm.TaylorGreenIsDiscreteLaplacian). So its kinetic energy decays as
// exp(2 λ ν t) exactly in space, and the difference of history.csv's kinetic energy from
// that decay is the time integration's error alone. (Against the continuous solution the
// runner's error is the spatial one: summary.csv's 2.3e-5 does not move with dt.) The
// reference starts from the first row, after step 1, so it also needs no knowledge of
// how the energy is summed. AB2 with its forward-Euler start is second order globally;
// halving time.cfl halves every step of the adaptive sequence (the steps follow the
// slowly decaying speed), so the error must fall by 4: order within 1.8-2.2 as for the
// fixed-step tests (tests/les). Measured: 4.4e-8 at cfl 0.5 (steps up to 0.043 s),
// 1.1e-8 at 0.25, order 2.03.
TEST(FlowCaseRunner, CflAdaptiveTaylorGreenAgainstTheSemiDiscreteSolution) {
  const double nu = 0.01, h = 2 * M_PI / 32, lambda = -2 * (2 * (1 - std::cos(h)) / (h * h));
  double largest_step = 0.0;
  auto energy_error = [&](const std::string& name, const std::string& time_keys) {
    const std::string dir = out_dir + "/tg_" + name;
    EXPECT_EQ(run_case("tg_" + name, std::string(CROSSWIND_CASES_DIR) + "/taylor_green_periodic.toml --quiet --out \"" +
                                         dir + "\" " + time_keys),
              0);
    const auto history = io::CsvTable::read(dir + "/history.csv");
    const auto& t = history.column("t");
    const auto& ke = history.column("kinetic_energy");
    const auto& dt = history.column("dt");
    EXPECT_NEAR(t.back(), 1.0, 1e-12);
    largest_step = *std::max_element(dt.begin(), dt.end());
    const double error = ke.back() - ke.front() * std::exp(2 * lambda * nu * (t.back() - t.front()));
    std::printf("[case] TG periodic, %s: %zu steps of %.5f-%.5f s; kinetic energy %.10f, error against the "
                "semi-discrete solution %.4e\n",
                time_keys.c_str(), t.size(), *std::min_element(dt.begin(), dt.end()), largest_step, ke.back(), error);
    return error;
  };
  const double coarse = energy_error("cfl_0.5", "--set time.dt=0.0 --set time.cfl=0.5");
  const double coarse_step = largest_step;
  const double fine = energy_error("cfl_0.25", "--set time.dt=0.0 --set time.cfl=0.25");
  const double order = std::log2(std::abs(coarse / fine));
  crosswind::test::report("case_runner_tg_cfl_energy_error", coarse);
  crosswind::test::report("case_runner_tg_cfl_order", order);
  EXPECT_GE(order, 1.8);
  EXPECT_LE(order, 2.2);
  // And no larger than a fixed step as long as the adaptive run's longest, with 10 % for
  // the fixed run's different start (its first, forward-Euler step is longer).
  const double fixed = energy_error("fixed", "--set time.dt=" + std::to_string(coarse_step));
  EXPECT_LE(std::abs(coarse), 1.1 * std::abs(fixed));
}

TEST(FlowCaseRunner, RerunFromCaseTomlReproducesHistory) {
  const std::string first = out_dir + "/rerun_first", second = out_dir + "/rerun_second";
  ASSERT_EQ(run_case("rerun_first", std::string(CROSSWIND_CASES_DIR) + "/taylor_green_periodic.toml --quiet --out \"" + first +
                     "\" --set grid.x.cells=16 --set grid.y.cells=16 --set time.t_end=0.5 --set time.dt=0.0 "
                     "--set time.cfl=0.4 --set output.probe_interval=0.1"),
            0);
  ASSERT_EQ(run_case("rerun_second", "\"" + first + "/case.toml\" --quiet --out \"" + second + "\""), 0);
  const std::string a = slurp(first + "/history.csv"), b = slurp(second + "/history.csv");
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 5);
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(first + "/probes.csv"), slurp(second + "/probes.csv"));
}

// An immersed body through the runner: the Re 40 cylinder for a few steps writes
// body_cyl.csv, one finite row per step, the drag positive (the forcing stops the stream
// inside the cylinder on the first step, so fx > 0 from the start).
TEST(FlowCaseRunner, CylinderBodyWritesItsLoads) {
  const std::string dir = out_dir + "/cylinder";
  ASSERT_EQ(run_case("cylinder", std::string(CROSSWIND_CASES_DIR) + "/cylinder_re40.toml --quiet --out \"" + dir +
                                     "\" --set time.max_steps=4"),
            0)
      << slurp(out_dir + "/cylinder.log");
  const io::CsvTable t = io::CsvTable::read(dir + "/body_cyl.csv");  // every value finite, or it throws
  ASSERT_EQ(t.rows(), 4u);
  for (const char* c : {"t", "fx", "fy", "fz", "mx", "my", "mz", "cx", "cy", "cz"}) EXPECT_TRUE(t.has(c)) << c;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    EXPECT_GT(t.column("fx")[r], 0.0) << "row " << r;
    EXPECT_NEAR(t.column("cx")[r], t.column("fx")[r] / (0.5 * 1.0 * 1.0 * 2.0), 1e-6 * std::abs(t.column("fx")[r]));
  }
  EXPECT_GT(t.column("t")[0], 0.0);
  const std::string log = slurp(out_dir + "/cylinder.log");
  EXPECT_NE(log.find("body 'cyl': force ("), std::string::npos) << log;
}

// An stl body, its path relative to the case file's folder: a square prism (1 x 1, longer
// than the periodic z span, like the cylinder) written as ASCII STL next to a copy of the
// cylinder case whose [[body]] is replaced by it. (A body with faces across the periodic z
// span makes DirectForcing read p out of bounds at the w points: see the report.)
TEST(FlowCaseRunner, StlBodyRunsFromAPathBesideTheCase) {
  const std::string dir = out_dir + "/stl_case";
  std::filesystem::create_directories(dir);
  {
    std::ofstream stl(dir + "/cube.stl");
    stl << "solid cube\n";
    // Each face as two triangles, corners anticlockwise seen from outside.
    const double c[8][3] = {{-0.5, -0.5, -2.0}, {0.5, -0.5, -2.0}, {0.5, 0.5, -2.0}, {-0.5, 0.5, -2.0},
                            {-0.5, -0.5, 2.0},  {0.5, -0.5, 2.0},  {0.5, 0.5, 2.0},  {-0.5, 0.5, 2.0}};
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (const auto& q : quads)
      for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
        stl << "facet normal 0 0 0\nouter loop\n";
        for (int v : t) stl << "vertex " << c[v][0] << " " << c[v][1] << " " << c[v][2] << "\n";
        stl << "endloop\nendfacet\n";
      }
    stl << "endsolid cube\n";
  }
  std::string text = slurp(std::string(CROSSWIND_CASES_DIR) + "/cylinder_re40.toml");
  text = text.substr(0, text.find("[[body]]"));
  text += "[[body]]\nname = \"cube\"\nkind = \"stl\"\npath = \"cube.stl\"\nband = 0.5\n";
  {
    std::ofstream(dir + "/cube_case.toml") << text;
  }
  ASSERT_EQ(run_case("stl_case", "\"" + dir + "/cube_case.toml\" --quiet --out \"" + dir + "/out\" --set time.max_steps=3"), 0)
      << slurp(out_dir + "/stl_case.log");
  const io::CsvTable t = io::CsvTable::read(dir + "/out/body_cube.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_FALSE(t.has("cx"));
  for (std::size_t r = 0; r < t.rows(); ++r) EXPECT_GT(t.column("fx")[r], 0.0) << "row " << r;
}

// Two bodies, one forcing: a cylinder moving upstream and a box turning at a yaw rate, with
// the Van Driest model (the wall distance from the bodies, refreshed every step).
TEST(FlowCaseRunner, MovingBodiesWithWallDamping) {
  const std::string dir = out_dir + "/moving";
  const std::string bodies =
      "body=[{name = \"cyl\", kind = \"cylinder\", radius = 0.5, length = 4.0, velocity = [-1.0, 0.0, 0.0], "
      "region_lo = [-3.0, -2.0, -1.0], region_hi = [2.0, 2.0, 1.0], reference_area = 2.0}, "
      "{name = \"box2\", kind = \"box\", size = [0.5, 0.5, 4.0], position = [3.0, 0.0, 0.0], yaw_deg = 45.0, "
      "yaw_rate = 0.5, region_lo = [2.0, -1.5, -1.0], region_hi = [4.0, 1.5, 1.0]}]";
  ASSERT_EQ(run_case("moving", std::string(CROSSWIND_CASES_DIR) + "/cylinder_re40.toml --quiet --out \"" + dir +
                                   "\" --set time.max_steps=10 --set scheme.sgs=smagorinsky_van_driest --set '" +
                                   bodies + "'"),
            0)
      << slurp(out_dir + "/moving.log");
  const io::CsvTable cyl = io::CsvTable::read(dir + "/body_cyl.csv");
  const io::CsvTable box = io::CsvTable::read(dir + "/body_box2.csv");
  ASSERT_EQ(cyl.rows(), 10u);
  ASSERT_EQ(box.rows(), 10u);
  EXPECT_GT(cyl.column("fx").back(), 0.0);
  // The turning box feels a yaw moment.
  EXPECT_NE(box.column("mz").back(), 0.0);
}

// A body with a closed surface inside the domain gets the surface loads in its CSV and its
// surface pressure as .vtp at each snapshot, collected in body_<name>.pvd.
TEST(FlowCaseRunner, BodySurfacePressureAtSnapshots) {
  const std::string dir = out_dir + "/surface";
  const std::string body = "body=[{name = \"ball\", kind = \"sphere\", radius = 0.6, reference_area = 1.1}]";
  ASSERT_EQ(run_case("surface", std::string(CROSSWIND_CASES_DIR) + "/cylinder_re40.toml --quiet --out \"" + dir +
                                    "\" --set time.max_steps=3 --set output.vtk_interval=0.005 --set '" + body + "'"),
            0)
      << slurp(out_dir + "/surface.log");
  const io::CsvTable t = io::CsvTable::read(dir + "/body_ball.csv");
  ASSERT_EQ(t.rows(), 3u);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    EXPECT_TRUE(std::isfinite(t.column("fx_surface")[r])) << "row " << r;
    EXPECT_GT(t.column("fx_surface")[r], 0.0) << "row " << r;  // the stream pushes the ball downstream
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/body_ball.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/vtk/body_ball_000000.vtp"));
  const std::string vtp = slurp(dir + "/vtk/body_ball_000003.vtp");
  EXPECT_NE(vtp.find("Name=\"cp\""), std::string::npos);
  EXPECT_NE(vtp.find("Name=\"p\""), std::string::npos);
}
