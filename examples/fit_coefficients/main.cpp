// fit_coefficients: least-squares fit of the odd polynomials of eqs 13-14 to a yaw sweep.
//   fit_coefficients SWEEP.csv [--degree N]
// SWEEP.csv has columns beta_deg, Cs, Cym (one row per steady yaw angle, beta in degrees).
// Prints the aero.cs and aero.cym lines of a case file, and the fit's residuals.
#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include <crosswind/aero/odd_polynomial.hpp>
#include <crosswind/core/log.hpp>
#include <crosswind/io/csv.hpp>

namespace cw = crosswind;

namespace {
std::string toml_array(const cw::aero::OddPolynomial& p) {
  std::string s = "[";
  // Ten significant digits: far below the scatter of any yaw sweep, and readable.
  for (int k = 1; k <= p.degree(); k += 2) s += fmt::format("{}{:.10g}", k == 1 ? "" : ", ", p.coefficient(k));
  return s + "]";
}

double rms_residual(const cw::aero::OddPolynomial& p, const std::vector<double>& beta, const std::vector<double>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < beta.size(); ++i) sum += (p(beta[i]) - v[i]) * (p(beta[i]) - v[i]);
  return std::sqrt(sum / static_cast<double>(beta.size()));
}
} // namespace

int main(int argc, char** argv) {
  try {
    std::string path;
    int degree = 5;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--degree" && i + 1 < argc) {
        degree = std::atoi(argv[++i]);
      } else if (a == "--help" || a == "-h" || (!a.empty() && a[0] == '-')) {
        fmt::print("usage: fit_coefficients SWEEP.csv [--degree N]   (columns beta_deg, Cs, Cym)\n");
        return a == "--help" || a == "-h" ? 0 : 1;
      } else {
        path = a;
      }
    }
    CROSSWIND_REQUIRE(!path.empty(), "fit_coefficients: give the yaw-sweep CSV (columns beta_deg, Cs, Cym)");
    const cw::io::CsvTable sweep = cw::io::CsvTable::read(path);
    const auto& beta = sweep.column("beta_deg");
    const auto cs = cw::aero::fit_odd_polynomial(beta, sweep.column("Cs"), degree);
    const auto cym = cw::aero::fit_odd_polynomial(beta, sweep.column("Cym"), degree);
    fmt::print("# least-squares fit of degree {} to {} samples of {} (beta in degrees)\n", degree, beta.size(), path);
    fmt::print("# rms residual: Cs {:.3g}, Cym {:.3g}\n", rms_residual(cs, beta, sweep.column("Cs")),
               rms_residual(cym, beta, sweep.column("Cym")));
    fmt::print("[aero]\ncs = {}\ncym = {}\n", toml_array(cs), toml_array(cym));
    return 0;
  } catch (const std::exception& e) {
    cw::log::error("{}", e.what());
    return 1;
  }
}
