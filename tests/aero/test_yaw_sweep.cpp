// aero/yaw_sweep.hpp: the reductions of examples/yaw_sweep.
#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/strip_theory.hpp>
#include <crosswind/aero/yaw_sweep.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "aero_test_support.hpp"

namespace aero = crosswind::aero;
using crosswind::BodyKinematics;
using crosswind::aero::test::plateau_band;

// The coefficients invert quasi_steady_loads under every moment reading: both signs, about
// the CG and about mid-wheelbase.
TEST(AeroYawSweep, CoefficientsInvertTheQuasiSteadyLoads) {
  for (const double sign : {1.0, -1.0}) {
    for (const double x_ref : {0.0, -1.25}) {
      aero::QuasiSteadyParams p;
      p.moment_sign = sign;
      p.x_moment_ref = x_ref;
      const aero::RelativeWind w = aero::relative_wind(25.1, 0.0, 1.0, 25.1, 0.0);  // beta = 45 deg
      const crosswind::AeroLoads l = aero::quasi_steady_loads(p, w, 25.1);
      const aero::SweepCoefficients c = aero::sweep_coefficients(p, w.VR, l.Fw, l.Mw);
      EXPECT_NEAR(c.Cs, p.Cs(45.0), 1e-12 * p.Cs(45.0)) << "sign " << sign << ", x_ref " << x_ref;
      EXPECT_NEAR(c.Cym, p.Cym(45.0), 1e-12 * p.Cym(45.0)) << "sign " << sign << ", x_ref " << x_ref;
    }
  }
}

// A density from slice forces spans the body, integrates to 1 by the loader's rule, and in a
// uniform wind the strip provider gives the quasi-steady force with the moment of the
// density's centroid; that centroid is the slice forces' own within the interpolation
// between midpoints.
TEST(AeroYawSweep, DensityFromSliceForcesDrivesTheStripProvider) {
  const double length = 12.0;
  std::vector<double> force;
  for (int i = 0; i < 24; ++i) force.push_back(300.0 - 10.0 * i + (i == 3 ? 120.0 : 0.0));  // nose-heavy, a bump
  std::vector<double> s, f;
  ASSERT_TRUE(aero::side_force_density(force, length, s, f));
  ASSERT_EQ(s.size(), force.size() + 2);
  EXPECT_EQ(s.front(), 0.0);
  EXPECT_EQ(s.back(), length);
  double integral = 0.0, moment = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double a = s[k - 1], b = s[k], m = 0.5 * (a + b);
    integral += 0.5 * (b - a) * (f[k] + f[k - 1]);
    moment += (b - a) / 6.0 * (a * f[k - 1] + 4.0 * m * 0.5 * (f[k] + f[k - 1]) + b * f[k]);  // ∫ s f ds, exact
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);

  aero::StripParams strip;  // nose at 5 m, tail at -7 m
  aero::LoadDistributionTable table;
  table.beta_deg = {10.0};
  table.s = s;
  table.f = f;
  const aero::QuasiSteadyParams p;
  const aero::StripTheory provider(p, plateau_band(), strip, table);
  const aero::QuasiSteady qs(p, plateau_band());
  BodyKinematics k;
  k.X = 500.0;
  k.U = 25.1;
  const crosswind::AeroLoads a = provider.evaluate(k), b = qs.evaluate(k);
  EXPECT_NEAR(a.Fw, b.Fw, 1e-12 * std::fabs(b.Fw));
  EXPECT_NEAR(a.Mw / a.Fw, strip.x_nose - moment, 1e-9);
  double sum = 0.0, first = 0.0;
  for (std::size_t i = 0; i < force.size(); ++i) {
    sum += force[i];
    first += force[i] * (i + 0.5) * length / force.size();
  }
  const double centroid = strip.x_nose - first / sum;
  std::printf("[ measured ] centre of pressure %.5f m from the table, %.5f m from the slice forces\n", a.Mw / a.Fw,
              centroid);
  EXPECT_NEAR(a.Mw / a.Fw, centroid, 0.01);  // measured 1e-3 m: the half-slices held at the ends

  std::vector<double> none{1.0, -2.0, 0.5};
  EXPECT_FALSE(aero::side_force_density(none, length, s, f));
}
