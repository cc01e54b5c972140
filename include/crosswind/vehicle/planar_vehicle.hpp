#pragma once
/// \file planar_vehicle.hpp
/// \brief The paper's planar three-axle vehicle (eqs 5-7) with its steering system (eqs 9,
/// 10) and driver (eq 8), integrated by RK4.

#include <array>
#include <cmath>
#include <cstdint>

#include <crosswind/core/error.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/vehicle/axle_loads.hpp>
#include <crosswind/vehicle/driver/driver_contract.hpp>
#include <crosswind/vehicle/steering/steering_contract.hpp>
#include <crosswind/vehicle/tire/tire_contract.hpp>
#include <crosswind/vehicle/truck_params.hpp>
#include <crosswind/vehicle/vehicle_state.hpp>

namespace crosswind::vehicle {

/// Everything the right-hand side computes at one state: the state's rate of change and the
/// quantities behind it (for output and tests). Tire arrays use index 2*axle + side.
struct VehicleEvaluation {
  VehicleState rate{};               ///< d(state)/dt
  double delta = 0.0;                ///< front-wheel angle δ [rad]
  double ay = 0.0;                   ///< lateral acceleration of the CG, body frame [m/s^2]
  double front_torque = 0.0;         ///< summed aligning torque of the front tires [N m]
  TireLoads Fz{};                    ///< tire loads [N]
  std::array<double, 6> alpha{};     ///< slip angles [rad]
  std::array<double, 6> Fy{};        ///< lateral tire forces, wheel frame [N]
  std::array<double, 6> Mz{};        ///< aligning torques [N m]
  AeroLoads aero{};                  ///< aerodynamic loads used
  int load_iterations = 0;           ///< passes of the load-transfer fixed point
};

/// \brief Planar truck: state X, Y, ψ, U, V, r, A, dA/dt; three axles with two tires each.
///
/// \tparam Tire     tire policy (vehicle/tire/tire_contract.hpp), one instance per axle
/// \tparam Driver   driver policy (vehicle/driver/driver_contract.hpp)
/// \tparam Steering steering-system policy (vehicle/steering/steering_contract.hpp)
///
/// Right-hand side, in the order the code follows:
///  1. aerodynamic loads F_w, M_w from the provider at the stage's kinematics;
///  2. tire loads: static pitch balance plus roll transfer from a_y and F_w (axle_loads.hpp);
///  3. front-wheel angle δ from the implicit eq 10 (solved by the steering policy);
///  4. slip angles α_ij = δ_i − atan2(V + x_i r, U − y_j r) at each tire's position;
///  5. tire forces; Fx = 0 (paper), so Fx' = −Fy sin δ_i, Fy' = Fy cos δ_i;
///  6. a_y = (ΣFy' + F_w)/m closes the loop of step 2: steps 2-6 are repeated until a_y
///     is converged (the loads depend on a_y, which depends on the tire forces);
///  7. eqs 5-7 and 9.
/// Eq 7's moment of each tire force is x Fy' − y Fx' with y + to the left; the paper's
/// (Fx'_i1 − Fx'_i2) d_i/2 is the same term with its own side numbering.
template <class Tire, class Driver, class Steering>
class PlanarVehicle {
public:
  using tire_type = Tire;
  using driver_type = Driver;
  using steering_type = Steering;

  PlanarVehicle(const TruckParams& params, const std::array<Tire, 3>& tires, const Driver& driver,
                const Steering& steering, const VehicleState& initial, double t0 = 0.0)
      : p_(params), tires_(tires), driver_(driver), steering_(steering), state_(initial), t0_(t0) {
    tire::check_valid_tire_model<Tire>();
    driver::check_valid_driver_model<Driver>();
    steering::check_valid_steering_system<Steering>();
    p_.validate();
    axle_static_ = static_axle_loads(p_);
    CROSSWIND_REQUIRE(initial.U > 0.0, "initial.U must be positive (the truck drives forward), got {} m/s", initial.U);
    x_[0] = p_.l_front;
    x_[1] = -p_.l_middle;
    x_[2] = -p_.l_rear;
    half_track_[0] = 0.5 * p_.track_front;
    half_track_[1] = 0.5 * p_.track_middle;
    half_track_[2] = 0.5 * p_.track_rear;
    delta_guess_ = steering_rigid_guess(initial.A);
  }

