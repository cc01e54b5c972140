// Probes: trilinear interpolation on the staggered grid reproduces linear (and trilinear)
// fields exactly on a stretched grid, near and on the boundaries too; bad probes are
// rejected naming the probe; the CSV time series has the documented columns and rows.

#include <crosswind/io/csv.hpp>
#include <crosswind/io/probes.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io_output_support.hpp"
#include "test_support.hpp"

using namespace crosswind;
using namespace crosswind::test::io;
using crosswind::test::contains;
using crosswind::test::error_of;

namespace {

// Linear in each coordinate: trilinear interpolation is exact for these (p also has an
// xyz term, which it reproduces as well).
const Fn fu = [](double x, double y, double z) { return 1.0 + 2.0 * x - 3.0 * y + 0.5 * z; };
const Fn fv = [](double x, double y, double z) { return -2.0 + 0.25 * x + y - z; };
const Fn fw = [](double x, double y, double z) { return 0.5 - x + 0.75 * y + 2.0 * z; };
const Fn fp = [](double x, double y, double z) { return 3.0 + x + 2.0 * y + 3.0 * z + 0.1 * x * y * z; };

// Stretched on all three axes, non-periodic: clustered x and z, uneven y.
Grid probe_grid(int ghosts) {
  using grid::Axis;
  return Grid({Axis::clustered(0.0, 4.0, 8, 1.5, 2.5, 4.0, 0.3), Axis::from_nodes({-1.0, -0.7, -0.2, 0.0, 0.6, 1.5, 2.0}),
               Axis::clustered(0.0, 2.0, 6, -0.5, 0.3, 5.0, 0.2)},
              ghosts, {false, false, false});
}

// Every point, ghosts included, set from the field's function at its coordinates (the
// ghost coordinates are the grid's mirrored ones): what linear boundary values would give.
grid::StaggeredFields<double> linear_fields(const Grid& grid, double scale = 1.0) {
  grid::StaggeredFields<double> f(grid);
  auto scaled = [scale](const Fn& fn) { return Fn([fn, scale](double x, double y, double z) { return scale * fn(x, y, z); }); };
  fill<grid::FaceX>(grid, f.u, scaled(fu));
  fill<grid::FaceY>(grid, f.v, scaled(fv));
  fill<grid::FaceZ>(grid, f.w, scaled(fw));
  fill<grid::Cell>(grid, f.p, scaled(fp));
  return f;
}

// Interior points, points within half a cell of every wall, on the walls, edges and
// corners, and on grid nodes and centres.
std::vector<io::Probe> probes_for(const Grid& grid) {
  const auto &ax = grid.axis(0), &ay = grid.axis(1), &az = grid.axis(2);
  std::vector<io::Probe> out{
      {"centre", 2.0, 0.5, 1.0},
      {"lo_corner", ax.lo(), ay.lo(), az.lo()},
      {"hi_corner", ax.hi(), ay.hi(), az.hi()},
      {"near_lo", ax.lo() + 0.25 * ax.width(0), ay.lo() + 0.1 * ay.width(0), az.lo() + 0.4 * az.width(0)},
      {"near_hi", ax.hi() - 0.3 * ax.width(ax.cells() - 1), ay.hi() - 0.05 * ay.width(ay.cells() - 1),
       az.hi() - 0.45 * az.width(az.cells() - 1)},
      {"on_x_wall", ax.lo(), 0.3, 1.7},
      {"on_z_top", 3.1, -0.9, az.hi()},
      {"node", ax.node(3), ay.node(2), az.node(4)},
      {"centre_of_cell", ax.centre(5), ay.centre(1), az.centre(2)},
  };
  for (int n = 0; n < 12; ++n) {
    const double s = 0.618034 * (n + 1);
    out.push_back({"p" + std::to_string(n), ax.lo() + ax.length() * (s - std::floor(s)),
                   ay.lo() + ay.length() * (1.7 * s - std::floor(1.7 * s)),
                   az.lo() + az.length() * (2.3 * s - std::floor(2.3 * s))});
  }
  return out;
}

void expect_exact(const std::vector<io::Probe>& probes, const std::vector<io::ProbeValues>& got, double scale) {
  ASSERT_EQ(got.size(), probes.size());
  for (std::size_t n = 0; n < probes.size(); ++n) {
    const auto& p = probes[n];
    const double want[4] = {scale * fu(p.x, p.y, p.z), scale * fv(p.x, p.y, p.z), scale * fw(p.x, p.y, p.z),
                            scale * fp(p.x, p.y, p.z)};
    const double have[4] = {got[n].u, got[n].v, got[n].w, got[n].p};
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(have[c], want[c], 1e-12 * std::max(1.0, std::abs(want[c])))
          << p.name << " (" << p.x << ", " << p.y << ", " << p.z << "), variable " << "uvwp"[c];
  }
}

} // namespace

