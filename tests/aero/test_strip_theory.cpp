#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/strip_theory.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace aero = crosswind::aero;
using crosswind::AeroLoads;
using crosswind::BodyKinematics;
using crosswind::wind::CrosswindBand;
using crosswind::wind::CrosswindBandParams;

namespace {

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

CrosswindBand step_band(double x_start) {
  CrosswindBandParams b;
  b.x_start = x_start;
  b.rise_length = 0.0;
  return CrosswindBand(b);
}

BodyKinematics straight(double X, double U) {
  BodyKinematics k;
  k.X = X;
  k.U = U;
  return k;
}

// The default density φ(x) = (1/ℓ)[1 + κ(x − x_c)], κ = 12(x_cp − x_c)/ℓ², and its closed-form
// integrals over [a, b]:
//   ∫φ dx  = (b − a)/ℓ + κ/(2ℓ)·[(b − x_c)² − (a − x_c)²]
//   ∫xφ dx = (b² − a²)/(2ℓ) + (κ/ℓ)·[(b³ − a³)/3 − x_c(b² − a²)/2]
struct LinearDensity {
  double l, xc, kappa;
  double phi(double x) const { return (1.0 + kappa * (x - xc)) / l; }
  double force(double a, double b) const {
    return (b - a) / l + kappa / (2.0 * l) * ((b - xc) * (b - xc) - (a - xc) * (a - xc));
  }
  double moment(double a, double b) const {
    return (b * b - a * a) / (2.0 * l) + kappa / l * ((b * b * b - a * a * a) / 3.0 - xc * (b * b - a * a) / 2.0);
  }
};

} // namespace

// (a) Wholly inside a uniform wind with r = 0 every slice sees the CG's relative wind, and
// the slice integrals of the linear density sum to eqs 11–14 exactly.
TEST(AeroStripTheory, UniformWindReproducesQuasiSteady) {
  CrosswindBandParams bp;
  bp.x_start = 0.0;
  bp.width = 1000.0;
  bp.rise_length = 2.0;
  const CrosswindBand band(bp);
  BodyKinematics k;
  k.t = 1.3;
  k.X = 500.0;
  k.Y = -0.8;
  k.psi = 0.02;
  k.U = 25.0;
  k.V = 0.3;
  for (const double sign : {1.0, -1.0}) {
    for (const double x_ref : {0.0, -1.2}) {
      for (const int n : {1, 7, 120}) {
        aero::QuasiSteadyParams p;
        p.moment_sign = sign;
        p.x_moment_ref = x_ref;
        aero::StripParams s;
        s.slices = n;
        const AeroLoads strip = aero::StripTheory(p, band, s).evaluate(k);
        const AeroLoads qs = aero::QuasiSteady(p, band).evaluate(k);
        EXPECT_LT(rel(strip.Fw, qs.Fw), 1e-12) << sign << " " << x_ref << " " << n;
        EXPECT_LT(rel(strip.Mw, qs.Mw), 1e-12) << sign << " " << x_ref << " " << n;
        EXPECT_EQ(strip.beta, qs.beta);
        EXPECT_EQ(strip.VR, qs.VR);
        EXPECT_EQ(strip.Vcw, qs.Vcw);
      }
    }
  }
}

// (b) Body partly inside an ideal step gust, ψ = V = r = 0: slices ahead of the edge see
// (−U, W), those behind it still air (β = 0, no load). The loads are q·S·Cs(β0) times the
// integrals of φ over the exposed part [x_e, x_nose].
//
// Error bound: every slice wholly on one side of the edge is integrated exactly (uniform
// wind over it, density integrated exactly). The one slice that holds the edge is counted
// whole or not at all according to its midpoint, so the error is the integral over less
// than one slice length: |ΔFw| <= |φ|max·Δx·q·S·|Cs|, |ΔMw| <= |x|max·|φ|max·Δx·q·S·|Cs|,
// first order in Δx.
TEST(AeroStripTheory, PartlyExposedBodyMatchesClosedFormIntegrals) {
  aero::QuasiSteadyParams p;
  p.x_moment_ref = -1.5;
  aero::StripParams s; // x_nose = 5, x_tail = −7, ℓ = 12
  const double U = 25.1, W = 25.1, X = 100.0;
  const double l = s.x_nose - s.x_tail;
  // Edge at 40⅓ slices from the tail for N = 120: the fraction of the edge slice cut off
  // alternates 1/3, 2/3 as N doubles, so the error halves exactly up to O(Δx²).
  const double x_edge = s.x_tail + l * (40.0 + 1.0 / 3.0) / 120.0;
  const CrosswindBand band = step_band(X + x_edge);

  const double beta_deg = std::atan2(W, U) * 180.0 / crosswind::math::pi;
  const double qS = 0.5 * p.rho * p.S * (U * U + W * W);
  const double cs = p.Cs(beta_deg);
  const double x_cp = p.x_moment_ref + p.moment_sign * p.L * p.Cym(beta_deg) / cs;
  const LinearDensity phi{l, 0.5 * (s.x_nose + s.x_tail), 12.0 * (x_cp - 0.5 * (s.x_nose + s.x_tail)) / (l * l)};
  const double F_exact = qS * cs * phi.force(x_edge, s.x_nose);
  const double M_exact = qS * cs * phi.moment(x_edge, s.x_nose);
  const double phi_max = std::max(std::fabs(phi.phi(s.x_nose)), std::fabs(phi.phi(s.x_tail)));
  const double x_max = std::max(std::fabs(s.x_nose), std::fabs(s.x_tail));

  double previous_F = 0.0, previous_M = 0.0;
  for (const int n : {120, 240, 480, 960}) {
    s.slices = n;
    const aero::StripTheory strip(p, band, s);
    const double dx = strip.slice_length();
    const AeroLoads loads = strip.evaluate(straight(X, U));
    const double eF = std::fabs(loads.Fw - F_exact);
    const double eM = std::fabs(loads.Mw - M_exact);
    EXPECT_LE(eF, phi_max * dx * qS * std::fabs(cs)) << n;
    EXPECT_LE(eM, x_max * phi_max * dx * qS * std::fabs(cs)) << n;
    EXPECT_GT(eF, 0.0) << n; // the edge slice is never split evenly here
    if (n > 120) {
      EXPECT_NEAR(std::log2(previous_F / eF), 1.0, 0.1) << n;
      EXPECT_NEAR(std::log2(previous_M / eM), 1.0, 0.1) << n;
    }
    previous_F = eF;
    previous_M = eM;
  }
  // The density the test assumes really is negative near the tail for this x_cp: the
  // closed form must hold there too.
  EXPECT_LT(phi.phi(s.x_tail), phi.phi(s.x_nose));
}

