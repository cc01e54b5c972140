#pragma once
/// \file odd_polynomial.hpp
/// \brief Odd polynomials C(β) = c1·β + c3·β³ + c5·β⁵ + … of the aerodynamic yaw angle in
/// DEGREES (the paper's eqs 13, 14), and their least-squares fit to a yaw sweep.

#include <cmath>
#include <initializer_list>
#include <vector>

#include <Eigen/Dense>

#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::aero {

/// \brief An odd polynomial of β [deg]: sum of c_(2j+1)·β^(2j+1), j = 0 … terms()-1.
///
/// Fixed storage, so it is trivially copyable and evaluates without allocating.
class OddPolynomial {
public:
  /// Most odd powers a polynomial may hold (degree up to 2·max_terms − 1).
  static constexpr int max_terms = 8;

  /// The zero polynomial.
  OddPolynomial() = default;

  /// \brief From the coefficients of β, β³, β⁵, … in that order [1/deg^k].
  OddPolynomial(std::initializer_list<double> coefficients) {
    CROSSWIND_REQUIRE(coefficients.size() <= static_cast<std::size_t>(max_terms),
                      "an odd polynomial holds at most {} coefficients, got {}", max_terms, coefficients.size());
    for (const double c : coefficients) c_[terms_++] = c;
  }

  /// \brief From a vector of the coefficients of β, β³, β⁵, … (as read from a case file).
  static OddPolynomial from_coefficients(const std::vector<double>& coefficients) {
    CROSSWIND_REQUIRE(coefficients.size() <= static_cast<std::size_t>(max_terms),
                      "an odd polynomial holds at most {} coefficients, got {}", max_terms, coefficients.size());
    OddPolynomial p;
    for (const double c : coefficients) p.c_[p.terms_++] = c;
    return p;
  }

  /// \brief Side-force coefficient Cs(β) of the paper, eq 13.
  static OddPolynomial paper_side_force() { return {1.0042e-1, 9.3349e-6, -4.9269e-9}; }
  /// \brief Yaw-moment coefficient Cym(β) of the paper, eq 14.
  static OddPolynomial paper_yaw_moment() { return {5.8404e-2, -7.5480e-6, 8.1104e-10}; }

  /// \brief Value at β [deg]. Horner in β² times β, so C(−β) = −C(β) holds bit for bit.
  KOKKOS_INLINE_FUNCTION double operator()(double beta_deg) const {
    const double b2 = beta_deg * beta_deg;
    double acc = 0.0;
    for (int j = terms_ - 1; j >= 0; --j) acc = acc * b2 + c_[j];
    return beta_deg * acc;
  }

  /// Number of odd powers held.
  int terms() const { return terms_; }
  /// Highest power, 2·terms() − 1 (−1 for the zero polynomial with no terms).
  int degree() const { return 2 * terms_ - 1; }
  /// \brief Coefficient of β^power [1/deg^power]; 0 for even powers and those not held.
  double coefficient(int power) const {
    if (power < 1 || power % 2 == 0 || (power - 1) / 2 >= terms_) return 0.0;
    return c_[(power - 1) / 2];
  }

private:
  double c_[max_terms] = {};
  int terms_ = 0;
};

/// \brief Least-squares odd polynomial of the given odd degree through samples (β [deg], value).
///
/// The design matrix has columns β, β³, …; with β up to 45° the β⁵ column is ~2·10⁸ times
/// the β column, so each column is scaled to unit norm before a column-pivoting QR (no
/// normal equations, whose condition number would be the square). A rank-deficient sample
/// set (too few distinct non-zero β) is an error rather than an arbitrary answer.
/// \param beta_deg yaw angles of the samples [deg]
/// \param value coefficient at each angle [-]
/// \param degree odd degree of the polynomial, 1 … 2·max_terms − 1
inline OddPolynomial fit_odd_polynomial(const std::vector<double>& beta_deg, const std::vector<double>& value,
                                        int degree = 5) {
  CROSSWIND_REQUIRE(degree >= 1 && degree % 2 == 1 && degree <= 2 * OddPolynomial::max_terms - 1,
                    "fit degree must be odd, in [1, {}], got {}", 2 * OddPolynomial::max_terms - 1, degree);
  CROSSWIND_REQUIRE(beta_deg.size() == value.size(), "fit: {} yaw angles but {} values", beta_deg.size(),
                    value.size());
  const int terms = (degree + 1) / 2;
  const auto n = static_cast<Eigen::Index>(beta_deg.size());
  CROSSWIND_REQUIRE(n >= terms, "fit of degree {} needs at least {} samples, got {}", degree, terms, n);

  Eigen::MatrixXd a(n, terms);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = beta_deg[static_cast<std::size_t>(i)];
    const double y = value[static_cast<std::size_t>(i)];
    CROSSWIND_REQUIRE(std::isfinite(x) && std::isfinite(y), "fit: sample {} is not finite (beta {}, value {})", i,
                      x, y);
    double power = x;
    for (int j = 0; j < terms; ++j, power *= x * x) a(i, j) = power;
    b(i) = y;
  }
  Eigen::VectorXd scale(terms);
  for (int j = 0; j < terms; ++j) {
    scale(j) = a.col(j).norm();
    CROSSWIND_REQUIRE(scale(j) > 0.0, "fit: every sample has beta = 0, the odd terms are undetermined");
    a.col(j) /= scale(j);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  CROSSWIND_REQUIRE(qr.rank() == terms,
                    "fit of degree {} needs at least {} distinct non-zero |beta| samples (rank {} found)", degree,
                    terms, qr.rank());
  const Eigen::VectorXd scaled = qr.solve(b);
  std::vector<double> c(static_cast<std::size_t>(terms));
  for (int j = 0; j < terms; ++j) c[static_cast<std::size_t>(j)] = scaled(j) / scale(j);
  return OddPolynomial::from_coefficients(c);
}

} // namespace crosswind::aero
