#pragma once
/// \file truck_gust_case.hpp
/// \brief The truck gust case: its embedded default (the paper's case), the schema of its
/// case file, and the reading of a CaseConfig into typed parameter structs.
///
/// The default TOML text is generated from the parameter structs' own defaults, so a value
/// is written in one place only (the struct) and the case file lists every key there is.

#include <string>

#include <fmt/format.h>

#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/strip_theory.hpp>
#include <crosswind/coupling/run.hpp>
#include <crosswind/io/case_config.hpp>
#include <crosswind/vehicle/driver/yoshimoto.hpp>
#include <crosswind/vehicle/steering/paper_steering.hpp>
#include <crosswind/vehicle/tire/linear.hpp>
#include <crosswind/vehicle/truck_params.hpp>
#include <crosswind/vehicle/vehicle_state.hpp>
#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::coupling {

/// Body outline used by strip theory and, later, by the flow: overall size and where the
/// nose sits relative to the front axle.
struct BodyOutline {
  double length = 12.0;        ///< overall length [m] (paper)
  double width = 2.49;         ///< overall width [m] (paper)
  double height = 3.8;         ///< overall height [m] (paper)
  double front_overhang = 1.3; ///< nose to front axle [m]
};

/// Everything the truck gust case needs, typed.
struct TruckGustCase {
  RunParams run;
  vehicle::VehicleState initial;
  vehicle::TruckParams vehicle;
  BodyOutline body;
  vehicle::steering::PaperSteeringParams steering;
  std::string driver_model = "yoshimoto";
  /// How Table 1's H is read (docs/theory.md, "The unit of H"): the literal "N/m" leaves
  /// the front wheels castoring and the truck spins out in every variant; "N/cm" gives the
  /// driver a human rim force at the 0.5 m threshold and authority over the wheels.
  std::string driver_H_unit = "N/cm";
  vehicle::driver::YoshimotoParams driver;  ///< gain in N/m after reading the unit
  std::string tire_model = "magic_formula";
  std::string pac2002_file;  ///< empty: the embedded PAC2002 set
  std::string table_file;    ///< empty: the shipped table
  vehicle::tire::LinearParams linear;
  aero::QuasiSteadyParams aero = paper_reading();
  std::string moment_reference = "cg";
  aero::StripParams strip;
  std::string replay_file;
  wind::CrosswindBandParams gust;

  double x_nose() const { return vehicle.l_front + body.front_overhang; }
  double x_tail() const { return x_nose() - body.length; }

  /// Our reading of eq 12 (docs/theory.md, "Which way the yaw moment turns"): the moment
  /// is about the CG and a positive Cym turns the nose into the wind. This is the reading
  /// under which the quasi-steady truck first yaws the opposite way to the LES one, as the
  /// paper reports, and it puts the centre of pressure behind the CG (3.05 m at 45°),
  /// where a box body's side area is.
  static aero::QuasiSteadyParams paper_reading() {
    aero::QuasiSteadyParams p;
    p.moment_sign = -1.0;
    return p;
  }
};

