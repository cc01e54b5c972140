#include <crosswind/aero/odd_polynomial.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "aero_test_support.hpp"

using crosswind::aero::OddPolynomial;

TEST(AeroOddPolynomial, PaperCoefficientsAt45Degrees) {
  // Eq 13 and eq 14 by hand: 45³ = 91125, 45⁵ = 184528125.
  const double cs45 = 1.0042e-1 * 45.0 + 9.3349e-6 * 91125.0 - 4.9269e-9 * 184528125.0;
  const double cym45 = 5.8404e-2 * 45.0 - 7.5480e-6 * 91125.0 + 8.1104e-10 * 184528125.0;
  const auto Cs = OddPolynomial::paper_side_force();
  const auto Cym = OddPolynomial::paper_yaw_moment();
  EXPECT_NEAR(Cs(45.0), cs45, 1e-14 * cs45);
  EXPECT_NEAR(Cym(45.0), cym45, 1e-14 * cym45);
  // The values quoted in the design brief, to two decimals.
  EXPECT_NEAR(Cs(45.0), 4.46, 0.005);
  EXPECT_NEAR(Cym(45.0), 2.09, 0.005);
}

TEST(AeroOddPolynomial, IsOddBitForBit) {
  const auto Cs = OddPolynomial::paper_side_force();
  for (double b = -60.0; b <= 60.0; b += 0.37) EXPECT_EQ(Cs(-b), -Cs(b)) << b;
  EXPECT_EQ(Cs(0.0), 0.0);
}

TEST(AeroOddPolynomial, CoefficientAccessAndDegree) {
  const OddPolynomial p{2.0, -3.0, 0.5, 0.25};
  EXPECT_EQ(p.terms(), 4);
  EXPECT_EQ(p.degree(), 7);
  EXPECT_EQ(p.coefficient(1), 2.0);
  EXPECT_EQ(p.coefficient(5), 0.5);
  EXPECT_EQ(p.coefficient(7), 0.25);
  EXPECT_EQ(p.coefficient(2), 0.0);
  EXPECT_EQ(p.coefficient(9), 0.0);
  const double b = 1.3;
  EXPECT_NEAR(p(b), 2.0 * b - 3.0 * b * b * b + 0.5 * std::pow(b, 5) + 0.25 * std::pow(b, 7), 1e-13);
  EXPECT_EQ(OddPolynomial{}(3.0), 0.0);
}

TEST(AeroOddPolynomial, RejectsTooManyCoefficients) {
  const std::vector<double> many(OddPolynomial::max_terms + 1, 1.0);
  const auto message = crosswind::aero::test::error_of([&] { (void)OddPolynomial::from_coefficients(many); });
  EXPECT_TRUE(crosswind::aero::test::contains(message, "at most")) << message;
}
