#pragma once
/// \file magic_formula.hpp
/// \brief `MagicFormula`: the PAC2002 (Pacejka 2002, MF-Tyre 5.2) pure side-slip lateral
/// force and aligning torque, at zero camber and zero longitudinal slip.
///
/// With a = alpha_ISO, dfz = (Fz − Fz0')/Fz0', Fz0' = LFZO·FNOMIN (Pacejka, "Tire and
/// Vehicle Dynamics", 2nd ed., eqs 4.E19–4.E49, camber γ = 0, all ζ = 1):
///
///   SHy = (PHY1 + PHY2·dfz)·LHY                 SVy = Fz·(PVY1 + PVY2·dfz)·LVY·LMUY
///   Ky  = PKY1·Fz0'·sin(2·atan(Fz/(PKY2·Fz0')))·LKY
///   Cy  = PCY1·LCY    Dy = (PDY1 + PDY2·dfz)·LMUY·Fz    By = Ky/(Cy·Dy)
///   ay  = a + SHy     Ey = (PEY1 + PEY2·dfz)·(1 − PEY3·sgn(ay))·LEY  (≤ 1)
///   Fy0 = Dy·sin(Cy·atan(By·ay − Ey·(By·ay − atan(By·ay)))) + SVy
///
///   SHt = QHZ1 + QHZ2·dfz       at = a + SHt
///   Bt  = (QBZ1 + QBZ2·dfz + QBZ3·dfz²)·LKY/LMUY    Ct = QCZ1
///   Dt  = Fz·(QDZ1 + QDZ2·dfz)·(R0/Fz0')·LTR
///   Et  = (QEZ1 + QEZ2·dfz + QEZ3·dfz²)·(1 + QEZ4·(2/π)·atan(Bt·Ct·at))  (≤ 1)
///   t   = Dt·cos(Ct·atan(Bt·at − Et·(Bt·at − atan(Bt·at))))·cos(a)
///   SHf = SHy + SVy/Ky          ar = a + SHf
///   Br  = QBZ9·LKY/LMUY + QBZ10·By·Cy     Dr = Fz·R0·(QDZ6 + QDZ7·dfz)·LRES·LMUY
///   Mzr = Dr·cos(atan(Br·ar))·cos(a)      Mz0 = −t·Fy0 + Mzr
///
/// Vx-independent: cos'(a) = Vcx/Vc is taken as cos(a), and the source's low-speed
/// corrections (VXLOW) and friction decay with speed are left out; the vehicle runs at
/// 25 m/s. The data set's ISO forces and moments are already in crosswind's axes (x forward,
/// y left, z up); only the slip angle changes sign (alpha = −a) for the LEFT tire the set
/// was measured on, and the right tire is its mirror image (tire_contract.hpp).

#include <cmath>

#include <crosswind/core/error.hpp>
#include <crosswind/vehicle/tire/pac2002_params.hpp>
#include <crosswind/vehicle/tire/tire_contract.hpp>

namespace crosswind::vehicle::tire {

/// \brief The load-dependent lateral Magic Formula coefficients at one load, in the data
/// set's ISO convention (By, Ky < 0 for the usual PKY1 < 0).
struct LateralCoefficients {
  double dfz = 0; ///< normalized load change (Fz − Fz0')/Fz0' [-]
  double SHy = 0; ///< horizontal shift [rad]
  double SVy = 0; ///< vertical shift [N]
  double Ky = 0;  ///< cornering stiffness By·Cy·Dy at ay = 0 [N/rad]
  double By = 0;  ///< stiffness factor [1/rad]
  double Cy = 0;  ///< shape factor [-]
  double Dy = 0;  ///< peak factor [N]
  double Ey_positive = 0; ///< curvature factor for ay > 0 [-]
  double Ey_negative = 0; ///< curvature factor for ay < 0 [-]
};

/// \brief PAC2002 pure side-slip tire (see the file documentation for the equations).
class MagicFormula {
public:
  static constexpr const char* name = "magic_formula";

  /// \brief The embedded 315/80 R22.5 truck tire (`pac2002_truck_315_80R22_5()`).
  MagicFormula() : MagicFormula(pac2002_truck_315_80R22_5()) {}