namespace detail {
/// A real number as TOML writes it: always with a decimal point or exponent, so that it
/// reads back as a float (3.0, not the integer 3).
inline std::string real(double x) {
  std::string t = fmt::format("{:.10g}", x);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

inline std::string toml_list(const aero::OddPolynomial& p) {
  std::string s = "[";
  for (int k = 1; k <= p.degree(); k += 2) s += fmt::format("{}{}", k == 1 ? "" : ", ", real(p.coefficient(k)));
  return s + "]";
}
} // namespace detail

/// The embedded default case (the paper's): every key of the schema with its default.
inline std::string default_truck_gust_toml() {
  using detail::real;
  const TruckGustCase d;
  std::string t;
  t += fmt::format(R"(# crosswind truck gust case. Units SI, angles in radians unless a key says otherwise.
[run]
duration = {}          # simulated time [s]
vehicle_dt = {}        # RK4 step of the vehicle [s] (paper: 5e-5)
coupling_dt = {}       # exchange interval with the aerodynamics [s]
output_interval = {}   # interval of CSV rows [s]

[initial]
X = {}
Y = {}
psi = {}
U = {}                  # running speed [m/s] (paper: 25.1)
V = {}
r = {}
A = {}                  # steering-wheel angle [rad]
)",
                   real(d.run.duration), real(d.run.vehicle_dt), real(d.run.coupling_dt), real(d.run.output_interval), real(d.initial.X), real(d.initial.Y), real(d.initial.psi), real(d.initial.U), real(d.initial.V), real(d.initial.r), real(d.initial.A));
  const auto& v = d.vehicle;
  t += fmt::format(R"(
[vehicle]
mass = {}               # [kg] (paper: 9 000)
yaw_inertia = {}        # [kg m^2]
l_front = {}            # CG to front axle [m]
l_middle = {}           # CG to middle axle [m]
l_rear = {}             # CG to rear axle [m]
track_front = {}        # [m]
track_middle = {}       # [m]
track_rear = {}         # [m]
cg_height = {}          # [m]
aero_height = {}        # height of the side force in the roll balance [m]
gravity = {}
aligning_torque_in_yaw = {}  # add the tires' aligning torques to eq 7 (paper: no)

[body]
length = {}
width = {}
height = {}
front_overhang = {}     # nose to front axle [m]
)",
                   real(v.mass), real(v.yaw_inertia), real(v.l_front), real(v.l_middle), real(v.l_rear), real(v.track_front), real(v.track_middle), real(v.track_rear), real(v.cg_height), real(v.aero_height), real(v.gravity), v.aligning_torque_in_yaw, real(d.body.length), real(d.body.width), real(d.body.height), real(d.body.front_overhang));
  const auto& s = d.steering;
  const auto& dr = d.driver;
  t += fmt::format(R"(
[steering]                   # Table 1 of the paper
wheel_radius = {}       # r [m]
ratio_inverse = {}      # n [-]
inertia = {}            # I [N m s^2/rad]
damping = {}            # C [N m s/rad]
stiffness = {}          # K_st [N m/rad]
lock = {}               # end stop of the front wheels [rad] (not in the paper)

[driver]
model = "{}"                 # "yoshimoto" | "none" (steering wheel held)
preview_time = {}       # tau [s]
H = {}                  # gain, in the unit H_unit
H_unit = "{}"              # how Table 1's H = 3.9 is read: "N/m" (literal), "N/cm", "N/mm"
reaction_interval = {}  # T_r [s]
threshold = {}          # |eps| that wakes the driver [m]
)",
                   real(s.wheel_radius), real(s.ratio_inverse), real(s.inertia), real(s.damping), real(s.stiffness), real(s.lock), d.driver_model, real(dr.preview_time), real(dr.gain), d.driver_H_unit, real(dr.reaction_interval), real(dr.threshold));
  t += fmt::format(R"(
[tire]
model = "{}"                 # "magic_formula" | "linear" | "table"
pac2002_file = ""            # PAC2002 TOML; empty: the embedded 315/80 R22.5 set
table_file = ""              # CSV Fz,alpha,Fy,Mz; empty: the shipped table

[tire.linear]                # C(Fz) = Fz (c1 - c2 Fz), Mz = -t_p(Fz) Fy
c1 = {}                 # [1/rad]
c2 = {}                 # [1/(rad N)]
trail = {}              # pneumatic trail t_p at nominal_load [m]
trail_load_slope = {}   # dt_p/dFz at nominal_load [m/N]
trail_load_curvature = {} # [m/N^2]
nominal_load = {}       # [N]
)",
                   d.tire_model, real(d.linear.c1), real(d.linear.c2), real(d.linear.trail), real(d.linear.trail_load_slope), real(d.linear.trail_load_curvature), real(d.linear.nominal_load));
  const auto& a = d.aero;
  t += fmt::format(R"(
[aero]
rho = {}                # [kg/m^3]
frontal_area = {}       # S of eqs 11, 12 [m^2]
reference_length = {}   # L_wheel of eq 12 [m]
cs = {}                      # Cs(beta) = c1 b + c3 b^3 + c5 b^5, beta in degrees (eq 13)
cym = {}                     # Cym(beta), eq 14
moment_reference = "cg"      # point eq 12's moment is about: "cg" | "mid_wheelbase"
moment_sign = {}        # +1: positive Cym turns the nose downwind; -1: into the wind
beta_limit = {}         # |beta| [deg] beyond which Cs, Cym keep their value at the limit
replay_file = ""             # CSV with t,Fw,Mw for the replay variant

[aero.strip]
slices = {}                  # slices of the strip-theory provider along the body
distribution = ""            # CSV beta_deg,s,f of the side-force density; empty: linear default

[gust]
x_start = {}            # ground X of the upstream edge [m]
width = {}              # [m] (paper: 50.3)
peak_speed = {}         # [m/s] (paper: 25.1)
rise_length = {}        # half-cosine ramp of each edge [m] (0: ideal step)
direction = {}          # +1: the wind blows towards +Y; -1: towards -Y
)",
                   real(a.rho), real(a.S), real(a.L), detail::toml_list(a.Cs), detail::toml_list(a.Cym), real(a.moment_sign), real(a.beta_limit_deg), d.strip.slices, real(d.gust.x_start), real(d.gust.width), real(d.gust.peak_speed), real(d.gust.rise_length), real(d.gust.direction));
  return t;
}

