#pragma once
/// \file run.hpp
/// \brief The coupled time loop: the aero-force provider and the vehicle exchange data
/// once per coupling step; the vehicle sub-steps inside it with RK4.

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <crosswind/core/error.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/io/checkpoint_archive.hpp>

namespace crosswind::coupling {

/// Time control of a run (table [run] of the case file).
struct RunParams {
  double duration = 20.0;          ///< physical time simulated [s] (paper: 20 s)
  double vehicle_dt = 5.0e-5;      ///< RK4 step of the vehicle [s] (paper: 5e-5 s)
  double coupling_dt = 5.0e-5;     ///< exchange interval with the aero provider [s] (a whole number of vehicle steps)
  double output_interval = 0.01;   ///< interval of recorded samples [s] (a whole number of coupling steps)

  void validate() const {
    CROSSWIND_REQUIRE(duration > 0.0, "run.duration must be positive, got {} s", duration);
    CROSSWIND_REQUIRE(vehicle_dt > 0.0, "run.vehicle_dt must be positive, got {} s", vehicle_dt);
    CROSSWIND_REQUIRE(coupling_dt >= vehicle_dt, "run.coupling_dt ({} s) must be >= run.vehicle_dt ({} s)", coupling_dt,
                      vehicle_dt);
    CROSSWIND_REQUIRE(output_interval >= coupling_dt, "run.output_interval ({} s) must be >= run.coupling_dt ({} s)",
                      output_interval, coupling_dt);
    whole(coupling_dt / vehicle_dt, "run.coupling_dt", "run.vehicle_dt");
    whole(output_interval / coupling_dt, "run.output_interval", "run.coupling_dt");
  }
  static std::int64_t whole(double ratio, const char* a, const char* b) {
    const auto n = static_cast<std::int64_t>(std::llround(ratio));
    CROSSWIND_REQUIRE(std::abs(ratio - static_cast<double>(n)) < 1e-6, "{} must be a whole multiple of {}", a, b);
    return n;
  }
};

namespace detail {
template <class A, class = void>
struct has_synchronize : std::false_type {};
template <class A>
struct has_synchronize<A, std::void_t<decltype(std::declval<A&>().synchronize(0.0, std::declval<const BodyKinematics&>()))>>
    : std::true_type {};
} // namespace detail

/// \brief Runs a vehicle against an aero-force provider.
///
/// Each coupling step: the provider is synchronised with the vehicle's kinematics (if it
/// has `synchronize(t, BodyKinematics)`: the LES advances its flow there), then the vehicle
/// advances over the step in RK4 sub-steps, evaluating the provider at every stage. The
/// observer is called at t = 0 and after every output interval with (t, vehicle, aero); an
/// observer that returns bool ends the run early by returning false (an event such as a
/// spin-out, not an error: everything recorded so far stands).
template <class Vehicle, class Aero>
class Run {
public:
  Run(Vehicle vehicle, Aero aero, const RunParams& params)
      : vehicle_(std::move(vehicle)), aero_(std::move(aero)), p_(params) {
    p_.validate();
  }

  /// Runs to the end (returns true) or until the observer asks to stop (returns false).
  template <class Observer>
  bool execute(Observer&& observe) {
    const std::int64_t substeps = RunParams::whole(p_.coupling_dt / p_.vehicle_dt, "", "");
    const std::int64_t per_output = RunParams::whole(p_.output_interval / p_.coupling_dt, "", "");
    const auto steps = static_cast<std::int64_t>(std::llround(p_.duration / p_.coupling_dt));
    auto keep_going = [&] {
      if constexpr (std::is_same_v<decltype(observe(vehicle_.time(), vehicle_, aero_)), bool>)
        return observe(vehicle_.time(), vehicle_, aero_);
      else
        return observe(vehicle_.time(), vehicle_, aero_), true;
    };
    if (step_ == 0 && !keep_going()) return false;
    while (step_ < steps) {
      const std::int64_t n = ++step_;
      if constexpr (detail::has_synchronize<Aero>::value) {
        const auto& s = vehicle_.state();
        aero_.synchronize(vehicle_.time(), BodyKinematics{vehicle_.time(), s.X, s.Y, s.psi, s.U, s.V, s.r});
      }
      for (std::int64_t k = 0; k < substeps; ++k) vehicle_.step(p_.vehicle_dt, aero_);
      if (!std::isfinite(vehicle_.state().Y) || !std::isfinite(vehicle_.state().psi))
        throw Error(fmt::format("run: the vehicle state is not finite at t = {} s (coupling step {})", vehicle_.time(), n));
      if ((n % per_output == 0 || n == steps) && !keep_going()) return false;
    }
    return true;
  }

  const Vehicle& vehicle() const { return vehicle_; }
  const Aero& aero() const { return aero_; }
  /// Coupling steps done.
  std::int64_t step() const { return step_; }

  /// The run's state (io/checkpoint_archive.hpp): the step count, the vehicle and the
  /// provider (an LES: its flow; the models of the other variants hold none). Called from
  /// the observer, it gives the state after an output: a run restored from it continues
  /// with the next coupling step, without observing that output again.
  void save_state(io::CheckpointWriter& out) const {
    out.put(step_);
    io::save_state_of(out, vehicle_);
    io::save_state_of(out, aero_);
  }
  void restore_state(io::CheckpointReader& in) {
    in.get(step_);
    io::restore_state_of(in, vehicle_);
    io::restore_state_of(in, aero_);
  }

private:
  Vehicle vehicle_;
  Aero aero_;
  RunParams p_;
  std::int64_t step_ = 0;
};

} // namespace crosswind::coupling
