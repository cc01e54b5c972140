// Physics checks of the tire family against hand calculations from the PAC2002 formulas
// for the shipped 315/80 R22.5 data set (the numbers of docs/_sections/tires.md).
#include <crosswind/vehicle/tire.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "tire_test_support.hpp"

namespace tire = crosswind::vehicle::tire;

namespace {

const double pi = std::acos(-1.0);

// The PAC2002 pure side-slip formulas written out a second time, literally as in Pacejka
// (2nd ed., 4.E19–4.E49, zero camber, all scale factors 1), in the ISO convention of the
// data set, without any of the precomputation of MagicFormula.
struct Reference {
  tire::Pac2002Params p = tire::pac2002_truck_315_80R22_5();

  double dfz(double Fz) const { return (Fz - p.fnomin) / p.fnomin; }
  double Ky(double Fz) const { return p.pky1 * p.fnomin * std::sin(2.0 * std::atan(Fz / (p.pky2 * p.fnomin))); }
  double Dy(double Fz) const { return (p.pdy1 + p.pdy2 * dfz(Fz)) * Fz; }
  double SHy(double Fz) const { return p.phy1 + p.phy2 * dfz(Fz); }
  double SVy(double Fz) const { return Fz * (p.pvy1 + p.pvy2 * dfz(Fz)); }
  double By(double Fz) const { return Ky(Fz) / (p.pcy1 * Dy(Fz)); }

