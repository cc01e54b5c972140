// STL cube and sphere (written here, ASCII and binary): the signed-distance field on a grid
// matches the analytic one within half a cell, and as tight as the tessellation allows;
// the BVH query equals the brute-force one.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <crosswind/body/box.hpp>
#include <crosswind/body/distance_field.hpp>
#include <crosswind/body/sphere.hpp>
#include <crosswind/body/stl_reader.hpp>
#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/staggered_fields.hpp>

#include "body_test_support.hpp"
#include "report.hpp"

namespace body = crosswind::body;
namespace grid = crosswind::grid;
using crosswind::test::TempFile;
using Mem = Kokkos::DefaultExecutionSpace::memory_space;

namespace {

// The largest |d_surface − d_exact| over the cell centres (ghosts included) of a cube grid
// of n cells on [-extent, extent]³.
template <class Exact>
double field_error(const body::TriangleSurface<Mem>& surface, const Exact& exact, double extent, int n) {
  const auto a = grid::Axis::uniform(-extent, extent, n);
  const grid::RectilinearGrid<Mem> g({a, a, a}, 1, {false, false, false});
  auto d = grid::make_field<grid::Cell>(g, "test::stl_distance");
  body::fill_signed_distance(g, surface.distance_function(), d);
  Kokkos::fence();
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  const auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.centres(0));
  double worst = 0.0;
  for (int k = 0; k < n + 2; ++k)
    for (int j = 0; j < n + 2; ++j)
      for (int i = 0; i < n + 2; ++i) worst = std::max(worst, std::abs(h(i, j, k) - exact.distance(c(i), c(j), c(k))));
  return worst;
}

TEST(StlDistance, AsciiCubeMatchesTheBoxExactly) {
  const body::Vec3 centre{0.125, -0.25, 0.0625};
  const TempFile file("stl", crosswind::test::ascii_stl(crosswind::test::cube_triangles(centre, 0.5)));
  const auto surface = body::read_stl<Mem>(file.path());
  EXPECT_EQ(surface.triangle_count(), 12);
  EXPECT_EQ(surface.vertex_count(), 8);
  EXPECT_NEAR(surface.volume(), 1.0, 1e-14);
  const int n = 40;
  const double h = 2.0 / n;
  const double err = field_error(surface, body::Box(centre, {0.5, 0.5, 0.5}), 1.0, n);
  crosswind::test::report("stl_cube_max_error_over_h", err / h);
  EXPECT_LT(err, 0.5 * h);   // the criterion
  EXPECT_LT(err, 1e-12);     // the surfaces are the same: exact up to rounding
}

TEST(StlDistance, BinaryCubeWrittenClockwiseIsOrientedOutward) {
  auto tris = crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 0.5);
  for (auto& t : tris) std::swap(t.b, t.c);  // inward facing
  const TempFile file("stl", crosswind::test::binary_stl(tris));
  const auto surface = body::read_stl<Kokkos::HostSpace>(file.path());
  const auto d = surface.distance_function();
  const body::Box box({0.0, 0.0, 0.0}, {0.5, 0.5, 0.5});
  // Inside, outside, and beyond edges and corners, where the pseudo-normals decide the sign.
  const double points[][3] = {{0, 0, 0},       {0.4, 0.1, -0.2}, {0.7, 0.0, 0.0}, {0.6, 0.6, 0.0},
                              {0.6, 0.6, 0.6}, {-0.51, 0.5, 0.5}, {0.49, 0.49, 0.49}, {0.5, 0.5, -0.7}};
  for (const auto& p : points) EXPECT_NEAR(d.distance(p[0], p[1], p[2]), box.distance(p[0], p[1], p[2]), 1e-12);
}

TEST(StlDistance, BinarySphereWithinTheTessellationError) {
  const body::Vec3 centre{0.05, -0.02, 0.03};
  const double r = 1.0;
  const auto tris = crosswind::test::icosphere_triangles(centre, r, 4);  // 5120 triangles
  // A binary file whose header begins with "solid", as many exporters write it.
  const TempFile file("stl", crosswind::test::binary_stl(tris, "solid sphere exported as binary"));
  const auto surface = body::read_stl<Mem>(file.path());
  EXPECT_EQ(surface.triangle_count(), 5120);
  EXPECT_EQ(surface.vertex_count(), 2562);
  // The polyhedron lies between its inscribed sphere and the sphere, so its signed distance
  // lies between theirs: |d − d_sphere| <= r − r_in (plus float32 rounding of the file).
  const double tessellation = r - crosswind::test::inscribed_radius(tris, centre) + 1e-6;
  const int n = 40;
  const double h = 3.0 / n;
  const double err = field_error(surface, body::Sphere(centre, r), 1.5, n);
  crosswind::test::report("stl_sphere_max_error_m", err);
  crosswind::test::report("stl_sphere_tessellation_bound_m", tessellation);
  EXPECT_LT(err, 0.5 * h);
  EXPECT_LE(err, tessellation);
}