  /// \brief A tire from a PAC2002 data set (ISO convention, measured LEFT).
  /// \param params checked: FNOMIN, LFZO, R0, PCY1, LMUY, LKY > 0, PKY1 < 0 (ISO sign), PKY2 != 0.
  explicit MagicFormula(const Pac2002Params& params) : p_(params) {
    CROSSWIND_REQUIRE(p_.fnomin > 0, "PAC2002 FNOMIN must be positive, got {} N", p_.fnomin);
    CROSSWIND_REQUIRE(p_.lfzo > 0, "PAC2002 LFZO must be positive, got {}", p_.lfzo);
    CROSSWIND_REQUIRE(p_.unloaded_radius > 0, "PAC2002 UNLOADED_RADIUS must be positive, got {} m",
                      p_.unloaded_radius);
    CROSSWIND_REQUIRE(p_.pcy1 > 0, "PAC2002 PCY1 must be positive, got {}", p_.pcy1);
    CROSSWIND_REQUIRE(p_.lmuy > 0 && p_.lky > 0, "PAC2002 LMUY and LKY must be positive, got {} and {}", p_.lmuy,
                      p_.lky);
    CROSSWIND_REQUIRE(p_.pky1 < 0,
                      "PAC2002 PKY1 must be negative (ISO convention: Fy < 0 for a positive slip angle), got {}; "
                      "a data set in another sign convention must be converted first",
                      p_.pky1);
    CROSSWIND_REQUIRE(p_.pky2 != 0, "PAC2002 PKY2 must not be zero");
    precompute();
  }

  const Pac2002Params& params() const noexcept { return p_; }

  /// \brief Lateral force and aligning torque (contract in tire_contract.hpp).
  /// \param Fz vertical load [N]; \param alpha slip angle [rad] (crosswind convention);
  /// \param side mounting side (the data set's tire is the left one).
  TireForces evaluate(double Fz, double alpha, Side side) const noexcept {
    if (!(Fz > 0)) return {};
    const double s = mirror_sign(side);
    const Load l = at_load(Fz);
    const double a = -s * alpha;

    // Lateral force.
    const double ay = a + l.SHy;
    const double Ey = ay < 0 ? l.Ey_negative : l.Ey_positive;
    const double xy = l.By * ay;
    const double Fy0 = l.Dy * std::sin(c_.Cy * std::atan(xy - Ey * (xy - std::atan(xy)))) + l.SVy;

    // Pneumatic trail.
    const double at = a + l.SHt;
    const double xt = l.Bt * at;
    double Et = l.Et0 * (1.0 + c_.qez4_2_pi * std::atan(xt * c_.Ct));
    if (Et > 1.0) Et = 1.0;
    const double cos_a = std::cos(a);
    const double t = l.Dt * std::cos(c_.Ct * std::atan(xt - Et * (xt - std::atan(xt)))) * cos_a;

    // Residual torque; Cr = 1, so cos(Cr·atan(x)) = 1/sqrt(1 + x²).
    const double xr = l.Br * (a + l.SHf);
    const double Mzr = l.Dr * cos_a / std::sqrt(1.0 + xr * xr);

    return {s * Fy0, s * (-t * Fy0 + Mzr)};
  }

  /// \brief dFy/dalpha at a given slip angle, analytic [N/rad] (crosswind convention).
  double slip_stiffness(double Fz, double alpha, Side side = Side::left) const noexcept {
    if (!(Fz > 0)) return 0.0;
    const Load l = at_load(Fz);
    const double a = -mirror_sign(side) * alpha;
    const double ay = a + l.SHy;
    const double Ey = ay < 0 ? l.Ey_negative : l.Ey_positive;
    const double x = l.By * ay;
    const double u = x - Ey * (x - std::atan(x));
    const double du_dx = 1.0 - Ey + Ey / (1.0 + x * x);
    // Fy = s·Fy0(a), a = −s·alpha: dFy/dalpha = −dFy0/da whatever the side.
    return -l.Dy * c_.Cy * std::cos(c_.Cy * std::atan(u)) / (1.0 + u * u) * du_dx * l.By;
  }

  /// \brief Cornering stiffness dFy/dalpha at alpha = 0 [N/rad] (the slope an axle of two
  /// mirrored tires sees). It is By·Cy·Dy reduced by the shift SHy, about 0.2 % at FNOMIN.
  double cornering_stiffness(double Fz) const noexcept { return slip_stiffness(Fz, 0.0); }

  /// \brief The lateral coefficients at load Fz [N] (ISO convention), for checks and plots.
  LateralCoefficients lateral_coefficients(double Fz) const noexcept {
    const Load l = at_load(Fz);
    return {l.dfz, l.SHy, l.SVy, l.Ky, l.By, c_.Cy, l.Dy, l.Ey_positive, l.Ey_negative};
  }

private:
  // Load-independent products of coefficients and scale factors, formed once so that
  // evaluate does only the load- and slip-dependent work.
  struct Constants {
    double fz0 = 0, inv_fz0 = 0;
    double shy0 = 0, shy1 = 0, svy0 = 0, svy1 = 0;
    double mu0 = 0, mu1 = 0, Cy = 0;
    double ey0 = 0, ey1 = 0, ey_pos = 0, ey_neg = 0;
    double ky = 0, inv_ky_load = 0;
    double sht0 = 0, sht1 = 0, bt0 = 0, bt1 = 0, bt2 = 0, Ct = 0;
    double dt0 = 0, dt1 = 0, et0 = 0, et1 = 0, et2 = 0, qez4_2_pi = 0;
    double br0 = 0, br1 = 0, dr0 = 0, dr1 = 0;
  };
  // The load-dependent coefficients; shared by evaluate and slip_stiffness.
  struct Load {
    double dfz, SHy, SVy, Ky, Dy, By, Ey_positive, Ey_negative;
    double SHt, Bt, Dt, Et0, SHf, Br, Dr;
  };