  /// One RK4 step of length dt [s]. The driver is sampled once, at the step start.
  template <class Aero>
  void step(double dt, const Aero& aero) {
    const double t = time();
    VehicleEvaluation e1 = evaluate(state_, t, aero);
    driver_.synchronize(driver_input(t, state_, e1.rate));
    // F_d enters only d²A/dt², so k1 needs just that one component redone after sampling.
    e1.rate.dA = wheel_rate(state_, e1.front_torque);
    const VehicleState& k1 = e1.rate;
    const VehicleState k2 = evaluate(axpy(state_, 0.5 * dt, k1), t + 0.5 * dt, aero).rate;
    const VehicleState k3 = evaluate(axpy(state_, 0.5 * dt, k2), t + 0.5 * dt, aero).rate;
    const VehicleState k4 = evaluate(axpy(state_, dt, k3), t + dt, aero).rate;
    for (int i = 0; i < VehicleState::size; ++i)
      state_[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    t_ += dt;
    ++steps_;
  }

  /// Advances by `interval` [s] in RK4 sub-steps of `dt` [s]; `interval` must be a whole
  /// number of sub-steps (a coupling step is never silently rounded).
  template <class Aero>
  void advance(double interval, double dt, const Aero& aero) {
    CROSSWIND_REQUIRE(dt > 0.0, "vehicle.dt must be positive, got {} s", dt);
    const double n_real = interval / dt;
    const auto n = static_cast<std::int64_t>(std::llround(n_real));
    CROSSWIND_REQUIRE(n >= 1 && std::abs(n_real - static_cast<double>(n)) < 1e-6,
                      "a coupling interval of {} s is not a whole number of vehicle steps of {} s", interval, dt);
    for (std::int64_t k = 0; k < n; ++k) step(dt, aero);
  }

  /// The right-hand side and everything behind it at state s and time t.
  template <class Aero>
  VehicleEvaluation evaluate(const VehicleState& s, double t, const Aero& aero) const {
    VehicleEvaluation e;
    BodyKinematics k{t, s.X, s.Y, s.psi, s.U, s.V, s.r};
    e.aero = aero.evaluate(k);
    const double Fw = e.aero.Fw;

    double ay = ay_guess_;
    double sum_fx = 0.0, sum_fy = 0.0, yaw = 0.0;
    for (int pass = 1;; ++pass) {
      e.Fz = axle_load(p_, axle_static_, ay, Fw);
      // Velocity angles of the six tire positions do not depend on δ; compute them once.
      std::array<double, 6> theta{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j) {
          const double y = j == 0 ? half_track_[i] : -half_track_[i];
          theta[2 * i + j] = std::atan2(s.V + x_[i] * s.r, s.U - y * s.r);
        }
      auto front_torque = [&](double delta) {
        return tires_[0].evaluate(e.Fz[0], delta - theta[0], tire::Side::left).Mz +
               tires_[0].evaluate(e.Fz[1], delta - theta[1], tire::Side::right).Mz;
      };
      e.delta = steering_.front_wheel_angle(s.A, front_torque, delta_guess_);
      sum_fx = sum_fy = yaw = 0.0;
      double sum_mz = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double steer = i == 0 ? e.delta : 0.0;
        const double c = i == 0 ? std::cos(steer) : 1.0;
        const double sn = i == 0 ? std::sin(steer) : 0.0;
        for (int j = 0; j < 2; ++j) {
          const int n = 2 * i + j;
          const double y = j == 0 ? half_track_[i] : -half_track_[i];
          e.alpha[n] = steer - theta[n];
          const tire::TireForces f = tires_[i].evaluate(e.Fz[n], e.alpha[n], j == 0 ? tire::Side::left : tire::Side::right);
          e.Fy[n] = f.Fy;
          e.Mz[n] = f.Mz;
          const double fx_body = -f.Fy * sn;
          const double fy_body = f.Fy * c;
          sum_fx += fx_body;
          sum_fy += fy_body;
          yaw += x_[i] * fy_body - y * fx_body;
          sum_mz += f.Mz;
        }
      }
      e.front_torque = e.Mz[0] + e.Mz[1];
      if (p_.aligning_torque_in_yaw) yaw += sum_mz;
      const double ay_new = (sum_fy + Fw) / p_.mass;
      e.load_iterations = pass;
      const bool converged = std::abs(ay_new - ay) <= 1e-12 * (1.0 + std::abs(ay_new));
      ay = ay_new;
      if (converged) break;
      CROSSWIND_REQUIRE(pass < 50, "vehicle: the load-transfer iteration did not converge at t = {} s (a_y = {} m/s^2)",
                        t, ay);
    }
    // Warm starts only: the converged answer does not depend on them.
    ay_guess_ = ay;
    delta_guess_ = e.delta;
    e.ay = ay;

    const double cpsi = std::cos(s.psi), spsi = std::sin(s.psi);
    e.rate.X = s.U * cpsi - s.V * spsi;
    e.rate.Y = s.U * spsi + s.V * cpsi;
    e.rate.psi = s.r;
    e.rate.U = s.V * s.r + sum_fx / p_.mass;           // eq 5
    e.rate.V = -s.U * s.r + (sum_fy + Fw) / p_.mass;   // eq 6
    e.rate.r = (yaw + e.aero.Mw) / p_.yaw_inertia;     // eq 7
    e.rate.A = driver_.holds_wheel() ? 0.0 : s.dA;
    e.rate.dA = wheel_rate(s, e.front_torque);         // eq 9
    return e;
  }

