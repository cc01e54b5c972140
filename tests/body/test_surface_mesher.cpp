// Marching-tetrahedra surfaces of the primitive bodies: closed (TriangleSurface accepts
// them), with the enclosed volume and area of the closed forms, second-order convergence
// on a sphere, box faces on and off lattice planes, and clear errors for bad lattices.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include <crosswind/body/box.hpp>
#include <crosswind/body/combinators.hpp>
#include <crosswind/body/cylinder.hpp>
#include <crosswind/body/sphere.hpp>
#include <crosswind/body/surface_mesher.hpp>
#include <crosswind/body/truck.hpp>
#include <crosswind/core/error.hpp>

#include "report.hpp"
#include "test_support.hpp"

namespace body = crosswind::body;
using body::Vec3;
using crosswind::test::report;

namespace {

constexpr double pi = 3.14159265358979323846;

body::SurfaceMeshParams lattice(double h, const Vec3& lo, const Vec3& hi) {
  body::SurfaceMeshParams p;
  p.spacing = h;
  p.lo = lo;
  p.hi = hi;
  return p;
}

// The enclosed volume of the unit sphere meshed at spacing h (centre at the origin, so
// lattice nodes such as (1, 0, 0) can land on the surface and exercise the nudge).
double unit_sphere_volume(double h) {
  const auto s = body::make_surface(body::Sphere({0.0, 0.0, 0.0}, 1.0), lattice(h, {-1.2, -1.2, -1.2}, {1.2, 1.2, 1.2}),
                                    "sphere");
  return s.volume();
}

TEST(SurfaceMesher, SphereVolumeAreaAndVertices) {
  const double h = 0.05, r = 1.0;
  const auto s = body::make_surface(body::Sphere({0.0, 0.0, 0.0}, r), lattice(h, {-1.2, -1.2, -1.2}, {1.2, 1.2, 1.2}),
                                    "sphere");
  const double v_exact = 4.0 / 3.0 * pi * r * r * r, a_exact = 4.0 * pi * r * r;
  report("sphere_triangles", s.triangle_count());
  report("sphere_volume_rel_error", s.volume() / v_exact - 1.0);
  report("sphere_area_rel_error", s.area() / a_exact - 1.0);
  // Chords of a curved surface: both errors O(h^2), ~0.1 % here; 1 % is the requirement.
  EXPECT_NEAR(s.volume(), v_exact, 0.01 * v_exact);
  EXPECT_NEAR(s.area(), a_exact, 0.01 * a_exact);
  // A vertex is the zero of the linear interpolant of the exact distance d = |x| − r along a
  // tetrahedron edge of length l <= √3 h. The interpolation error is at most
  // l²/8 · max|d''| with d'' <= 1/|x| <= 1/(r − l) on an edge that crosses the surface, and
  // since d is a true distance that error is the vertex's distance from the sphere (|x| is
  // convex along a line, so the vertex lies inside). The crossing clamp adds <= 1e-6 l.
  const double l = std::sqrt(3.0) * h;
  const double bound = l * l / (8.0 * (r - l)) + 1e-6 * l;  // 1.0e-3, far below the brief's 0.01
  double worst = 0.0, outermost = 0.0;
  for (const Vec3& v : s.vertices()) {
    const double rho = body::norm(v);
    worst = std::max(worst, std::abs(rho - r));
    outermost = std::max(outermost, rho - r);
  }
  report("sphere_max_vertex_error", worst);
  EXPECT_LE(worst, bound);
  EXPECT_LE(outermost, 1e-6 * l);
}

TEST(SurfaceMesher, SphereVolumeConvergesAtSecondOrder) {
  const double v_exact = 4.0 / 3.0 * pi;
  const double e_coarse = std::abs(unit_sphere_volume(0.1) - v_exact);
  const double e_fine = std::abs(unit_sphere_volume(0.05) - v_exact);
  report("sphere_volume_error_h0.1", e_coarse);
  report("sphere_volume_error_h0.05", e_fine);
  report("sphere_volume_error_ratio", e_coarse / e_fine);
  // Second order gives 4 for halving h; 3 leaves room for the lattice's changing alignment.
  EXPECT_GE(e_coarse / e_fine, 3.0);
}

// The box 2 × 1 × 0.5 m about `centre`, on a lattice of step h from `lo`.
void check_box(const Vec3& centre, double h, const Vec3& lo, const std::string& label) {
  const Vec3 half{1.0, 0.5, 0.25};
  const Vec3 hi{lo.x + 2.125, lo.y + 1.125, lo.z + 0.625};
  const auto s = body::make_surface(body::Box(centre, half), lattice(h, lo, hi), label);
  const double v_exact = 2.0 * 1.0 * 0.5, a_exact = 2.0 * (2.0 * 1.0 + 2.0 * 0.5 + 1.0 * 0.5);
  report(label + "_volume_rel_error", s.volume() / v_exact - 1.0);
  report(label + "_area_rel_error", s.area() / a_exact - 1.0);
  // Flat faces are exact (the distance is linear across them); the error is the chamfer the
  // lattice cuts along the 14 m of edges: O(h^2) volume but O(h) area per metre (a strip ~h
  // wide of two faces at right angles is replaced by its diagonal). At h = 1/32 the area
  // error measured 1.9 %, so h = 1/128 brings it to ~0.5 %, inside the 1 % asked for.
  EXPECT_NEAR(s.volume(), v_exact, 0.005 * v_exact) << label;
  EXPECT_NEAR(s.area(), a_exact, 0.01 * a_exact) << label;
}

TEST(SurfaceMesher, BoxWithFacesOnLatticePlanes) {
  // h = 1/128 and lo a multiple of it: every face of the box lies exactly on a lattice
  // plane, so nodes with distance exactly 0 exist (the hard case: they are nudged outside).
  const double h = 1.0 / 128.0;
  check_box({0.0, 0.0, 0.0}, h, {-1.0625, -0.5625, -0.3125}, "box_on_planes");
}

TEST(SurfaceMesher, BoxWithFacesOffLatticePlanes) {
  const double h = 1.0 / 128.0;
  check_box({0.0123, -0.0071, 0.0049}, h, {-1.0625 + 0.37 * h, -0.5625 + 0.61 * h, -0.3125 + 0.23 * h},
            "box_off_planes");
}

TEST(SurfaceMesher, TiltedCylinder) {
  const body::Cylinder c({0.1, 0.2, -0.1}, {1.0, 2.0, 2.0}, 0.4, 0.7);
  const auto s = body::make_surface(c, lattice(0.05, {-1.3, -1.3, -1.3}, {1.5, 1.7, 1.3}), "cylinder");
  const double v_exact = pi * 0.4 * 0.4 * 1.4;
  report("cylinder_volume_rel_error", s.volume() / v_exact - 1.0);
  EXPECT_GT(s.volume(), 0.0);
  EXPECT_NEAR(s.volume(), v_exact, 0.02 * v_exact);
}

TEST(SurfaceMesher, UnionOfOverlappingBoxes) {
  // A: [-0.6, 0.6] × [-0.4, 0.4] × [-0.3, 0.3]; B: [0.1, 0.9] × [-0.1, 0.7] × [-0.2, 0.6];
  // overlap 0.5³.
  const auto u = body::make_union(body::Box({0.0, 0.0, 0.0}, {0.6, 0.4, 0.3}), body::Box({0.5, 0.3, 0.2}, {0.4, 0.4, 0.4}));
  const auto s = body::make_surface(u, lattice(0.04, {-0.8, -0.6, -0.5}, {1.1, 0.9, 0.8}), "union");
  const double v_exact = 1.2 * 0.8 * 0.6 + 0.8 * 0.8 * 0.8 - 0.5 * 0.5 * 0.5;
  report("union_volume_rel_error", s.volume() / v_exact - 1.0);
  EXPECT_GT(s.volume(), 0.0);
  EXPECT_NEAR(s.volume(), v_exact, 0.02 * v_exact);
}

// Volume of a box A × B × C with its edges and corners rounded by r (the inner box swept by
// a ball): core, face slabs, edge quarter-cylinders, corner eighth-spheres.
double rounded_box_volume(double A, double B, double C, double r) {
  const double a = A - 2 * r, b = B - 2 * r, c = C - 2 * r;
  return a * b * c + 2 * r * (a * b + b * c + a * c) + pi * r * r * (a + b + c) + 4.0 / 3.0 * pi * r * r * r;
}

// The enclosed volume of the default truck, exact: the sum of the parts less their overlap.
// The cab and the container are apart (the gap); the chassis only touches the container (its
// top is the container floor) and enters the cab over x in [-cab_length, -chassis_front], its
// full height and width there, where the cab section (|y| < w/2 − r) is a rounded rectangle
// whose rounded rear-bottom corner cuts the chassis by (1 − π/4) r² (the front-bottom one,
// x > −r, lies ahead of −chassis_front).
double truck_volume(const body::TruckGeometry& g) {
  const double w = g.width, r = g.cab_edge_radius;
  EXPECT_GT(g.chassis_front, r);  // the front-bottom corner claim
  EXPECT_LT(0.5 * g.chassis_width, 0.5 * w - r);
  const double cab = rounded_box_volume(g.cab_length, w, g.cab_height - g.ground_clearance, r);
  const double container =
      rounded_box_volume(g.container_length(), w, g.height - g.container_floor, g.container_edge_radius);
  const double chassis_height = g.container_floor - g.ground_clearance;
  const double chassis = (g.length - g.chassis_rear_overhang - g.chassis_front) * g.chassis_width * chassis_height;
  const double overlap = g.chassis_width * ((g.cab_length - g.chassis_front) * chassis_height - (1.0 - pi / 4.0) * r * r);
  return cab + container + chassis - overlap;
}

TEST(SurfaceMesher, DefaultTruck) {
  const body::TruckGeometry g{};
  const body::Truck truck(g);
  const double v_exact = truck_volume(g);
  report("truck_volume_exact", v_exact);
  const Vec3 lo = g.bounds_lo(), hi = g.bounds_hi();
  const double h = 0.05;
  // shift 0: the chassis–container contact plane z = container_floor falls on lattice nodes,
  // where the union's distance is 0 (counted as outside), so the surface gets a thin crack
  // along the contact, but stays closed; an odd shift keeps the contact off the nodes.
  for (const double shift : {0.0, 0.0123}) {
    const std::string label = shift == 0.0 ? "truck_contact_on_nodes" : "truck_contact_off_nodes";
    const auto s = body::make_surface(
        truck, lattice(h, {lo.x - 0.2, lo.y - 0.2, lo.z - 0.2 + shift}, {hi.x + 0.2, hi.y + 0.2, hi.z + 0.2}), label);
    // Vertices inside the body near the contact plane: only a crack puts any there.
    int crack = 0;
    for (const Vec3& v : s.vertices())
      crack += std::abs(v.z - g.container_floor) < 1e-3 && std::abs(v.y) < 0.4 * g.chassis_width &&
               v.x > -g.length + 1.0 && v.x < -g.cab_length - g.gap - 0.5;
    report(label + "_triangles", s.triangle_count());
    report(label + "_crack_vertices", crack);
    report(label + "_volume_rel_error", s.volume() / v_exact - 1.0);
    EXPECT_GT(s.volume(), 0.0);
    // Cut edges (~90 m of them) cost O(h²) per metre: 0.05 % measured, 2 % asked for.
    EXPECT_NEAR(s.volume(), v_exact, 0.02 * v_exact) << label;
    if (shift != 0.0) {
      EXPECT_EQ(crack, 0);
    }
  }
}

// Runs `f`, expecting a crosswind::Error whose message contains `key`.
void expect_error(const std::function<void()>& f, const std::string& key) {
  try {
    f();
    ADD_FAILURE() << "no error thrown, expected one mentioning '" << key << "'";
  } catch (const crosswind::Error& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(SurfaceMesher, ClearErrors) {
  const body::Sphere sphere({0.0, 0.0, 0.0}, 1.0);
  const Vec3 lo{-1.5, -1.5, -1.5}, hi{1.5, 1.5, 1.5};
  for (const double h : {0.0, -0.1, std::nan("")})
    expect_error([&] { body::mesh_surface(sphere, lattice(h, lo, hi)); }, "spacing");
  expect_error([&] { body::mesh_surface(sphere, lattice(0.1, lo, {1.5, -1.5, 1.5})); }, "lo < hi");
  expect_error([&] { body::mesh_surface(sphere, lattice(0.001, lo, hi)); }, "400^3");
  expect_error([&] { body::mesh_surface(sphere, lattice(0.1, {-0.9, -0.9, -0.9}, {0.9, 0.9, 0.9})); },
               "does not fit");
  // A sphere smaller than the lattice sees: every node is outside it.
  expect_error([&] { body::mesh_surface(body::Sphere({0.05, 0.05, 0.05}, 0.01), lattice(0.1, lo, hi)); },
               "no surface");
  EXPECT_THROW(body::make_surface(sphere, lattice(-1.0, lo, hi), "bad"), crosswind::Error);
}

} // namespace
