#pragma once
/// \file pac2002_params.hpp
/// \brief The PAC2002 (Pacejka 2002 / MF-Tyre 5.2) coefficients that the pure side-slip
/// `MagicFormula` reads, and the embedded truck tire data set.
///
/// Names follow the .tir convention in lower case (PKY1 → `pky1`). Coefficients keep the
/// data set's own sign convention: ISO W-axis system (Fy < 0 for a positive ISO slip angle,
/// so PKY1 < 0), measured on a LEFT-mounted tire; `MagicFormula` maps them to the crosswind
/// contract. Lateral and aligning coefficients are dimensionless unless stated; the camber
/// coefficients are kept for completeness (`MagicFormula` runs at zero camber), as are the
/// combined-slip, relaxation and pressure coefficients of the [lateral] section.


namespace crosswind::vehicle::tire {

/// \brief PAC2002 coefficients of one tire (sections [model], [dimension], [vertical],
/// [lateral], [aligning] of a data file, plus the scaling factors).
///
/// Default-constructed: every coefficient 0, every scaling factor 1 (an empty set that a
/// loader fills). `pac2002_truck_315_80R22_5()` returns the embedded data set.
struct Pac2002Params {
  // [model]
  double longvl = 0; ///< reference speed of the measurement [m/s] (not used: Vx-independent form)
  double vxlow = 0;  ///< low-speed limit of the source model [m/s] (not used: no low-speed corrections)
  // [dimension]
  double unloaded_radius = 0; ///< R0, free tire radius [m]
  double width = 0;           ///< nominal section width [m]
  double aspect_ratio = 0;    ///< nominal aspect ratio [-]
  double rim_radius = 0;      ///< [m]
  double rim_width = 0;       ///< [m]
  // [vertical]
  double fnomin = 0;             ///< FNOMIN, nominal wheel load Fz0 [N]
  double vertical_stiffness = 0; ///< [N/m] (not used by the lateral model)
  double vertical_damping = 0;   ///< [N·s/m] (not used by the lateral model)
  double fzmin = 0;              ///< lower end of the load range of the fit [N]
  double fzmax = 0;              ///< upper end of the load range of the fit [N]
  double ip = 0;                 ///< inflation pressure [Pa] (not used)
  double ip_nom = 0;             ///< nominal inflation pressure [Pa] (not used)
  // [lateral], pure side slip
  double pcy1 = 0; ///< shape factor Cy
  double pdy1 = 0; ///< lateral friction muy at Fz0
  double pdy2 = 0; ///< variation of muy with load
  double pdy3 = 0; ///< variation of muy with camber squared [1/rad²]
  double pey1 = 0; ///< curvature Ey at Fz0
  double pey2 = 0; ///< variation of Ey with load
  double pey3 = 0; ///< asymmetry of Ey: Ey·(1 − pey3·sign(alpha_y))
  double pey4 = 0; ///< variation of the Ey asymmetry with camber [1/rad]
  double pky1 = 0; ///< maximum of Kya/Fz0 (< 0 in the ISO convention)
  double pky2 = 0; ///< load at which Kya peaks, in units of Fz0
  double pky3 = 0; ///< variation of Kya/Fz0 with camber [1/rad]
  double phy1 = 0; ///< horizontal shift SHy at Fz0 [rad]
  double phy2 = 0; ///< variation of SHy with load [rad]
  double phy3 = 0; ///< variation of SHy with camber
  double pvy1 = 0; ///< vertical shift SVy/Fz at Fz0
  double pvy2 = 0; ///< variation of SVy/Fz with load
  double pvy3 = 0; ///< variation of SVy/Fz with camber [1/rad]
  double pvy4 = 0; ///< variation of SVy/Fz with camber and load [1/rad]
  // [lateral], pressure (MF 6.1; 0 in PAC2002), combined slip and relaxation: stored, not used
  double ppy1 = 0, ppy2 = 0, ppy3 = 0, ppy4 = 0;
  double rby1 = 0, rby2 = 0, rby3 = 0, rcy1 = 0, rhy1 = 0, rhy2 = 0;
  double rvy1 = 0, rvy2 = 0, rvy3 = 0, rvy4 = 0, rvy5 = 0, rvy6 = 0, rey1 = 0, rey2 = 0;
  double pty1 = 0, pty2 = 0, pty3 = 0;
  // [aligning], pure side slip
  double qbz1 = 0;  ///< trail slope factor Bt at Fz0
  double qbz2 = 0;  ///< variation of Bt with load
  double qbz3 = 0;  ///< variation of Bt with load squared
  double qbz4 = 0;  ///< variation of Bt with camber [1/rad]
  double qbz5 = 0;  ///< variation of Bt with |camber| [1/rad]
  double qbz9 = 0;  ///< slope factor Br of the residual torque
  double qbz10 = 0; ///< slope factor Br of the residual torque, proportional to By·Cy
  double qcz1 = 0;  ///< shape factor Ct of the trail
  double qdz1 = 0;  ///< peak trail Dt = qdz1·R0 at Fz0
  double qdz2 = 0;  ///< variation of the peak trail with load
  double qdz3 = 0;  ///< variation of the peak trail with camber [1/rad]
  double qdz4 = 0;  ///< variation of the peak trail with camber squared [1/rad²]
  double qdz6 = 0;  ///< peak residual torque Dr = qdz6·Fz·R0 at Fz0
  double qdz7 = 0;  ///< variation of the peak residual torque with load
  double qdz8 = 0;  ///< variation of the peak residual torque with camber [1/rad]
  double qdz9 = 0;  ///< variation of the peak residual torque with camber and load [1/rad]
  double qez1 = 0;  ///< trail curvature Et at Fz0
  double qez2 = 0;  ///< variation of Et with load
  double qez3 = 0;  ///< variation of Et with load squared
  double qez4 = 0;  ///< variation of Et with the sign of alpha_t
  double qez5 = 0;  ///< variation of Et with camber and the sign of alpha_t [1/rad]
  double qhz1 = 0;  ///< horizontal shift SHt at Fz0 [rad]
  double qhz2 = 0;  ///< variation of SHt with load [rad]
  double qhz3 = 0;  ///< variation of SHt with camber
  double qhz4 = 0;  ///< variation of SHt with camber and load
  // [aligning], combined slip: stored, not used
  double ssz1 = 0, ssz2 = 0, ssz3 = 0, ssz4 = 0;
  // scaling factors ([scaling] in a data file; all 1 in the source)
  double lfzo = 1; ///< scale of the nominal load
  double lmuy = 1; ///< scale of the peak lateral friction
  double lky = 1;  ///< scale of the cornering stiffness
  double lcy = 1;  ///< scale of the shape factor Cy
  double ley = 1;  ///< scale of the curvature Ey
  double lhy = 1;  ///< scale of the horizontal shift SHy
  double lvy = 1;  ///< scale of the vertical shift SVy
  double ltr = 1;  ///< scale of the peak pneumatic trail
  double lres = 1; ///< scale of the residual aligning torque
};

/// \brief The pure side-slip, zero-camber formulas need this coefficient (a loader must find it).
enum class Pac2002Need { required, optional };

/// \brief One coefficient of a data file: its section, its key and where it lives in the struct.
struct Pac2002Field {
  const char* section;
  const char* key;
  double Pac2002Params::*member;
  Pac2002Need need;
};

/// \brief Every coefficient `Pac2002Params` holds, in data-file order; the loader and the
/// equality test walk this list, so a new coefficient is added in one place.
inline const auto& pac2002_fields() {
  using P = Pac2002Params;
  constexpr auto req = Pac2002Need::required;
  constexpr auto opt = Pac2002Need::optional;
  static const Pac2002Field fields[] = {
      {"model", "LONGVL", &P::longvl, opt},
      {"model", "VXLOW", &P::vxlow, opt},
      {"dimension", "UNLOADED_RADIUS", &P::unloaded_radius, req},
      {"dimension", "WIDTH", &P::width, opt},
      {"dimension", "ASPECT_RATIO", &P::aspect_ratio, opt},
      {"dimension", "RIM_RADIUS", &P::rim_radius, opt},
      {"dimension", "RIM_WIDTH", &P::rim_width, opt},
      {"vertical", "FNOMIN", &P::fnomin, req},
      {"vertical", "VERTICAL_STIFFNESS", &P::vertical_stiffness, opt},
      {"vertical", "VERTICAL_DAMPING", &P::vertical_damping, opt},
      {"vertical", "FZMIN", &P::fzmin, opt},
      {"vertical", "FZMAX", &P::fzmax, opt},
      {"vertical", "IP", &P::ip, opt},
      {"vertical", "IP_NOM", &P::ip_nom, opt},
      {"lateral", "PCY1", &P::pcy1, req},
      {"lateral", "PDY1", &P::pdy1, req},
      {"lateral", "PDY2", &P::pdy2, req},
      {"lateral", "PDY3", &P::pdy3, opt},
      {"lateral", "PEY1", &P::pey1, req},
      {"lateral", "PEY2", &P::pey2, req},
      {"lateral", "PEY3", &P::pey3, req},
      {"lateral", "PEY4", &P::pey4, opt},
      {"lateral", "PKY1", &P::pky1, req},
      {"lateral", "PKY2", &P::pky2, req},
      {"lateral", "PKY3", &P::pky3, opt},
      {"lateral", "PHY1", &P::phy1, req},
      {"lateral", "PHY2", &P::phy2, req},
      {"lateral", "PHY3", &P::phy3, opt},
      {"lateral", "PVY1", &P::pvy1, req},
      {"lateral", "PVY2", &P::pvy2, req},
      {"lateral", "PVY3", &P::pvy3, opt},
      {"lateral", "PVY4", &P::pvy4, opt},
      {"lateral", "PPY1", &P::ppy1, opt},
      {"lateral", "PPY2", &P::ppy2, opt},
      {"lateral", "PPY3", &P::ppy3, opt},
      {"lateral", "PPY4", &P::ppy4, opt},
      {"lateral", "RBY1", &P::rby1, opt},
      {"lateral", "RBY2", &P::rby2, opt},
      {"lateral", "RBY3", &P::rby3, opt},
      {"lateral", "RCY1", &P::rcy1, opt},
      {"lateral", "RHY1", &P::rhy1, opt},
      {"lateral", "RHY2", &P::rhy2, opt},
      {"lateral", "RVY1", &P::rvy1, opt},
      {"lateral", "RVY2", &P::rvy2, opt},
      {"lateral", "RVY3", &P::rvy3, opt},
      {"lateral", "RVY4", &P::rvy4, opt},
      {"lateral", "RVY5", &P::rvy5, opt},
      {"lateral", "RVY6", &P::rvy6, opt},
      {"lateral", "REY1", &P::rey1, opt},
      {"lateral", "REY2", &P::rey2, opt},
      {"lateral", "PTY1", &P::pty1, opt},
      {"lateral", "PTY2", &P::pty2, opt},
      {"lateral", "PTY3", &P::pty3, opt},
      {"aligning", "QBZ1", &P::qbz1, req},
      {"aligning", "QBZ2", &P::qbz2, req},
      {"aligning", "QBZ3", &P::qbz3, req},
      {"aligning", "QBZ4", &P::qbz4, opt},
      {"aligning", "QBZ5", &P::qbz5, opt},
      {"aligning", "QBZ9", &P::qbz9, req},
      {"aligning", "QBZ10", &P::qbz10, req},
      {"aligning", "QCZ1", &P::qcz1, req},
      {"aligning", "QDZ1", &P::qdz1, req},
      {"aligning", "QDZ2", &P::qdz2, req},
      {"aligning", "QDZ3", &P::qdz3, opt},
      {"aligning", "QDZ4", &P::qdz4, opt},
      {"aligning", "QDZ6", &P::qdz6, req},
      {"aligning", "QDZ7", &P::qdz7, req},
      {"aligning", "QDZ8", &P::qdz8, opt},
      {"aligning", "QDZ9", &P::qdz9, opt},
      {"aligning", "QEZ1", &P::qez1, req},
      {"aligning", "QEZ2", &P::qez2, req},
      {"aligning", "QEZ3", &P::qez3, req},
      {"aligning", "QEZ4", &P::qez4, req},
      {"aligning", "QEZ5", &P::qez5, opt},
      {"aligning", "QHZ1", &P::qhz1, req},
      {"aligning", "QHZ2", &P::qhz2, req},
      {"aligning", "QHZ3", &P::qhz3, opt},
      {"aligning", "QHZ4", &P::qhz4, opt},
      {"aligning", "SSZ1", &P::ssz1, opt},
      {"aligning", "SSZ2", &P::ssz2, opt},
      {"aligning", "SSZ3", &P::ssz3, opt},
      {"aligning", "SSZ4", &P::ssz4, opt},
      {"scaling", "LFZO", &P::lfzo, opt},
      {"scaling", "LMUY", &P::lmuy, opt},
      {"scaling", "LKY", &P::lky, opt},
      {"scaling", "LCY", &P::lcy, opt},
      {"scaling", "LEY", &P::ley, opt},
      {"scaling", "LHY", &P::lhy, opt},
      {"scaling", "LVY", &P::lvy, opt},
      {"scaling", "LTR", &P::ltr, opt},
      {"scaling", "LRES", &P::lres, opt},
  };
  return fields;
}

/// \brief Field-by-field equality (exact: a loaded file must reproduce the embedded numbers).
inline bool operator==(const Pac2002Params& a, const Pac2002Params& b) {
  for (const auto& f : pac2002_fields())
    if (!(a.*(f.member) == b.*(f.member))) return false;
  return true;
}
inline bool operator!=(const Pac2002Params& a, const Pac2002Params& b) { return !(a == b); }

/// \brief The embedded PAC2002 set of a 315/80 R22.5 truck tire (LEFT, ISO convention).
///
/// Source: the ADAMS/Car truck tire example of Pacejka, "Tire and Vehicle Dynamics",
/// redistributed (BSD-3-Clause) by Project Chrono as data/vehicle/citybus/tire/
/// CityBus_Pac02Tire.tir; the same numbers as data/tires/pac2002_truck_315_80R22.5.toml
/// (a test checks that the two agree exactly). All scaling factors 1.
inline Pac2002Params pac2002_truck_315_80R22_5() {
  Pac2002Params p;
  p.longvl = 16.7;
  p.vxlow = 1.0;
  p.unloaded_radius = 0.548;
  p.width = 0.318;
  p.aspect_ratio = 0.8;
  p.rim_radius = 0.28;
  p.rim_width = 0.229;
  p.fnomin = 35000.0;
  p.vertical_stiffness = 1.0e6;
  p.vertical_damping = 5000.0;
  p.fzmin = 1750.0;
  p.fzmax = 78750.0;
  p.ip = 800000.0;
  p.ip_nom = 800000.0;
  p.pcy1 = 1.5874;
  p.pdy1 = 0.73957;
  p.pdy2 = -0.075004;
  p.pdy3 = -8.0362;
  p.pey1 = 0.37562;
  p.pey2 = -0.069325;
  p.pey3 = 0.29168;
  p.pey4 = 11.559;
  p.pky1 = -10.289;
  p.pky2 = 3.3343;
  p.pky3 = -0.25732;
  p.phy1 = 0.0056509;
  p.phy2 = -0.0020257;
  p.phy3 = -0.038716;
  p.pvy1 = 0.015216;
  p.pvy2 = -0.010365;
  p.pvy3 = -0.31373;
  p.pvy4 = -0.055766;
  p.ppy1 = 0.0;
  p.ppy2 = 0.0;
  p.ppy3 = 0.0;
  p.ppy4 = 0.0;
  p.rby1 = 13.271;
  p.rby2 = 5.2405;
  p.rby3 = 1.1547e-5;
  p.rcy1 = 1.01;
  p.rhy1 = 0.028005;
  p.rhy2 = -4.8794e-5;
  p.rvy1 = 0.0066878;
  p.rvy2 = -0.042813;
  p.rvy3 = -0.16227;
  p.rvy4 = -0.019796;
  p.rvy5 = 1.9;
  p.rvy6 = -7.8097;
  p.rey1 = 0.010513;
  p.rey2 = 5.9816e-5;
  p.pty1 = 1.2;
  p.pty2 = 2.5;
  p.pty3 = 0.0;
  p.qbz1 = 5.8978;
  p.qbz2 = -0.1535;
  p.qbz3 = -2.0052;
  p.qbz4 = 0.62731;
  p.qbz5 = -0.92709;
  p.qbz9 = 10.637;
  p.qbz10 = 0.0;
  p.qcz1 = 1.4982;
  p.qdz1 = 0.085549;
  p.qdz2 = -0.025298;
  p.qdz3 = 0.21486;
  p.qdz4 = -3.9098;
  p.qdz6 = -0.0013373;
  p.qdz7 = 0.0013869;
  p.qdz8 = -0.053513;
  p.qdz9 = 0.025817;
  p.qez1 = -0.0084519;
  p.qez2 = 0.0097389;
  p.qez3 = 0.0;
  p.qez4 = 4.3583;
  p.qez5 = -645.04;
  p.qhz1 = 0.0085657;
  p.qhz2 = -0.0042922;
  p.qhz3 = 0.14763;
  p.qhz4 = -0.29999;
  p.ssz1 = -0.019408;
  p.ssz2 = 0.025786;
  p.ssz3 = 0.31908;
  p.ssz4 = -0.50765;
  return p;
}

} // namespace crosswind::vehicle::tire