TEST(StlDistance, AsciiSphereMatchesBinary) {
  const auto tris = crosswind::test::icosphere_triangles({0.0, 0.0, 0.0}, 0.7, 3);
  const TempFile ascii("stl", crosswind::test::ascii_stl(tris));
  const auto surface = body::read_stl<Kokkos::HostSpace>(ascii.path());
  EXPECT_EQ(surface.triangle_count(), 1280);
  const double tessellation = 0.7 - crosswind::test::inscribed_radius(tris, {0.0, 0.0, 0.0}) + 1e-12;
  const body::Sphere s({0.0, 0.0, 0.0}, 0.7);
  const auto d = surface.distance_function();
  for (double x = -1.0; x <= 1.0; x += 0.1)
    for (double y = -1.0; y <= 1.0; y += 0.1)
      EXPECT_LE(std::abs(d.distance(x, y, 0.33) - s.distance(x, y, 0.33)), tessellation);
}

TEST(StlDistance, BvhEqualsBruteForce) {
  const auto tris = crosswind::test::icosphere_triangles({0.1, 0.2, -0.1}, 1.0, 3);
  auto cube = crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 0.4);  // beside the sphere
  for (auto& t : cube) t = {t.a + body::Vec3{3.0, 0, 0}, t.b + body::Vec3{3.0, 0, 0}, t.c + body::Vec3{3.0, 0, 0}};
  auto all = tris;
  all.insert(all.end(), cube.begin(), cube.end());  // two closed shells in one surface
  const body::TriangleSurface<Kokkos::HostSpace> surface(all, "sphere-and-cube");
  const auto d = surface.distance_function();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(-2.0, 4.5), u(-2.0, 2.0);
  int inside = 0;
  for (int n = 0; n < 3000; ++n) {
    const double x = ux(rng), y = u(rng), z = u(rng);
    const auto fast = d.query(x, y, z), slow = d.query_exhaustive(x, y, z);
    ASSERT_NEAR(fast.distance, slow.distance, 1e-13) << "at (" << x << ", " << y << ", " << z << ")";
    inside += fast.distance < 0.0;
  }
  EXPECT_GT(inside, 50);
  EXPECT_LE(surface.bvh_depth(), 12);
}

TEST(StlDistance, NarrowBandIsExactInsideItAndClampedWithTheRightSignBeyond) {
  // A sphere and a cube beside it; grid points on the planes of the cube's faces and edges,
  // where a single parity ray could graze an edge.
  auto all = crosswind::test::icosphere_triangles({0.0, 0.0, 0.0}, 1.0, 3);
  const auto cube = crosswind::test::cube_triangles({2.5, 0.0, 0.0}, 0.5);
  all.insert(all.end(), cube.begin(), cube.end());
  const body::TriangleSurface<Kokkos::HostSpace> surface(all, "sphere-and-cube");
  const double band = 0.15;
  const auto exact = surface.distance_function(), banded = surface.distance_function(band);
  int clamped = 0, inside = 0;
  for (double x = -1.5; x <= 3.5; x += 0.125)
    for (double y = -1.5; y <= 1.5; y += 0.125)
      for (double z = -1.5; z <= 1.5; z += 0.25) {
        const double e = exact.distance(x, y, z), b = banded.distance(x, y, z);
        if (std::abs(e) < band) {
          ASSERT_EQ(b, e);
        } else {
          ASSERT_EQ(b, e < 0.0 ? -band : band) << "at (" << x << ", " << y << ", " << z << ")";
          ++clamped;
          inside += e < 0.0;
        }
      }
  EXPECT_GT(clamped, 1000);
  EXPECT_GT(inside, 100);
  EXPECT_THROW(surface.distance_function(-1.0), crosswind::Error);
}

} // namespace