  void precompute() {
    constexpr double two_over_pi = 0.63661977236758134308;
    const Pac2002Params& p = p_;
    c_.fz0 = p.fnomin * p.lfzo;
    c_.inv_fz0 = 1.0 / c_.fz0;
    c_.shy0 = p.phy1 * p.lhy;
    c_.shy1 = p.phy2 * p.lhy;
    c_.svy0 = p.pvy1 * p.lvy * p.lmuy;
    c_.svy1 = p.pvy2 * p.lvy * p.lmuy;
    c_.mu0 = p.pdy1 * p.lmuy;
    c_.mu1 = p.pdy2 * p.lmuy;
    c_.Cy = p.pcy1 * p.lcy;
    c_.ey0 = p.pey1 * p.ley;
    c_.ey1 = p.pey2 * p.ley;
    c_.ey_pos = 1.0 - p.pey3;
    c_.ey_neg = 1.0 + p.pey3;
    c_.ky = p.pky1 * c_.fz0 * p.lky;
    c_.inv_ky_load = 1.0 / (p.pky2 * c_.fz0);
    c_.sht0 = p.qhz1;
    c_.sht1 = p.qhz2;
    const double ky_over_mu = p.lky / p.lmuy;
    c_.bt0 = p.qbz1 * ky_over_mu;
    c_.bt1 = p.qbz2 * ky_over_mu;
    c_.bt2 = p.qbz3 * ky_over_mu;
    c_.Ct = p.qcz1;
    const double r0_fz0 = p.unloaded_radius * c_.inv_fz0 * p.ltr;
    c_.dt0 = p.qdz1 * r0_fz0;
    c_.dt1 = p.qdz2 * r0_fz0;
    c_.et0 = p.qez1;
    c_.et1 = p.qez2;
    c_.et2 = p.qez3;
    c_.qez4_2_pi = p.qez4 * two_over_pi;
    c_.br0 = p.qbz9 * ky_over_mu;
    c_.br1 = p.qbz10 * c_.Cy;
    const double dr_scale = p.unloaded_radius * p.lres * p.lmuy;
    c_.dr0 = p.qdz6 * dr_scale;
    c_.dr1 = p.qdz7 * dr_scale;
  }

  Load at_load(double Fz) const noexcept {
    Load l;
    l.dfz = (Fz - c_.fz0) * c_.inv_fz0;
    const double dfz = l.dfz;
    l.SHy = c_.shy0 + c_.shy1 * dfz;
    l.SVy = Fz * (c_.svy0 + c_.svy1 * dfz);
    l.Dy = (c_.mu0 + c_.mu1 * dfz) * Fz;
    // sin(2·atan(x)) = 2x/(1 + x²): no trigonometry for the load dependence of Ky.
    const double x = Fz * c_.inv_ky_load;
    l.Ky = c_.ky * 2.0 * x / (1.0 + x * x);
    const double Ky = l.Ky;
    // Dy > 0 for any load the fit covers; the guard only keeps a lifted wheel finite.
    const double CD = c_.Cy * l.Dy;
    l.By = CD != 0 ? Ky / CD : 0.0;
    const double ey = c_.ey0 + c_.ey1 * dfz;
    l.Ey_positive = ey * c_.ey_pos;
    l.Ey_negative = ey * c_.ey_neg;
    if (l.Ey_positive > 1.0) l.Ey_positive = 1.0;
    if (l.Ey_negative > 1.0) l.Ey_negative = 1.0;
    l.SHt = c_.sht0 + c_.sht1 * dfz;
    l.Bt = c_.bt0 + dfz * (c_.bt1 + dfz * c_.bt2);
    l.Dt = Fz * (c_.dt0 + c_.dt1 * dfz);
    l.Et0 = c_.et0 + dfz * (c_.et1 + dfz * c_.et2);
    l.SHf = l.SHy + (Ky != 0 ? l.SVy / Ky : 0.0);
    l.Br = c_.br0 + c_.br1 * l.By;
    l.Dr = Fz * (c_.dr0 + c_.dr1 * dfz);
    return l;
  }

  Pac2002Params p_;
  Constants c_;
};

} // namespace crosswind::vehicle::tire
