#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/strip_theory.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "aero_test_support.hpp"

namespace aero = crosswind::aero;
using crosswind::AeroLoads;
using crosswind::BodyKinematics;
using crosswind::aero::test::contains;
using crosswind::aero::test::error_of;
using crosswind::aero::test::plateau_band;
using crosswind::aero::test::TempFile;
using crosswind::wind::CrosswindBand;
using crosswind::wind::CrosswindBandParams;

namespace {
BodyKinematics inside(double psi) {
  BodyKinematics k;
  k.t = 0.4;
  k.X = 500.0;
  k.psi = psi;
  k.U = 25.1;
  k.V = 0.2;
  return k;
}
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }
} // namespace

// (d) A uniform tabulated density (not normalised in the file: the reader rescales it)
// puts the whole side force at mid-length.
TEST(AeroLoadDistribution, UniformTableGivesTheUniformLoad) {
  const TempFile file("uniform", "beta_deg,s,f\n0,0,2\n0,3,2\n0,12,2\n20,0,5\n20,3,5\n20,12,5\n50,0,1\n50,3,1\n50,12,1\n");
  aero::StripParams s; // ℓ = 12 m, x_c = −1 m
  s.distribution_file = file.path();
  const aero::QuasiSteadyParams p;
  const auto band = plateau_band();
  const aero::StripTheory strip(p, band, s);
  for (const double psi : {0.0, 0.05, -0.3}) {
    const AeroLoads loads = strip.evaluate(inside(psi));
    const AeroLoads qs = aero::QuasiSteady(p, band).evaluate(inside(psi));
    EXPECT_LT(rel(loads.Fw, qs.Fw), 1e-12) << psi;
    EXPECT_LT(rel(loads.Mw, -1.0 * qs.Fw), 1e-12) << psi;
  }
}

// The example file tabulates the default density for the default body, so at a tabulated β
// (45° here) it gives eqs 11–14 like the default does.
TEST(AeroLoadDistribution, ExampleFileReproducesTheDefaultAtItsRows) {
  aero::StripParams s;
  s.distribution_file = CROSSWIND_TEST_DATA_DIR "/aero/strip_load_distribution_example.csv";
  const aero::QuasiSteadyParams p;
  const auto band = plateau_band();
  BodyKinematics k = inside(0.0);
  k.V = 0.0;
  k.U = 25.1; // wind 25.1 m/s: β = 45°
  const AeroLoads table = aero::StripTheory(p, band, s).evaluate(k);
  const AeroLoads qs = aero::QuasiSteady(p, band).evaluate(k);
  EXPECT_LT(rel(table.Fw, qs.Fw), 1e-10);
  EXPECT_LT(rel(table.Mw, qs.Mw), 1e-10);
}

TEST(AeroLoadDistribution, InterpolatesLinearlyInBetaBetweenRows) {
  // Rows: all load at the nose end (β = 0) and uniform (β = 90): halfway they average.
  const TempFile file("two_rows", "beta_deg,s,f\n0,0,1\n0,12,0\n90,0,1\n90,12,1\n");
  const TempFile nose("nose", "beta_deg,s,f\n0,0,1\n0,12,0\n");
  aero::StripParams s;
  s.slices = 40;
  const aero::QuasiSteadyParams p;
  // The loads' own β (near 45°, V = 0.2 m/s lowers it) sets the weight between the rows.
  const CrosswindBand band = plateau_band();
  s.distribution_file = file.path();
  const AeroLoads mixed = aero::StripTheory(p, band, s).evaluate(inside(0.0));
  s.distribution_file = nose.path();
  const AeroLoads nose_only = aero::StripTheory(p, band, s).evaluate(inside(0.0));
  // Triangular density 2(ℓ − s)/ℓ²: centroid ℓ/3 from the nose, x = 5 − 4 = 1 m; uniform: x = −1 m.
  EXPECT_LT(rel(nose_only.Mw, 1.0 * nose_only.Fw), 1e-12);
  const double beta_deg = mixed.beta * 180.0 / crosswind::math::pi;
  const double w = beta_deg / 90.0;
  EXPECT_LT(rel(mixed.Mw, ((1.0 - w) * 1.0 + w * -1.0) * mixed.Fw), 1e-12);
}

TEST(AeroLoadDistribution, ErrorsNameTheFileAndRow) {
  const auto load = [](const std::string& text) {
    const TempFile file("bad", text);
    const auto message = error_of([&] { aero::LoadDistributionTable::read(file.path(), 12.0); });
    EXPECT_TRUE(contains(message, file.path())) << message;
    return message;
  };
  EXPECT_TRUE(contains(load("beta_deg,s\n0,0\n0,12\n"), "'f'"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n5,0,1\n"), "at least 2"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n0,12,1\n5,0,1\n"), "rectangular"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n0,12,1\n5,0,1\n7,12,1\n"), "data row 4"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n0,12,1\n5,0,1\n5,11,1\n"), "data row 4"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n0,10,1\n"), "body length 12"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n0,8,1\n0,6,1\n0,12,1\n"), "increase strictly"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n-5,0,1\n-5,12,1\n"), "beta_deg"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n10,0,1\n10,12,1\n5,0,1\n5,12,1\n"), "strictly increasing"));
  EXPECT_TRUE(contains(load("beta_deg,s,f\n0,0,1\n0,12,-1.5\n"), "positive"));
}