  /// What the driver observes at state s with rate ds: Y and its two time derivatives.
  static driver::DriverInput driver_input(double t, const VehicleState& s, const VehicleState& ds) {
    const double c = std::cos(s.psi), sn = std::sin(s.psi);
    driver::DriverInput in;
    in.t = t;
    in.Y = s.Y;
    in.dY = s.U * sn + s.V * c;
    in.ddY = ds.U * sn + s.U * s.r * c + ds.V * c - s.V * s.r * sn;
    return in;
  }

  const VehicleState& state() const { return state_; }
  double time() const { return t0_ + t_; }
  std::int64_t steps() const { return steps_; }
  const TruckParams& params() const { return p_; }
  const Driver& driver() const { return driver_; }
  const Steering& steering() const { return steering_; }
  const std::array<Tire, 3>& tires() const { return tires_; }
  const std::array<double, 3>& static_loads() const { return axle_static_; }

private:
  double wheel_rate(const VehicleState& s, double front_torque) const {
    if (driver_.holds_wheel()) return 0.0;
    return steering_.wheel_acceleration(s.A, s.dA, driver_.steering_force(), front_torque);
  }
  double steering_rigid_guess(double A) const {
    return steering_.front_wheel_angle(A, [](double) { return 0.0; }, 0.0);
  }

  TruckParams p_;
  std::array<Tire, 3> tires_;
  Driver driver_;
  Steering steering_;
  VehicleState state_;
  double t0_ = 0.0;
  double t_ = 0.0;
  std::int64_t steps_ = 0;
  std::array<double, 3> axle_static_{};
  std::array<double, 3> x_{};
  std::array<double, 3> half_track_{};
  mutable double ay_guess_ = 0.0;
  mutable double delta_guess_ = 0.0;
};

} // namespace crosswind::vehicle
