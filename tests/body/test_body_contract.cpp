// Every body meets the body contract; things that are not bodies do not.
#include <string>

#include <gtest/gtest.h>

#include <crosswind/body/body_contract.hpp>
#include <crosswind/body/box.hpp>
#include <crosswind/body/combinators.hpp>
#include <crosswind/body/cylinder.hpp>
#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/body/sphere.hpp>
#include <crosswind/body/surface_distance.hpp>
#include <crosswind/body/truck.hpp>

namespace body = crosswind::body;

namespace {

struct NoDistance {
  double size = 1.0;
};
struct NotTriviallyCopyable {
  std::string name;
  double distance(double, double, double) const { return 0.0; }
};
struct WrongSignature {
  double distance(double) const { return 0.0; }
};

template <class B>
class BodyContract : public ::testing::Test {};
using Bodies = ::testing::Types<body::Box, body::RoundedBox, body::Cylinder, body::Sphere,
                                body::Union<body::Box, body::Sphere>, body::Difference<body::Box, body::Cylinder>,
                                body::RigidTransform<body::Truck>, body::Truck, body::SurfaceDistance>;
TYPED_TEST_SUITE(BodyContract, Bodies);

TYPED_TEST(BodyContract, MeetsTheContract) {
  static_assert(body::is_body_v<TypeParam>);
  static_assert(body::check_valid_body<TypeParam>());
  SUCCEED();
}

TEST(BodyContract, RejectsNonBodies) {
  static_assert(!body::is_body_v<NoDistance>);
  static_assert(!body::is_body_v<NotTriviallyCopyable>);
  static_assert(!body::is_body_v<WrongSignature>);
  static_assert(!body::is_body_v<double>);
  SUCCEED();
}

} // namespace
