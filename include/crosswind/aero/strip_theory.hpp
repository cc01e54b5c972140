#pragma once
/// \file strip_theory.hpp
/// \brief Quasi-steady strip theory: the body cut into slices along its length, each slice
/// loaded by its own local crosswind and relative wind, so the yaw moment rises as soon as
/// the nose enters a gust and reverses as the tail leaves it.
///
/// Slice i covers body x in [x_tail + i·Δx, x_tail + (i+1)·Δx], Δx = ℓ/N, midpoint x_i. Its
/// wind is sampled at the midpoint: Vcw_i = Vcw(X + x_i·cosψ, t), relative wind with
/// V → V + x_i·r, β_i, q_i = ½ρV_R,i². Its load is q_i·S·Cs(β_i) times the exact integral of
/// the side-force density φ(x; β_i) over the slice (wind constant per slice, density exact):
///   dF_i = q_i S Cs(β_i) ∫_i φ dx,   dM_i = q_i S Cs(β_i) ∫_i x φ dx.
///
/// Default density: linear along the body, ∫φ dx = 1, centroid at the centre of pressure of
/// eqs 11–14, x_cp(β) = x_ref + σ·L·Cym(β)/Cs(β):
///   φ(x; β) = (1/ℓ)[1 + 12 (x_cp − x_c)(x − x_c)/ℓ²],  x_c = (x_nose + x_tail)/2.
/// It is used as Cs·φ = (1/ℓ)[Cs + 12 (m − x_c·Cs)(x − x_c)/ℓ²], m = x_ref·Cs + σ·L·Cym, which
/// has no 0/0 at β = 0. In a uniform wind with r = 0 the slices sum to eqs 11–14 exactly.
///
/// Tabulated density: a CSV with columns beta_deg, s, f (s = distance from the nose [m] in
/// [0, ℓ], f [1/m]) on a rectangular grid, listed β-block by β-block with the same s nodes in
/// each block; bilinear in (|β|, s), each β row rescaled so ∫f ds = 1; |β| outside the rows
/// takes the nearest row. The load is odd in β through Cs; the moment follows from the table.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <crosswind/aero/aero_contract.hpp>
#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/relative_wind.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/io/csv.hpp>
#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::aero {

/// \brief Geometry and discretisation of the strip-theory body (case-file table [aero.strip]).
struct StripParams {
  double x_nose = 5.0;   ///< body x of the nose, + ahead of the CG [m] (aero.strip.x_nose)
  double x_tail = -7.0;  ///< body x of the tail, − behind the CG [m] (aero.strip.x_tail)
  int slices = 48;       ///< number N of slices of equal length [-] (aero.strip.slices)
  /// CSV file of a tabulated side-force density; empty: the default linear density
  /// (aero.strip.distribution)
  std::string distribution_file;
};

/// \brief Throws crosswind::Error naming the case-file key of the first bad parameter.
inline void validate(const StripParams& p) {
  CROSSWIND_REQUIRE(std::isfinite(p.x_nose), "aero.strip.x_nose must be finite, got {} m", p.x_nose);
  CROSSWIND_REQUIRE(std::isfinite(p.x_tail) && p.x_tail < p.x_nose,
                    "aero.strip.x_tail must lie behind aero.strip.x_nose = {} m, got {} m", p.x_nose, p.x_tail);
  CROSSWIND_REQUIRE(p.slices >= 1, "aero.strip.slices must be at least 1, got {}", p.slices);
}

/// \brief A tabulated side-force density f(|β|, s) along the body.
struct LoadDistributionTable {
  std::vector<double> beta_deg; ///< |β| of the rows [deg], >= 0, strictly increasing
  std::vector<double> s;        ///< distance of the nodes from the nose [m], 0 … ℓ, strictly increasing
  std::vector<double> f;        ///< density shape [1/m], row by row (f[j·s.size() + k] at beta_deg[j], s[k])

  /// \brief Reads columns beta_deg, s, f of a CSV file; errors name the file and the data row.
  /// \param path the CSV file
  /// \param body_length ℓ = x_nose − x_tail [m], which the s nodes must span
  static LoadDistributionTable read(const std::string& path, double body_length) {
    const auto csv = io::CsvTable::read(path);
    const auto& beta = csv.column("beta_deg");
    const auto& s = csv.column("s");
    const auto& f = csv.column("f");
    std::size_t ns = 1;
    while (ns < beta.size() && beta[ns] == beta[0]) ++ns;
    CROSSWIND_REQUIRE(ns >= 2, "{}: the first beta_deg block has {} s node(s), at least 2 are needed", path, ns);
    CROSSWIND_REQUIRE(beta.size() % ns == 0,
                      "{}: {} data rows are not a rectangular grid of {} s nodes per beta_deg value", path,
                      beta.size(), ns);
    const double tol = 1e-6 * body_length;
    LoadDistributionTable t;
    t.s.assign(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(ns));
    for (std::size_t row = 0; row < beta.size(); ++row) {
      const std::size_t block = row / ns;
      const std::size_t k = row % ns;
      if (k == 0) t.beta_deg.push_back(beta[row]);
      CROSSWIND_REQUIRE(beta[row] == t.beta_deg[block],
                        "{}: data row {}: beta_deg = {} inside the block of beta_deg = {} (not a rectangular grid)",
                        path, row + 1, beta[row], t.beta_deg[block]);
      CROSSWIND_REQUIRE(std::fabs(s[row] - t.s[k]) <= tol,
                        "{}: data row {}: s = {} where the first block has s = {} (not a rectangular grid)", path,
                        row + 1, s[row], t.s[k]);
      t.f.push_back(f[row]);
    }
    check_and_normalise(t, body_length, path);
    return t;
  }