  double Fy_iso(double Fz, double a) const {
    const double ay = a + SHy(Fz);
    const double Ey = std::min(1.0, (p.pey1 + p.pey2 * dfz(Fz)) * (1.0 - p.pey3 * (ay < 0 ? -1.0 : 1.0)));
    const double B = By(Fz);
    return Dy(Fz) * std::sin(p.pcy1 * std::atan(B * ay - Ey * (B * ay - std::atan(B * ay)))) + SVy(Fz);
  }
  double trail(double Fz, double a) const {
    const double d = dfz(Fz);
    const double at = a + p.qhz1 + p.qhz2 * d;
    const double Bt = p.qbz1 + p.qbz2 * d + p.qbz3 * std::pow(d, 2);
    const double Ct = p.qcz1;
    const double Dt = Fz * (p.qdz1 + p.qdz2 * d) * p.unloaded_radius / p.fnomin;
    const double Et =
        std::min(1.0, (p.qez1 + p.qez2 * d + p.qez3 * std::pow(d, 2)) * (1.0 + p.qez4 * (2.0 / pi) * std::atan(Bt * Ct * at)));
    return Dt * std::cos(Ct * std::atan(Bt * at - Et * (Bt * at - std::atan(Bt * at)))) * std::cos(a);
  }
  double Mz_iso(double Fz, double a) const {
    const double d = dfz(Fz);
    const double ar = a + SHy(Fz) + SVy(Fz) / Ky(Fz);
    const double Br = p.qbz9 + p.qbz10 * By(Fz) * p.pcy1;
    const double Dr = Fz * p.unloaded_radius * (p.qdz6 + p.qdz7 * d);
    const double Mzr = Dr * std::cos(std::atan(Br * ar)) * std::cos(a);
    return -trail(Fz, a) * Fy_iso(Fz, a) + Mzr;
  }
};

// Simpson's rule on [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// Zero of a function known to change sign on [lo, hi], by bisection to round-off.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  const bool rising = f(hi) > f(lo);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0) == rising ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace

TEST(MagicFormulaVerification, CorneringStiffnessAndPeakAtNominalLoadByHand) {
  const tire::MagicFormula mf;
  const double Fz = 35000.0; // = FNOMIN, so dfz = 0
  // Hand calculation: |K| = |PKY1|·Fz0·sin(2·atan(1/PKY2))
  //   = 10.289 · 35000 · sin(2·atan(0.2999130)) = 360115 · 0.5503255 = 198180.5 N/rad;
  // Dy = PDY1·Fz = 0.73957 · 35000 = 25884.95 N; SVy = PVY1·Fz = 532.56 N.
  const double K_hand = 10.289 * 35000.0 * std::sin(2.0 * std::atan(35000.0 / (3.3343 * 35000.0)));
  const double Dy_hand = 0.73957 * 35000.0;
  const double SVy_hand = 0.015216 * 35000.0;
  EXPECT_NEAR(K_hand, 198180.5, 0.1);
  EXPECT_NEAR(Dy_hand, 25884.95, 1e-9);

  const tire::LateralCoefficients c = mf.lateral_coefficients(Fz);
  EXPECT_NEAR(c.Ky, -K_hand, 1e-12 * K_hand); // ISO sign: Ky < 0
  EXPECT_NEAR(c.Dy, Dy_hand, 1e-12 * Dy_hand);
  EXPECT_NEAR(c.SVy, SVy_hand, 1e-12 * SVy_hand);
  EXPECT_NEAR(c.SHy, 0.0056509, 1e-15);

  // The slope where the sine's argument vanishes (a_ISO = −SHy, i.e. alpha = +SHy) is
  // By·Cy·Dy = |K| exactly; a central difference with h = 1e-6 rad has truncation error
  // ~ h²·|F'''|/6 ~ 1e-9 relative, so 1e-4 is a wide margin.
  const auto Fy = [&](double a) { return mf.evaluate(Fz, a, tire::Side::left).Fy; };
  const double h = 1e-6;
  const double a_sin0 = c.SHy;
  EXPECT_NEAR((Fy(a_sin0 + h) - Fy(a_sin0 - h)) / (2 * h), K_hand, 1e-4 * K_hand);

  // Around the zero-force slip angle (SVy moves it away from a_sin0, to about 0.00296 rad)
  // the slope is smaller than |K| by 4.2e-4 (cos of the sine's argument and the curvature
  // term): the FD slope agrees with the analytic slope there within 1e-4, and with |K|
  // within 1e-3.
  const double a_zero = bisect(Fy, -0.05, 0.05);
  EXPECT_NEAR(Fy(a_zero), 0.0, 1e-6);
  EXPECT_NEAR(a_zero, 0.0029633, 1e-6);
  const double fd_zero = (Fy(a_zero + h) - Fy(a_zero - h)) / (2 * h);
  EXPECT_NEAR(fd_zero, mf.slip_stiffness(Fz, a_zero), 1e-4 * K_hand);
  EXPECT_NEAR(fd_zero, K_hand, 1e-3 * K_hand);

  // cornering_stiffness is the analytic slope at alpha = 0: FD agrees to truncation error.
  EXPECT_NEAR((Fy(h) - Fy(-h)) / (2 * h), mf.cornering_stiffness(Fz), 1e-6 * K_hand);
  EXPECT_NEAR(mf.cornering_stiffness(Fz), 197809.1, 0.5); // 0.19 % below |K|, from SHy

  // Peak of |Fy| over a fine sweep = Dy + SVy (Cy = 1.59 > 1, so sin reaches 1; SVy > 0
  // adds on the side where Fy_ISO > 0, i.e. alpha > 0). Step 1e-5 rad near a smooth
  // maximum misses it by ~(1e-5)²·|F''|/8 ~ 1e-7 N: 1e-3 relative is the requested bound.
  double peak = 0, a_peak = 0;
  for (double a = -0.8; a <= 0.8; a += 1e-5)
    if (std::abs(Fy(a)) > peak) {
      peak = std::abs(Fy(a));
      a_peak = a;
    }
  EXPECT_NEAR(peak, Dy_hand + SVy_hand, 1e-3 * (Dy_hand + SVy_hand));
  EXPECT_NEAR(peak, 26417.51, 0.01);
  EXPECT_NEAR(a_peak, 0.4053, 1e-3); // peak slip of the truck tire: about 23°
}

TEST(MagicFormulaVerification, MatchesTheFormulasWrittenOutIndependently) {
  // Same equations, different arithmetic (pow, sin(2·atan), cos(atan)): agreement to a
  // few ulps of the largest term, 1e-11 relative plus 1e-9 absolute for values near 0.
  const tire::MagicFormula mf;
  const Reference ref;
  for (double Fz : {1750.0, 9000.0, 17500.0, 35000.0, 52500.0, 78750.0})
    for (double a : {-0.6, -0.2, -0.05, -0.004, 0.0, 0.003, 0.02, 0.1, 0.35}) {
      // Left tire: alpha = −a_ISO, forces in the same axes.
      const auto l = mf.evaluate(Fz, a, tire::Side::left);
      const double fy = ref.Fy_iso(Fz, -a), mz = ref.Mz_iso(Fz, -a);
      EXPECT_NEAR(l.Fy, fy, 1e-11 * std::abs(fy) + 1e-9) << "Fz " << Fz << " alpha " << a;
      EXPECT_NEAR(l.Mz, mz, 1e-11 * std::abs(mz) + 1e-9) << "Fz " << Fz << " alpha " << a;
      // Right tire: the mirror image, Fy_R(alpha) = −Fy_ISO(alpha).
      const auto r = mf.evaluate(Fz, a, tire::Side::right);
      EXPECT_NEAR(r.Fy, -ref.Fy_iso(Fz, a), 1e-11 * std::abs(fy) + 1e-9);
      EXPECT_NEAR(r.Mz, -ref.Mz_iso(Fz, a), 1e-11 * std::abs(mz) + 1e-9);
    }
}

TEST(MagicFormulaVerification, SlipStiffnessIsTheDerivative) {
  // Central differences, h = 1e-6 rad: truncation ~1e-9, round-off ~1e-16·|Fy|/h ~ 1e-5 N/rad.
  const tire::MagicFormula mf;
  const double h = 1e-6;
  for (double Fz : {5000.0, 20000.0, 35000.0, 60000.0})
    for (double a : {-0.3, -0.02, 0.001, 0.05, 0.25})
      for (auto side : {tire::Side::left, tire::Side::right}) {
        const double fd =
            (mf.evaluate(Fz, a + h, side).Fy - mf.evaluate(Fz, a - h, side).Fy) / (2 * h);
        EXPECT_NEAR(mf.slip_stiffness(Fz, a, side), fd, 1e-6 * mf.cornering_stiffness(Fz)) << Fz << " " << a;
      }
}

TEST(LinearVerification, DefaultsAreTheLeastSquaresFitToPac2002) {
  // Re-derive the defaults: continuous least squares over 0..FNOMIN of C(Fz) = Fz·(c1 −
  // c2·Fz) to |Ky(Fz)|, and of the trail quadratic about FNOMIN (through t_p(FNOMIN)) to the
  // PAC2002 trail at alpha = 0. Simpson with 2000 intervals is exact to ~1e-10 here; the
  // defaults carry 6 significant digits: 1e-5 relative.
  const tire::MagicFormula mf;
  const double F0 = 35000.0;
  const auto K = [&](double F) { return F > 0 ? -mf.lateral_coefficients(F).Ky : 0.0; };
  const auto integral = [&](const std::function<double(double)>& f) { return simpson(f, 0.0, F0, 2000); };
  {
    // Normal equations for the basis {F, −F²}.
    const double a11 = integral([](double F) { return F * F; });
    const double a12 = integral([](double F) { return -F * F * F; });
    const double a22 = integral([](double F) { return F * F * F * F; });
    const double b1 = integral([&](double F) { return K(F) * F; });
    const double b2 = integral([&](double F) { return -K(F) * F * F; });
    const double det = a11 * a22 - a12 * a12;
    const double c1 = (b1 * a22 - a12 * b2) / det, c2 = (a11 * b2 - a12 * b1) / det;
    const tire::LinearParams p;
    EXPECT_NEAR(p.c1, c1, 1e-5 * c1);
    EXPECT_NEAR(p.c2, c2, 1e-5 * c2);
  }
  {
    const auto t = [&](double F) { return F > 0 ? Reference{}.trail(F, 0.0) : 0.0; };
    const double tn = t(F0);
    const auto d = [&](double F) { return F - F0; };
    const double a11 = integral([&](double F) { return std::pow(d(F), 2); });
    const double a12 = integral([&](double F) { return std::pow(d(F), 3); });
    const double a22 = integral([&](double F) { return std::pow(d(F), 4); });
    const double b1 = integral([&](double F) { return (t(F) - tn) * d(F); });
    const double b2 = integral([&](double F) { return (t(F) - tn) * d(F) * d(F); });
    const double det = a11 * a22 - a12 * a12;
    const double s = (b1 * a22 - a12 * b2) / det, q = (a11 * b2 - a12 * b1) / det;
    const tire::LinearParams p;
    EXPECT_NEAR(p.trail, tn, 1e-5 * tn);
    EXPECT_NEAR(p.trail_load_slope, s, 1e-5 * std::abs(s));
    EXPECT_NEAR(p.trail_load_curvature, q, 1e-5 * std::abs(q));
  }
}

TEST(LinearVerification, CorneringStiffnessCloseToPac2002) {
  // Fit errors found: +0.73 % at 10 kN, −0.28 % at 20 kN, −0.05 % at 30 kN, +0.49 % at
  // 35 kN (the largest inside 1..35 kN is +2.8 % at 1 kN, 3.1 % at 0.1 kN, where the force
  // is tiny). 1 % bounds the three loads.
  const tire::Linear linear;
  const tire::MagicFormula mf;
  for (double Fz : {10000.0, 20000.0, 30000.0}) {
    const double K = -mf.lateral_coefficients(Fz).Ky;
    EXPECT_NEAR(linear.cornering_stiffness(Fz), K, 0.01 * K) << "Fz " << Fz;
  }
  // The trail follows PAC2002 within 0.065 % from 2.5 to 60 kN (measured; 0.4 % at 1 kN).
  for (double Fz : {2500.0, 10000.0, 17500.0, 35000.0, 60000.0}) {
    const double t = Reference{}.trail(Fz, 0.0);
    EXPECT_NEAR(linear.pneumatic_trail(Fz), t, 1e-3 * t) << "Fz " << Fz;
  }
}

TEST(TableVerification, ShippedTableAtItsNodesIsTheMagicFormula) {
  // The shipped CSV was written by tire_table from the embedded set with 10 significant
  // digits: at the nodes (as read back) the MagicFormula must agree to 5e-10 relative.
  const tire::Table table = tire::Table::from_csv(crosswind::test::shipped_table_csv());
  const tire::MagicFormula mf;
  EXPECT_TRUE(table.uniform());
  EXPECT_EQ(table.loads().front(), 0.0);
  EXPECT_EQ(table.loads().back(), 60000.0);
  EXPECT_EQ(table.slip_angles().front(), -0.5);
  EXPECT_EQ(table.slip_angles().back(), 0.5);
  for (std::size_t i = 0; i < table.loads().size(); ++i)
    for (std::size_t j = 0; j < table.slip_angles().size(); ++j) {
      const double Fz = table.loads()[i], a = table.slip_angles()[j];
      const auto ref = mf.evaluate(Fz, a, tire::Side::left);
      const auto got = table.evaluate(Fz, a, tire::Side::left);
      ASSERT_NEAR(got.Fy, ref.Fy, 1e-9 * std::abs(ref.Fy) + 1e-9) << "Fz " << Fz << " alpha " << a;
      ASSERT_NEAR(got.Mz, ref.Mz, 1e-9 * std::abs(ref.Mz) + 1e-9) << "Fz " << Fz << " alpha " << a;
    }
}

TEST(TableVerification, ShippedTableBetweenNodesWithinTheInterpolationError) {
  // Bilinear interpolation error in a cell: |e| <= (hF²·|F_FzFz| + ha²·|F_aa|)/8, with the
  // second derivatives of the MagicFormula estimated by central differences at the cell's
  // corners (largest of the four). Evaluated at the cell centres (where the error is
  // largest) and at a quarter point, with a factor 1.5 for the curvature varying inside a
  // cell; the kink-free sign switch of Ey at ay = 0 is a third-order effect.
  const tire::Table table = tire::Table::from_csv(crosswind::test::shipped_table_csv());
  const tire::MagicFormula mf;
  const auto& F = table.loads();
  const auto& A = table.slip_angles();
  double worst_fy = 0, worst_mz = 0;
  for (std::size_t i = 1; i + 2 < F.size(); ++i)
    for (std::size_t j = 1; j + 2 < A.size(); ++j) {
      const double hF = F[i + 1] - F[i], ha = A[j + 1] - A[j];
      double dFF_fy = 0, daa_fy = 0, dFF_mz = 0, daa_mz = 0;
      for (std::size_t ii : {i, i + 1})
        for (std::size_t jj : {j, j + 1}) {
          const auto c = mf.evaluate(F[ii], A[jj], tire::Side::left);
          const auto fp = mf.evaluate(F[ii] + hF, A[jj], tire::Side::left);
          const auto fm = mf.evaluate(F[ii] - hF, A[jj], tire::Side::left);
          const auto ap = mf.evaluate(F[ii], A[jj] + ha, tire::Side::left);
          const auto am = mf.evaluate(F[ii], A[jj] - ha, tire::Side::left);
          dFF_fy = std::max(dFF_fy, std::abs(fp.Fy - 2 * c.Fy + fm.Fy));
          daa_fy = std::max(daa_fy, std::abs(ap.Fy - 2 * c.Fy + am.Fy));
          dFF_mz = std::max(dFF_mz, std::abs(fp.Mz - 2 * c.Mz + fm.Mz));
          daa_mz = std::max(daa_mz, std::abs(ap.Mz - 2 * c.Mz + am.Mz));
        }
      // (h²·|f''|) ≈ |second difference|, so the bound is (ΔFF + Δaa)/8, times 1.5.
      const double bound_fy = 1.5 * (dFF_fy + daa_fy) / 8 + 1e-6;
      const double bound_mz = 1.5 * (dFF_mz + daa_mz) / 8 + 1e-6;
      for (const auto& [u, v] : {std::pair{0.5, 0.5}, std::pair{0.25, 0.75}}) {
        const double Fz = F[i] + u * hF, a = A[j] + v * ha;
        const auto ref = mf.evaluate(Fz, a, tire::Side::left);
        const auto got = table.evaluate(Fz, a, tire::Side::left);
        EXPECT_LE(std::abs(got.Fy - ref.Fy), bound_fy) << "Fz " << Fz << " alpha " << a;
        EXPECT_LE(std::abs(got.Mz - ref.Mz), bound_mz) << "Fz " << Fz << " alpha " << a;
        if (std::abs(a) < 0.1) {
          worst_fy = std::max(worst_fy, std::abs(got.Fy - ref.Fy));
          worst_mz = std::max(worst_mz, std::abs(got.Mz - ref.Mz));
        }
      }
    }
  // In the range a crosswind run uses (|alpha| < 0.1 rad) the table was measured within
  // 9.3 N and 1.1 N·m of the formula (4e-4 of the peak force); a regression guard with
  // some room.
  EXPECT_LT(worst_fy, 15.0);
  EXPECT_LT(worst_mz, 2.0);
}
