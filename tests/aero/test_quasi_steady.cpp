#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/quasi_steady_fixed_attitude.hpp>
#include <crosswind/aero/strip_theory.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "aero_test_support.hpp"

namespace aero = crosswind::aero;
using crosswind::BodyKinematics;
using crosswind::aero::test::contains;
using crosswind::aero::test::error_of;
using crosswind::aero::test::plateau_band;
using crosswind::wind::CrosswindBand;
using crosswind::wind::CrosswindBandParams;


TEST(AeroQuasiSteady, Eqs11To14At45Degrees) {
  const aero::QuasiSteadyParams p;
  const aero::QuasiSteady qs(p, plateau_band());
  BodyKinematics k;
  k.X = 500.0;
  k.U = 25.1;
  const auto loads = qs.evaluate(k);
  const double qS = 0.5 * 1.2 * 8.5 * 2.0 * 25.1 * 25.1;
  const double beta_deg = loads.beta * 180.0 / crosswind::math::pi;
  EXPECT_NEAR(beta_deg, 45.0, 1e-12);
  EXPECT_NEAR(loads.VR, 25.1 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(loads.Vcw, 25.1);
  EXPECT_NEAR(loads.Fw, qS * p.Cs(beta_deg), 1e-12 * loads.Fw);
  EXPECT_NEAR(loads.Mw, qS * 6.5 * p.Cym(beta_deg), 1e-12 * loads.Mw);
  // Magnitudes: 4.46 and 2.09 times q·S (·L).
  EXPECT_NEAR(loads.Fw / qS, 4.46, 0.005);
  EXPECT_NEAR(loads.Mw / (qS * 6.5), 2.09, 0.005);
}

TEST(AeroQuasiSteady, MomentSignAndReferencePoint) {
  aero::QuasiSteadyParams p;
  BodyKinematics k;
  k.X = 500.0;
  k.U = 25.0;
  k.V = -0.4;
  k.psi = 0.03;
  const auto base = aero::QuasiSteady(p, plateau_band()).evaluate(k);
  p.moment_sign = -1.0;
  p.x_moment_ref = -1.7;
  const auto moved = aero::QuasiSteady(p, plateau_band()).evaluate(k);
  EXPECT_EQ(moved.Fw, base.Fw);
  EXPECT_NEAR(moved.Mw, -base.Mw - 1.7 * base.Fw, 1e-12 * std::fabs(base.Mw));
}

TEST(AeroQuasiSteady, NoWindNoLoad) {
  const aero::QuasiSteady qs(aero::QuasiSteadyParams{}, plateau_band());
  BodyKinematics k;
  k.X = -50.0;
  k.U = 25.0;
  const auto loads = qs.evaluate(k);
  EXPECT_EQ(loads.Fw, 0.0);
  EXPECT_EQ(loads.Mw, 0.0);
  EXPECT_EQ(loads.Vcw, 0.0);
}

TEST(AeroQuasiSteady, VehicleMotionLowersTheLoad) {
  // Drifting with the wind (V > 0) and turning away from it lower β, hence Fw (paper Fig 7a).
  const aero::QuasiSteady qs(aero::QuasiSteadyParams{}, plateau_band());
  BodyKinematics k;
  k.X = 500.0;
  k.U = 25.1;
  const double still = qs.evaluate(k).Fw;
  k.V = 2.0;
  EXPECT_LT(qs.evaluate(k).Fw, still);
}

TEST(AeroQuasiSteadyFixedAttitude, UsesNominalPathOnly) {
  const aero::QuasiSteadyParams p;
  CrosswindBandParams bp;
  bp.x_start = 30.0;
  bp.rise_length = 4.0;
  const CrosswindBand band(bp);
  const double X0 = 0.0, U0 = 25.1;
  const aero::QuasiSteadyFixedAttitude fixed(p, band, X0, U0);
  const aero::QuasiSteady qs(p, band);
  for (double t : {0.0, 1.1, 1.2, 1.25, 2.0, 3.2, 10.0}) {
    BodyKinematics actual;
    actual.t = t;
    actual.X = 7.0 + 20.0 * t;
    actual.Y = 3.0;
    actual.psi = 0.1;
    actual.U = 19.0;
    actual.V = 1.0;
    actual.r = 0.2;
    BodyKinematics nominal;
    nominal.t = t;
    nominal.X = X0 + U0 * t;
    nominal.U = U0;
    const auto a = fixed.evaluate(actual);
    const auto b = qs.evaluate(nominal);
    EXPECT_EQ(a.Fw, b.Fw) << t;
    EXPECT_EQ(a.Mw, b.Mw) << t;
    EXPECT_EQ(a.beta, b.beta) << t;
    EXPECT_EQ(a.VR, b.VR) << t;
    EXPECT_EQ(a.Vcw, b.Vcw) << t;
  }
}

TEST(AeroQuasiSteady, ErrorsNameTheCaseFileKey) {
  const auto band = plateau_band();
  const auto with = [&](auto change) {
    aero::QuasiSteadyParams p;
    change(p);
    return error_of([&] { aero::QuasiSteady{p, band}; });
  };
  EXPECT_TRUE(contains(with([](auto& p) { p.rho = 0.0; }), "aero.rho"));
  EXPECT_TRUE(contains(with([](auto& p) { p.S = -1.0; }), "aero.frontal_area"));
  EXPECT_TRUE(contains(with([](auto& p) { p.L = NAN; }), "aero.reference_length"));
  EXPECT_TRUE(contains(with([](auto& p) { p.moment_sign = 0.5; }), "aero.moment_sign"));
  EXPECT_TRUE(contains(with([](auto& p) { p.x_moment_ref = INFINITY; }), "aero.x_moment_ref"));
  EXPECT_TRUE(contains(with([](auto& p) { p.Cs = aero::OddPolynomial{}; }), "aero.cs"));
  EXPECT_TRUE(contains(with([](auto& p) { p.Cym = aero::OddPolynomial{NAN}; }), "aero.cym"));
  EXPECT_TRUE(contains(error_of([&] { aero::QuasiSteadyFixedAttitude{aero::QuasiSteadyParams{}, band, 0.0, -1.0}; }),
                       "U0"));

  const auto strip = [&](auto change) {
    aero::StripParams s;
    change(s);
    return error_of([&] { aero::StripTheory{aero::QuasiSteadyParams{}, band, s}; });
  };
  EXPECT_TRUE(contains(strip([](auto& s) { s.x_tail = 6.0; }), "aero.strip.x_tail"));
  EXPECT_TRUE(contains(strip([](auto& s) { s.x_nose = NAN; }), "aero.strip.x_nose"));
  EXPECT_TRUE(contains(strip([](auto& s) { s.slices = 0; }), "aero.strip.slices"));
  EXPECT_TRUE(contains(strip([](auto& s) { s.distribution_file = "/nonexistent/d.csv"; }), "/nonexistent/d.csv"));
}
