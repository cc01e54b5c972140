// Each primitive's signed distance against its closed form at points inside, outside and
// near edges and corners; the combinators and the rigid transform.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <crosswind/body/box.hpp>
#include <crosswind/body/combinators.hpp>
#include <crosswind/body/cylinder.hpp>
#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/body/sphere.hpp>

namespace body = crosswind::body;
using body::Vec3;

namespace {
constexpr double tol = 1e-14;

TEST(BodyPrimitives, SphereIsRadialDistanceMinusRadius) {
  const body::Sphere s({1.0, -2.0, 0.5}, 1.5);
  EXPECT_NEAR(s.distance(1.0, -2.0, 0.5), -1.5, tol);
  EXPECT_NEAR(s.distance(4.0, -2.0, 0.5), 1.5, tol);
  EXPECT_NEAR(s.distance(1.0 + 0.3, -2.0 - 0.4, 0.5), 0.5 - 1.5, tol);
  EXPECT_NEAR(s.distance(1.0 + 1.2, -2.0 + 0.9, 0.5), 0.0, tol);
}

TEST(BodyPrimitives, BoxFacesEdgesCornersAndInside) {
  const Vec3 c{0.5, -1.0, 2.0};
  const body::Box b(c, {1.0, 2.0, 3.0});
  EXPECT_NEAR(b.distance(c.x, c.y, c.z), -1.0, tol);                       // centre: nearest face is x
  EXPECT_NEAR(b.distance(c.x + 0.9, c.y, c.z), -0.1, tol);                 // inside, near the x face
  EXPECT_NEAR(b.distance(c.x, c.y - 1.75, c.z + 0.5), -0.25, tol);         // inside, near the y face
  EXPECT_NEAR(b.distance(c.x + 1.5, c.y + 0.3, c.z - 1.0), 0.5, tol);      // outside the x face
  EXPECT_NEAR(b.distance(c.x + 1.3, c.y + 2.4, c.z), 0.5, tol);            // beyond an edge: hypot(0.3, 0.4)
  EXPECT_NEAR(b.distance(c.x - 1.2, c.y - 2.2, c.z + 3.1), 0.3, tol);      // beyond a corner: |(0.2, 0.2, 0.1)|
  EXPECT_NEAR(b.distance(c.x + 1.0, c.y + 2.0, c.z + 3.0), 0.0, tol);      // on a corner
  EXPECT_NEAR(body::Box::from_corners({0, 0, 0}, {2, 4, 6}).distance(3, 2, 3), 1.0, tol);
}

TEST(BodyPrimitives, RoundedBoxRoundsEdgesAndCorners) {
  const double r = 0.25;
  const body::RoundedBox b({0.0, 0.0, 0.0}, {1.0, 1.0, 2.0}, r);
  EXPECT_NEAR(b.distance(0, 0, 0), -1.0, tol);
  EXPECT_NEAR(b.distance(1.5, 0.2, 0.3), 0.5, tol);  // flat part of a face
  EXPECT_NEAR(b.distance(0.1, 0.0, 2.3), 0.3, tol);
  // Beyond an edge: the distance to the edge's cylinder, axis at (0.75, 0.75).
  EXPECT_NEAR(b.distance(1.1, 1.2, 0.0), std::hypot(0.35, 0.45) - r, tol);
  // Beyond a corner: the distance to the corner's sphere, centre (0.75, 0.75, 1.75).
  EXPECT_NEAR(b.distance(1.2, 0.9, 2.1), std::sqrt(0.45 * 0.45 + 0.15 * 0.15 + 0.35 * 0.35) - r, tol);
  // The sharp corner of the outer box is outside the rounded one, by (√3 − 1)·r.
  EXPECT_NEAR(b.distance(1.0, 1.0, 2.0), (std::sqrt(3.0) - 1.0) * r, tol);
  EXPECT_NEAR(b.distance(0.9, 0.0, 0.0), -0.1, tol);
}

TEST(BodyPrimitives, CylinderSideCapsRimAndInside) {
  const body::Cylinder z({0.0, 0.0, 0.0}, {0.0, 0.0, 3.0}, 1.0, 2.0);  // axis normalised
  EXPECT_NEAR(z.axis.z, 1.0, tol);
  EXPECT_NEAR(z.distance(3.0, 0.0, 0.5), 2.0, tol);            // beside the side
  EXPECT_NEAR(z.distance(0.3, 0.4, 3.0), 1.0, tol);            // above a cap
  EXPECT_NEAR(z.distance(2.0, 0.0, -3.0), std::sqrt(2.0), tol); // beyond the rim
  EXPECT_NEAR(z.distance(0.5, 0.0, 0.0), -0.5, tol);           // inside, nearest the side
  EXPECT_NEAR(z.distance(0.0, 0.0, 1.9), -0.1, tol);           // inside, nearest a cap
  // A tilted cylinder: along its axis beyond a cap, and radially from its centre.
  const body::Cylinder t({1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, 0.5, 1.0);
  const double s = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(t.distance(1.0 + 1.5 * s, 1.0 + 1.5 * s, 0.0), 0.5, 1e-13);
  EXPECT_NEAR(t.distance(1.0, 1.0, 2.0), 1.5, 1e-13);
  EXPECT_NEAR(t.distance(1.0 + 0.2 * s, 1.0 - 0.2 * s, 0.0), -0.3, 1e-13);
}

TEST(BodyPrimitives, UnionAndDifference) {
  const body::Sphere a({0.0, 0.0, 0.0}, 1.0), b({1.5, 0.0, 0.0}, 1.0);
  const auto u = body::make_union(a, b);
  EXPECT_NEAR(u.distance(-2.0, 0.0, 0.0), 1.0, tol);  // nearer to a
  EXPECT_NEAR(u.distance(3.5, 0.0, 0.0), 1.0, tol);   // nearer to b
  EXPECT_NEAR(u.distance(0.0, 0.0, 0.0), -1.0, tol);  // inside a (a bound: true depth is also 1 here)
  EXPECT_LT(u.distance(0.75, 0.0, 0.0), 0.0);         // in the overlap
  // A box with a spherical bite taken out of its +x face.
  const body::Box box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  const auto d = body::make_difference(box, body::Sphere({1.0, 0.0, 0.0}, 0.5));
  EXPECT_NEAR(d.distance(0.0, 0.0, 0.0), -0.5, tol);   // nearest the bite's bottom: max(−1, −0.5)
  EXPECT_NEAR(d.distance(1.0, 0.0, 0.0), 0.5, tol);    // at the bite's centre: outside by 0.5
  EXPECT_NEAR(d.distance(0.4, 0.0, 0.0), -0.1, tol);   // below the bite
  EXPECT_NEAR(d.distance(-1.5, 0.0, 0.0), 0.5, tol);   // outside the far face
  EXPECT_NEAR(d.distance(0.0, 0.0, 0.9), -0.1, tol);   // inside, near the top face
}

TEST(BodyPrimitives, RigidTransformRotatesAndTranslates) {
  const body::Box box({0.0, 0.0, 0.0}, {2.0, 1.0, 0.5});
  body::RigidPlacement yaw90;
  yaw90.translation = {10.0, 0.0, 0.0};
  yaw90.yaw = M_PI / 2;
  const auto t = body::make_rigid_transform(box, yaw90);
  // Yaw +90°: the body's x axis points along +y; its 2 m half length now lies along y.
  const Vec3 ex = t.to_query_frame({1.0, 0.0, 0.0});
  EXPECT_NEAR(ex.x, 10.0, 1e-14);
  EXPECT_NEAR(ex.y, 1.0, 1e-14);
  EXPECT_NEAR(t.distance(10.0, 3.0, 0.0), 1.0, 1e-14);
  EXPECT_NEAR(t.distance(12.0, 0.0, 0.0), 1.0, 1e-14);
  EXPECT_NEAR(t.distance(10.0, 0.0, 0.0), -0.5, 1e-14);
  // Pitch +θ turns z towards x; roll +φ turns y towards z.
  body::RigidPlacement pitch;
  pitch.pitch = 0.3;
  const Vec3 ez = body::make_rigid_transform(box, pitch).to_query_frame({0.0, 0.0, 1.0});
  EXPECT_NEAR(ez.x, std::sin(0.3), 1e-15);
  body::RigidPlacement roll;
  roll.roll = 0.4;
  const Vec3 ey = body::make_rigid_transform(box, roll).to_query_frame({0.0, 1.0, 0.0});
  EXPECT_NEAR(ey.z, std::sin(0.4), 1e-15);
  // Any placement: d_T(R p + t) = d(p), and the inverse undoes the placement.
  body::RigidPlacement any;
  any.translation = {-1.0, 2.0, 0.5};
  any.yaw = 0.7, any.pitch = -0.4, any.roll = 1.1;
  const auto a = body::make_rigid_transform(box, any);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const Vec3 q = a.to_query_frame(p);
    EXPECT_NEAR(a.distance(q.x, q.y, q.z), box.distance(p.x, p.y, p.z), 1e-13);
    const Vec3 back = a.to_body_frame(q);
    EXPECT_NEAR(back.x, p.x, 1e-13);
    EXPECT_NEAR(back.z, p.z, 1e-13);
  }
}

TEST(BodyPrimitives, BadSizesAreErrors) {
  EXPECT_THROW(body::Box({0, 0, 0}, {1.0, -1.0, 1.0}), crosswind::Error);
  EXPECT_THROW(body::RoundedBox({0, 0, 0}, {1.0, 1.0, 1.0}, 1.5), crosswind::Error);
  EXPECT_THROW(body::Cylinder({0, 0, 0}, {0, 0, 0}, 1.0, 1.0), crosswind::Error);
  EXPECT_THROW(body::Sphere({0, 0, 0}, 0.0), crosswind::Error);
}

} // namespace