TEST(Probes, LinearFieldsAreReproducedExactlyOnAStretchedGrid) {
  for (const int ghosts : {1, 2}) {
    SCOPED_TRACE("ghosts " + std::to_string(ghosts));
    const Grid grid = probe_grid(ghosts);
    const auto fields = linear_fields(grid);
    const auto probes = probes_for(grid);
    const io::ProbeSet<> set(grid, probes);
    EXPECT_EQ(set.size(), probes.size());
    expect_exact(probes, set.sample(Kokkos::DefaultExecutionSpace(), fields), 1.0);
    expect_exact(probes, set.sample(fields), 1.0);  // the default-instance overload
  }
}

TEST(Probes, RejectsPointsOutsideTheDomainNamingTheProbe) {
  const Grid grid = probe_grid(1);
  std::string what = error_of([&] { io::ProbeSet<>(grid, {{"inside", 1, 0, 1}, {"mirror_tip", 4.0 + 1e-9, 0, 1}}); });
  EXPECT_TRUE(contains(what, "probe 'mirror_tip'")) << what;
  EXPECT_TRUE(contains(what, "outside the domain")) << what;
  EXPECT_TRUE(contains(what, "x must be in [0, 4]")) << what;
  what = error_of([&] { io::ProbeSet<>(grid, {{"below", 1, 0, -0.01}}); });
  EXPECT_TRUE(contains(what, "'below'") && contains(what, "z must be")) << what;
  what = error_of([&] { io::ProbeSet<>(grid, {{"a", 1, 0, 1}, {"a", 2, 0, 1}}); });
  EXPECT_TRUE(contains(what, "probe 'a': the name is used twice")) << what;
  what = error_of([&] { io::ProbeSet<>(grid, {{"a,b", 1, 0, 1}}); });
  EXPECT_TRUE(contains(what, "probe 'a,b'")) << what;
  what = error_of([&] { io::ProbeSet<>(grid, {}); });
  EXPECT_TRUE(contains(what, "empty")) << what;
}

TEST(Probes, RejectsFieldsOfAnotherGrid) {
  const Grid grid = probe_grid(1), other = probe_grid(2);
  const io::ProbeSet<> set(grid, {{"a", 1, 0, 1}});
  const auto fields = linear_fields(other);
  const std::string what = error_of([&] { set.sample(fields); });
  EXPECT_TRUE(contains(what, "field u")) << what;
}

TEST(Probes, RecorderWritesTheCsvTimeSeries) {
  const Grid grid = probe_grid(1);
  const std::vector<io::Probe> probes{{"mirror", 3.9, 1.9, 0.05}, {"wake", 1.0, -0.5, 1.5}};
  const std::string path = ::testing::TempDir() + "crosswind_probes_" + std::to_string(::getpid()) + ".csv";
  {
    io::ProbeRecorder<> recorder(grid, probes, path);
    for (const double t : {0.0, 0.25, 0.5}) {
      const double scale = 1.0 + t;
      const auto values = recorder.record(t, linear_fields(grid, scale));
      expect_exact(probes, values, scale);
    }
  }
  const auto table = io::CsvTable::read(path);
  EXPECT_EQ(table.names(), (std::vector<std::string>{"t", "mirror_u", "mirror_v", "mirror_w", "mirror_p", "wake_u",
                                                     "wake_v", "wake_w", "wake_p"}));
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.column("t"), (std::vector<double>{0.0, 0.25, 0.5}));
  for (std::size_t r = 0; r < 3; ++r) {
    const double scale = 1.0 + table.column("t")[r];
    for (const auto& p : probes) {
      const std::pair<const char*, const Fn*> vars[] = {{"_u", &fu}, {"_v", &fv}, {"_w", &fw}, {"_p", &fp}};
      for (const auto& [suffix, fn] : vars) {
        const double want = scale * (*fn)(p.x, p.y, p.z);  // the CSV holds 10 significant digits
        EXPECT_NEAR(table.column(p.name + suffix)[r], want, 1e-9 * std::max(1.0, std::abs(want))) << p.name << suffix;
      }
    }
  }
  std::remove(path.c_str());
}
