#include <crosswind/aero/odd_polynomial.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aero_test_support.hpp"

using crosswind::aero::fit_odd_polynomial;
using crosswind::aero::OddPolynomial;
using crosswind::aero::test::contains;
using crosswind::aero::test::error_of;

namespace {
// The paper's sweep angles: 0, 5, …, 45 degrees.
std::vector<double> sweep() {
  std::vector<double> b;
  for (int i = 0; i <= 9; ++i) b.push_back(5.0 * i);
  return b;
}
std::vector<double> sample(const OddPolynomial& p, const std::vector<double>& beta) {
  std::vector<double> v;
  for (const double b : beta) v.push_back(p(b));
  return v;
}
} // namespace

TEST(AeroFit, RecoversThePaperCoefficients) {
  const auto beta = sweep();
  for (const auto& paper : {OddPolynomial::paper_side_force(), OddPolynomial::paper_yaw_moment()}) {
    const auto fit = fit_odd_polynomial(beta, sample(paper, beta));
    ASSERT_EQ(fit.degree(), 5);
    for (int k = 1; k <= 5; k += 2)
      EXPECT_NEAR(fit.coefficient(k), paper.coefficient(k), 1e-8 * std::fabs(paper.coefficient(k))) << "beta^" << k;
  }
}

TEST(AeroFit, CubicSamplesGiveAVanishingQuinticTerm) {
  const OddPolynomial cubic{0.1, 2e-5};
  const auto beta = sweep();
  const auto fit = fit_odd_polynomial(beta, sample(cubic, beta), 5);
  EXPECT_NEAR(fit.coefficient(1), 0.1, 1e-10 * 0.1);
  EXPECT_NEAR(fit.coefficient(3), 2e-5, 1e-8 * 2e-5);
  // Relative to what a quintic term could contribute at 45°: c5·45⁵ against Cs(45) ~ 6.3.
  EXPECT_LT(std::fabs(fit.coefficient(5)) * std::pow(45.0, 5), 1e-10);
}

TEST(AeroFit, LowerDegreeIsALeastSquaresFit) {
  // A linear fit of a cubic minimises the residual: perturbing the slope raises it.
  const OddPolynomial cubic{0.1, 2e-5};
  const auto beta = sweep();
  const auto value = sample(cubic, beta);
  const auto fit = fit_odd_polynomial(beta, value, 1);
  const auto residual = [&](double c1) {
    double r = 0.0;
    for (std::size_t i = 0; i < beta.size(); ++i) r += std::pow(value[i] - c1 * beta[i], 2);
    return r;
  };
  const double c1 = fit.coefficient(1);
  EXPECT_LT(residual(c1), residual(c1 * (1.0 + 1e-6)));
  EXPECT_LT(residual(c1), residual(c1 * (1.0 - 1e-6)));
}

TEST(AeroFit, RejectsBadInput) {
  const auto beta = sweep();
  const auto value = sample(OddPolynomial::paper_side_force(), beta);
  EXPECT_TRUE(contains(error_of([&] { fit_odd_polynomial(beta, value, 4); }), "odd"));
  EXPECT_TRUE(contains(error_of([&] { fit_odd_polynomial({5.0, 10.0}, {1.0, 2.0}, 5); }), "at least 3 samples"));
  EXPECT_TRUE(contains(error_of([&] { fit_odd_polynomial({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 5); }), "beta = 0"));
  EXPECT_TRUE(contains(error_of([&] { fit_odd_polynomial({5.0, -5.0, 5.0}, {1.0, -1.0, 1.0}, 5); }), "rank"));
  EXPECT_TRUE(contains(error_of([&] { fit_odd_polynomial({5.0}, {1.0, 2.0}); }), "1 yaw angles but 2 values"));
}