  /// \brief Checks the grid, snaps its ends to 0 and ℓ and rescales each row to ∫f ds = 1.
  /// \param where the file (or other origin) named in errors
  static void check_and_normalise(LoadDistributionTable& t, double body_length, const std::string& where) {
    const std::size_t ns = t.s.size();
    const std::size_t nb = t.beta_deg.size();
    CROSSWIND_REQUIRE(ns >= 2 && nb >= 1 && t.f.size() == nb * ns,
                      "{}: a load distribution needs >= 2 s nodes, >= 1 beta row and one f per node (got {}, {}, {})",
                      where, ns, nb, t.f.size());
    const double tol = 1e-6 * body_length;
    CROSSWIND_REQUIRE(std::fabs(t.s.front()) <= tol && std::fabs(t.s.back() - body_length) <= tol,
                      "{}: s must run from 0 (nose) to the body length {} m, got {} … {} m", where, body_length,
                      t.s.front(), t.s.back());
    for (std::size_t k = 1; k < ns; ++k)
      CROSSWIND_REQUIRE(t.s[k] > t.s[k - 1], "{}: s must increase strictly, node {} has s = {} after {}", where,
                        k + 1, t.s[k], t.s[k - 1]);
    for (std::size_t j = 0; j < nb; ++j) {
      CROSSWIND_REQUIRE(t.beta_deg[j] >= 0.0 && (j == 0 || t.beta_deg[j] > t.beta_deg[j - 1]),
                        "{}: beta_deg blocks must be >= 0 and strictly increasing, block {} has {}", where, j + 1,
                        t.beta_deg[j]);
    }
    t.s.front() = 0.0;
    t.s.back() = body_length;
    for (std::size_t j = 0; j < nb; ++j) {
      double integral = 0.0;
      for (std::size_t k = 1; k < ns; ++k)
        integral += 0.5 * (t.s[k] - t.s[k - 1]) * (t.f[j * ns + k] + t.f[j * ns + k - 1]);
      CROSSWIND_REQUIRE(integral > 0.0, "{}: the row beta_deg = {} has integral of f over s = {}, it must be positive",
                        where, t.beta_deg[j], integral);
      for (std::size_t k = 0; k < ns; ++k) t.f[j * ns + k] /= integral;
    }
  }
};

/// \brief Strip-theory provider (see the file comment for the model).
class StripTheory {
public:
  static constexpr const char* name = "strip_theory";

  /// \param params coefficients and reference quantities (validated)
  /// \param band the ground-fixed crosswind
  /// \param strip body extent, slices and optional density file (validated; the file is read here)
  StripTheory(const QuasiSteadyParams& params, const wind::CrosswindBand& band, const StripParams& strip)
      : p_(params), band_(band), strip_(strip) {
    validate(p_);
    validate(strip_);
    init_geometry();
    if (!strip_.distribution_file.empty())
      tabulate(LoadDistributionTable::read(strip_.distribution_file, length_));
  }

  /// \brief As above, with a tabulated density given in memory (checked and normalised here).
  StripTheory(const QuasiSteadyParams& params, const wind::CrosswindBand& band, const StripParams& strip,
              LoadDistributionTable table)
      : p_(params), band_(band), strip_(strip) {
    validate(p_);
    validate(strip_);
    init_geometry();
    LoadDistributionTable::check_and_normalise(table, length_, "load distribution table");
    tabulate(table);
  }

