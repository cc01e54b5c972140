// Linear tire: the model's equations hold exactly, parameters are checked.
#include <crosswind/vehicle/tire/linear.hpp>

#include <gtest/gtest.h>

#include "tire_test_support.hpp"

namespace tire = crosswind::vehicle::tire;

TEST(LinearTire, ForceIsStiffnessTimesSlipExactly) {
  const tire::Linear model;
  for (double Fz : {500.0, 12000.0, 35000.0, 60000.0})
    for (double a : {-0.3, -0.01, 0.0, 0.004, 0.25}) {
      const double C = model.cornering_stiffness(Fz);
      const tire::TireForces f = model.evaluate(Fz, a, tire::Side::left);
      EXPECT_EQ(f.Fy, C * a);
      EXPECT_EQ(f.Mz, -model.pneumatic_trail(Fz) * f.Fy);
      const tire::TireForces r = model.evaluate(Fz, a, tire::Side::right);
      EXPECT_EQ(r.Fy, f.Fy); // odd in alpha: the mirror image is the same tire
      EXPECT_EQ(r.Mz, f.Mz);
    }
}

TEST(LinearTire, StiffnessAndTrailFollowTheirLoadLaws) {
  tire::LinearParams p;
  p.c1 = 7.0;
  p.c2 = 2.0e-5;
  p.trail = 0.05;
  p.trail_load_slope = 1.0e-6;
  p.trail_load_curvature = -1.0e-11;
  p.nominal_load = 30000.0;
  const tire::Linear model(p);
  // Hand values: C(20 kN) = 20000·(7 − 0.4) = 132000 N/rad;
  // t_p(20 kN) = 0.05 − 1e-6·1e4 − 1e-11·1e8 = 0.039 m.
  EXPECT_DOUBLE_EQ(model.cornering_stiffness(20000.0), 132000.0);
  EXPECT_DOUBLE_EQ(model.pneumatic_trail(20000.0), 0.039);
  EXPECT_DOUBLE_EQ(model.pneumatic_trail(30000.0), 0.05);
  // Beyond c1/c2 = 350 kN the quadratic would push the wrong way: held at zero.
  EXPECT_EQ(model.cornering_stiffness(400000.0), 0.0);
  EXPECT_EQ(model.cornering_stiffness(0.0), 0.0);

  p.trail_load_slope = 0;
  p.trail_load_curvature = 0;
  const tire::Linear constant_trail(p);
  EXPECT_EQ(constant_trail.pneumatic_trail(1000.0), 0.05);
  EXPECT_EQ(constant_trail.pneumatic_trail(70000.0), 0.05);
}

TEST(LinearTire, DefaultsAreThePac2002Fit) {
  // The numbers derived in docs/_sections/tires.md (the verification test re-derives them).
  const tire::LinearParams p;
  EXPECT_EQ(p.c1, 6.36432);
  EXPECT_EQ(p.c2, 1.92677e-5);
  EXPECT_EQ(p.trail, 0.0467469);
  EXPECT_EQ(p.nominal_load, 35000.0);
  EXPECT_NEAR(tire::Linear{}.cornering_stiffness(35000.0), 199148.0, 1.0);
}

TEST(LinearTire, RejectsUnphysicalParameters) {
  tire::LinearParams p;
  p.c1 = 0;
  EXPECT_NE(crosswind::test::error_of([&] { tire::Linear{p}; }).find("c1"), std::string::npos);
  p = {};
  p.c2 = -1e-6;
  EXPECT_NE(crosswind::test::error_of([&] { tire::Linear{p}; }).find("c2"), std::string::npos);
  p = {};
  p.trail = -0.01;
  EXPECT_NE(crosswind::test::error_of([&] { tire::Linear{p}; }).find("trail"), std::string::npos);
  p = {};
  p.nominal_load = 0;
  EXPECT_NE(crosswind::test::error_of([&] { tire::Linear{p}; }).find("nominal_load"), std::string::npos);
}
