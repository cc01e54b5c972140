// The simplified truck: 12.0 × 2.49 × 3.8 m overall, the stated ground clearance, the
// parts where theory.md puts them, the optional wheels, and clear errors for bad sizes.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <crosswind/body/truck.hpp>

#include "report.hpp"
#include "test_support.hpp"

namespace body = crosswind::body;
using body::Vec3;

namespace {

double box_outside_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const double dx = std::max({lo.x - p.x, p.x - hi.x, 0.0});
  const double dy = std::max({lo.y - p.y, p.y - hi.y, 0.0});
  const double dz = std::max({lo.z - p.z, p.z - hi.z, 0.0});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Every point of a lattice on a shell `gap` outside the box [lo, hi] is at least its
// distance to the box away from the truck (the truck lies inside the box).
void expect_inside_box(const body::Truck& truck, const Vec3& lo, const Vec3& hi) {
  const double gap = 1e-3, step = 0.05;
  int points = 0;
  for (double x = lo.x - gap; x <= hi.x + gap + 1e-9; x += step)
    for (double y = lo.y - gap; y <= hi.y + gap + 1e-9; y += step)
      for (const double z : {lo.z - gap, hi.z + gap}) {
        const Vec3 p{x, y, z};
        EXPECT_GE(truck.distance(p.x, p.y, p.z), box_outside_distance(p, lo, hi) - 1e-12);
        ++points;
      }
  for (double x = lo.x - gap; x <= hi.x + gap + 1e-9; x += step)
    for (double z = lo.z - gap; z <= hi.z + gap + 1e-9; z += step)
      for (const double y : {lo.y - gap, hi.y + gap}) {
        EXPECT_GE(truck.distance(x, y, z), box_outside_distance({x, y, z}, lo, hi) - 1e-12);
        ++points;
      }
  for (double y = lo.y - gap; y <= hi.y + gap + 1e-9; y += step)
    for (double z = lo.z - gap; z <= hi.z + gap + 1e-9; z += step)
      for (const double x : {lo.x - gap, hi.x + gap}) {
        EXPECT_GE(truck.distance(x, y, z), box_outside_distance({x, y, z}, lo, hi) - 1e-12);
        ++points;
      }
  EXPECT_GT(points, 10000);
}

TEST(Truck, BoundingBoxIs12By249By38AndTheClearanceIsAsStated) {
  const body::TruckGeometry g{};
  const body::Truck truck(g);
  EXPECT_DOUBLE_EQ(g.length, 12.0);
  EXPECT_DOUBLE_EQ(g.width, 2.49);
  EXPECT_DOUBLE_EQ(g.height, 3.8);
  EXPECT_DOUBLE_EQ(g.ground_clearance, 0.5);
  const Vec3 lo{-12.0, -1.245, 0.5}, hi{0.0, 1.245, 3.8};
  expect_inside_box(truck, lo, hi);
  // The box is touched on all six sides: nose, tail, both sides, roof, underside.
  EXPECT_NEAR(truck.distance(0.0, 0.0, 2.0), 0.0, 1e-12);
  EXPECT_NEAR(truck.distance(-12.0, 0.3, 2.5), 0.0, 1e-12);
  EXPECT_NEAR(truck.distance(-6.0, 1.245, 2.5), 0.0, 1e-12);
  EXPECT_NEAR(truck.distance(-1.0, -1.245, 2.0), 0.0, 1e-12);
  EXPECT_NEAR(truck.distance(-6.0, 0.0, 3.8), 0.0, 1e-12);
  EXPECT_NEAR(truck.distance(-6.0, 0.0, 0.5), 0.0, 1e-12);
  // Under the chassis the road is 0.5 m below the body: a point 0.2 m above the road is
  // 0.3 m from it; in front of the nose the distance grows one for one.
  EXPECT_NEAR(truck.distance(-6.0, 0.0, 0.2), 0.3, 1e-12);
  EXPECT_NEAR(truck.distance(1.5, 0.0, 2.0), 1.5, 1e-12);
  crosswind::test::report("truck_length_m", -lo.x + hi.x);
  crosswind::test::report("truck_ground_clearance_m", g.ground_clearance);
}

TEST(Truck, PartsSitWhereTheGeometrySays) {
  const body::TruckGeometry g{};
  const body::Truck truck(g);
  // The gap between the cab (to x = −2.3 m) and the container (from x = −2.8 m) above the
  // chassis block: the mid-gap point at 2.0 m height is 0.25 m from both.
  EXPECT_NEAR(truck.distance(-2.55, 0.0, 2.0), 0.25, 1e-12);
  // Above the cab roof (3.1 m) in front of the container: air.
  EXPECT_NEAR(truck.distance(-1.0, 0.0, 3.4), 0.3, 1e-12);
  // Inside the container, 0.4 m below its roof and far from its other faces.
  EXPECT_NEAR(truck.distance(-7.0, 0.0, 3.4), -0.4, 1e-12);
  // Beside the chassis block (0.9 m half width) under the container floor (1.3 m).
  EXPECT_NEAR(truck.distance(-6.0, 1.1, 0.8), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(g.container_length(), 9.2);
}

TEST(Truck, WheelsStandOnTheRoad) {
  body::TruckGeometry g;
  g.wheels = true;
  const body::Truck truck(g);
  EXPECT_EQ(truck.wheel_count, 6);
  expect_inside_box(truck, {-12.0, -1.245, 0.0}, {0.0, 1.245, 3.8});
  EXPECT_NEAR(truck.distance(-1.3, 1.025, 0.0), 0.0, 1e-12);   // front-left wheel's contact point
  EXPECT_NEAR(truck.distance(-8.4, -0.925, -0.1), 0.1, 1e-12);  // below the rear-right wheel
  EXPECT_LT(truck.distance(-7.2, 0.925, 0.2), 0.0);              // inside the middle-left wheel
  EXPECT_DOUBLE_EQ(g.bounds_lo().z, 0.0);
}

TEST(Truck, BadDimensionsAreNamed) {
  using crosswind::test::contains;
  using crosswind::test::error_of;
  body::TruckGeometry g;
  g.gap = 10.0;
  EXPECT_TRUE(contains(error_of([&] { body::Truck t(g); }), "leave no container"));
  g = {};
  g.ground_clearance = 1.5;
  EXPECT_TRUE(contains(error_of([&] { body::Truck t(g); }), "ground_clearance"));
  g = {};
  g.chassis_width = 3.0;
  EXPECT_TRUE(contains(error_of([&] { body::Truck t(g); }), "chassis_width"));
  g = {};
  g.wheels = true;
  g.front_track = 2.4;
  EXPECT_TRUE(contains(error_of([&] { body::Truck t(g); }), "track"));
}

} // namespace