/// Reads a CaseConfig built on default_truck_gust_toml() into typed parameters, validating
/// each with errors that name the key.
inline TruckGustCase read_truck_gust_case(const io::CaseConfig& c) {
  TruckGustCase k;
  k.run.duration = c.number("run.duration");
  k.run.vehicle_dt = c.number("run.vehicle_dt");
  k.run.coupling_dt = c.number("run.coupling_dt");
  k.run.output_interval = c.number("run.output_interval");
  k.run.validate();

  auto& i = k.initial;
  i.X = c.number("initial.X");
  i.Y = c.number("initial.Y");
  i.psi = c.number("initial.psi");
  i.U = c.number("initial.U");
  i.V = c.number("initial.V");
  i.r = c.number("initial.r");
  i.A = c.number("initial.A");
  CROSSWIND_REQUIRE(i.U > 0.0, "initial.U must be positive, got {} m/s", i.U);

  auto& v = k.vehicle;
  v.mass = c.number("vehicle.mass");
  v.yaw_inertia = c.number("vehicle.yaw_inertia");
  v.l_front = c.number("vehicle.l_front");
  v.l_middle = c.number("vehicle.l_middle");
  v.l_rear = c.number("vehicle.l_rear");
  v.track_front = c.number("vehicle.track_front");
  v.track_middle = c.number("vehicle.track_middle");
  v.track_rear = c.number("vehicle.track_rear");
  v.cg_height = c.number("vehicle.cg_height");
  v.aero_height = c.number("vehicle.aero_height");
  v.gravity = c.number("vehicle.gravity");
  v.aligning_torque_in_yaw = c.boolean("vehicle.aligning_torque_in_yaw");
  v.validate();

  k.body.length = c.number("body.length");
  k.body.width = c.number("body.width");
  k.body.height = c.number("body.height");
  k.body.front_overhang = c.number("body.front_overhang");
  CROSSWIND_REQUIRE(k.body.length > 0.0, "body.length must be positive, got {} m", k.body.length);
  CROSSWIND_REQUIRE(k.body.front_overhang >= 0.0 && k.x_tail() < -v.l_rear,
                    "body.front_overhang and body.length must put the nose ahead of the front axle and the tail "
                    "behind the rear axle (nose at {} m, tail at {} m from the CG)", k.x_nose(), k.x_tail());

  auto& s = k.steering;
  s.wheel_radius = c.number("steering.wheel_radius");
  s.ratio_inverse = c.number("steering.ratio_inverse");
  s.inertia = c.number("steering.inertia");
  s.damping = c.number("steering.damping");
  s.stiffness = c.number("steering.stiffness");
  s.lock = c.number("steering.lock");
  s.validate();

  k.driver_model = c.string("driver.model");
  CROSSWIND_REQUIRE(k.driver_model == "yoshimoto" || k.driver_model == "none",
                    "driver.model must be \"yoshimoto\" or \"none\", got \"{}\"", k.driver_model);
  auto& d = k.driver;
  d.preview_time = c.number("driver.preview_time");
  const std::string unit = k.driver_H_unit = c.string("driver.H_unit");
  const double per_metre = unit == "N/m" ? 1.0 : unit == "N/cm" ? 100.0 : unit == "N/mm" ? 1000.0 : -1.0;
  CROSSWIND_REQUIRE(per_metre > 0.0, "driver.H_unit must be \"N/m\", \"N/cm\" or \"N/mm\", got \"{}\"", unit);
  d.gain = c.number("driver.H") * per_metre;
  d.reaction_interval = c.number("driver.reaction_interval");
  d.threshold = c.number("driver.threshold");
  d.validate();

  k.tire_model = c.string("tire.model");
  CROSSWIND_REQUIRE(k.tire_model == "magic_formula" || k.tire_model == "linear" || k.tire_model == "table",
                    "tire.model must be \"magic_formula\", \"linear\" or \"table\", got \"{}\"", k.tire_model);
  k.pac2002_file = c.path("tire.pac2002_file");
  k.table_file = c.path("tire.table_file");
  k.linear.c1 = c.number("tire.linear.c1");
  k.linear.c2 = c.number("tire.linear.c2");
  k.linear.trail = c.number("tire.linear.trail");
  k.linear.trail_load_slope = c.number("tire.linear.trail_load_slope");
  k.linear.trail_load_curvature = c.number("tire.linear.trail_load_curvature");
  k.linear.nominal_load = c.number("tire.linear.nominal_load");

  auto& a = k.aero;
  a.rho = c.number("aero.rho");
  a.S = c.number("aero.frontal_area");
  a.L = c.number("aero.reference_length");
  a.Cs = aero::OddPolynomial::from_coefficients(c.numbers("aero.cs"));
  a.Cym = aero::OddPolynomial::from_coefficients(c.numbers("aero.cym"));
  a.moment_sign = c.number("aero.moment_sign");
  a.beta_limit_deg = c.number("aero.beta_limit");
  k.moment_reference = c.string("aero.moment_reference");
  CROSSWIND_REQUIRE(k.moment_reference == "cg" || k.moment_reference == "mid_wheelbase",
                    "aero.moment_reference must be \"cg\" or \"mid_wheelbase\", got \"{}\"", k.moment_reference);
  a.x_moment_ref = k.moment_reference == "cg" ? 0.0 : v.l_front - 0.5 * v.wheelbase();
  aero::validate(a);
  const long slices = c.integer("aero.strip.slices");
  CROSSWIND_REQUIRE(slices >= 1, "aero.strip.slices must be >= 1, got {}", slices);
  k.strip.slices = static_cast<int>(slices);
  k.strip.x_nose = k.x_nose();
  k.strip.x_tail = k.x_tail();
  k.strip.distribution_file = c.path("aero.strip.distribution");
  k.replay_file = c.path("aero.replay_file");

  auto& g = k.gust;
  g.x_start = c.number("gust.x_start");
  g.width = c.number("gust.width");
  g.peak_speed = c.number("gust.peak_speed");
  g.rise_length = c.number("gust.rise_length");
  g.direction = c.number("gust.direction");
  wind::CrosswindBand{g}; // validates
  return k;
}

} // namespace crosswind::coupling