  /// \brief Sum of the slice loads; beta, VR and Vcw are those at the CG, for output.
  AeroLoads evaluate(const BodyKinematics& k) const {
    const double sp = math::sin(k.psi);
    const double cp = math::cos(k.psi);
    const double half_rho_S = 0.5 * p_.rho * p_.S;
    double F = 0.0;
    double M = 0.0;
    for (int i = 0; i < strip_.slices; ++i) {
      const double x = strip_.x_tail + (i + 0.5) * dx_;
      const RelativeWind w = relative_wind(band_(k.X + x * cp, k.t), sp, cp, k.U, k.V + x * k.r);
      const double qS = half_rho_S * w.VR * w.VR;
      const double beta_deg = p_.coefficient_angle(w.beta * deg_per_rad);
      const double cs = p_.Cs(beta_deg);
      if (weights_.empty()) {
        // Cs·φ integrated over the slice: ∫φ = (Δx/ℓ)[1 + k(x_i − x_c)],
        // ∫xφ = (Δx/ℓ)[x_i + k(x_i(x_i − x_c) + Δx²/12)], with Cs·k = K below.
        const double m = p_.x_moment_ref * cs + p_.moment_sign * p_.L * p_.Cym(beta_deg);
        const double K = 12.0 * (m - xc_ * cs) / (length_ * length_);
        const double scale = qS * dx_ / length_;
        F += scale * (cs + K * (x - xc_));
        M += scale * (cs * x + K * (x * (x - xc_) + dx_ * dx_ / 12.0));
      } else {
        // Bilinear in (|β|, s): linear in |β| between the slice integrals of the two rows.
        const double b = math::abs(beta_deg);
        const auto nb = table_beta_.size();
        std::size_t j = 0;
        double t = 0.0;
        if (nb > 1 && b > table_beta_.front()) {
          if (b >= table_beta_.back()) {
            j = nb - 2;
            t = 1.0;
          } else {
            j = static_cast<std::size_t>(std::upper_bound(table_beta_.begin(), table_beta_.end(), b) -
                                         table_beta_.begin()) - 1;
            t = (b - table_beta_[j]) / (table_beta_[j + 1] - table_beta_[j]);
          }
        }
        const std::size_t lo = j * static_cast<std::size_t>(strip_.slices) + static_cast<std::size_t>(i);
        const std::size_t hi = nb > 1 ? lo + static_cast<std::size_t>(strip_.slices) : lo;
        const double load = qS * cs;
        F += load * ((1.0 - t) * weights_[lo] + t * weights_[hi]);
        M += load * ((1.0 - t) * moments_[lo] + t * moments_[hi]);
      }
    }
    const double Vcw = band_(k.X, k.t);
    const RelativeWind cg = relative_wind(Vcw, sp, cp, k.U, k.V);
    AeroLoads out;
    out.Fw = F;
    out.Mw = M;
    out.beta = cg.beta;
    out.VR = cg.VR;
    out.Vcw = Vcw;
    return out;
  }

  const QuasiSteadyParams& params() const { return p_; }
  const StripParams& strip_params() const { return strip_; }
  /// Body length ℓ = x_nose − x_tail [m].
  double length() const { return length_; }
  /// Slice length Δx = ℓ/N [m].
  double slice_length() const { return dx_; }

private:
  void init_geometry() {
    length_ = strip_.x_nose - strip_.x_tail;
    dx_ = length_ / strip_.slices;
    xc_ = 0.5 * (strip_.x_nose + strip_.x_tail);
  }

  // Exact integrals of the piecewise-linear f(s) and of x·f(s) (x = x_nose − s) over each
  // slice and each β row, so evaluate() only interpolates in β.
  void tabulate(const LoadDistributionTable& t) {
    const std::size_t ns = t.s.size();
    const std::size_t n = static_cast<std::size_t>(strip_.slices);
    table_beta_ = t.beta_deg;
    weights_.assign(t.beta_deg.size() * n, 0.0);
    moments_.assign(t.beta_deg.size() * n, 0.0);
    for (std::size_t j = 0; j < t.beta_deg.size(); ++j) {
      const double* f = &t.f[j * ns];
      for (std::size_t i = 0; i < n; ++i) {
        // slice i counts from the tail, as in evaluate(): s from ℓ − (i+1)Δx to ℓ − iΔx
        const double sa = std::max(0.0, length_ - static_cast<double>(i + 1) * dx_);
        const double sb = std::min(length_, length_ - static_cast<double>(i) * dx_);
        double w = 0.0;
        double wm = 0.0;
        for (std::size_t k = 1; k < ns; ++k) {
          const double u = std::max(sa, t.s[k - 1]);
          const double v = std::min(sb, t.s[k]);
          if (v <= u) continue;
          const auto at = [&](double s) {
            return f[k - 1] + (f[k] - f[k - 1]) * (s - t.s[k - 1]) / (t.s[k] - t.s[k - 1]);
          };
          const double fu = at(u), fv = at(v), fm = at(0.5 * (u + v));
          const auto x = [&](double s) { return strip_.x_nose - s; };
          w += 0.5 * (v - u) * (fu + fv);
          // Simpson is exact for the quadratic x·f on a linear piece.
          wm += (v - u) / 6.0 * (x(u) * fu + 4.0 * x(0.5 * (u + v)) * fm + x(v) * fv);
        }
        weights_[j * n + i] = w;
        moments_[j * n + i] = wm;
      }
    }
  }

  QuasiSteadyParams p_;
  wind::CrosswindBand band_;
  StripParams strip_;
  double length_ = 0.0;
  double dx_ = 0.0;
  double xc_ = 0.0;
  std::vector<double> table_beta_; // |β| rows [deg]; empty: default linear density
  std::vector<double> weights_;    // ∫_slice f ds, row by row [-]
  std::vector<double> moments_;    // ∫_slice x f ds, row by row [m]
};

static_assert(check_valid_aero_provider<StripTheory>());

} // namespace crosswind::aero