// (c) Nose inside the gust, CG still outside: QuasiSteady sees still air, strip theory the
// entry moment that turns the nose downwind.
TEST(AeroStripTheory, EntryMomentBeforeTheCgEnters) {
  const aero::QuasiSteadyParams p{};
  const aero::StripParams s{};
  CrosswindBandParams bp;
  bp.x_start = 103.0;
  bp.rise_length = 0.0;
  const CrosswindBand band(bp);
  const auto entry = straight(100.0, 25.1); // nose at 105 m inside, CG at 100 m outside
  const AeroLoads qs = aero::QuasiSteady(p, band).evaluate(entry);
  EXPECT_EQ(qs.Fw, 0.0);
  EXPECT_EQ(qs.Mw, 0.0);
  const AeroLoads in = aero::StripTheory(p, band, s).evaluate(entry);
  EXPECT_GT(std::fabs(in.Mw), 0.0);
  EXPECT_GT(in.Fw, 0.0);
  EXPECT_GT(in.Mw, 0.0);
  EXPECT_EQ(in.Vcw, 0.0); // reported at the CG
}

// As the tail leaves, the moment reverses — when the centre of pressure lies close enough to
// mid-length that the default density stays mostly positive on the tail. With the literal
// reading of eq 12 (x_moment_ref = 0) x_cp is ~3 m ahead of the CG, 4 m ahead of mid-length
// (> ℓ/6 = 2 m), the tail half carries a negative density and the exit moment keeps its sign:
// both outcomes are checked, as they are what the model says.
TEST(AeroStripTheory, ExitMomentDependsOnTheCentreOfPressure) {
  const aero::StripParams s{};
  CrosswindBandParams bp;
  bp.x_start = 40.0;
  bp.rise_length = 0.0;
  const CrosswindBand band(bp);
  const auto exit = straight(bp.x_start + bp.width + 1.0, 25.1); // exposed: x in [−7, −1]
  aero::QuasiSteadyParams mid_wheelbase;
  mid_wheelbase.x_moment_ref = -1.5; // x_cp ≈ 1.5 m
  const AeroLoads reversed = aero::StripTheory(mid_wheelbase, band, s).evaluate(exit);
  EXPECT_EQ(aero::QuasiSteady(mid_wheelbase, band).evaluate(exit).Mw, 0.0);
  EXPECT_GT(reversed.Fw, 0.0);
  EXPECT_LT(reversed.Mw, 0.0);
  const AeroLoads literal = aero::StripTheory(aero::QuasiSteadyParams{}, band, s).evaluate(exit);
  EXPECT_GT(literal.Mw, 0.0);
}

TEST(AeroStripTheory, YawRateInStillAirIsDamped) {
  // In still air a yaw rate alone gives each slice a lateral relative velocity −x·r: for the
  // default body and density the resulting moment opposes the rotation (yaw damping).
  CrosswindBandParams bp;
  bp.peak_speed = 0.0;
  const aero::StripTheory strip(aero::QuasiSteadyParams{}, CrosswindBand(bp), aero::StripParams{});
  BodyKinematics k = straight(0.0, 25.0);
  k.r = 0.1;
  const AeroLoads loads = strip.evaluate(k);
  EXPECT_LT(loads.Mw, 0.0);
}
