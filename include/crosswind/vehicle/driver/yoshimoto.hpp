#pragma once
/// \file yoshimoto.hpp
/// \brief Yoshimoto's second-order predictive driver (eq 8, Table 1).

#include <cmath>

#include <crosswind/io/checkpoint_archive.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/vehicle/driver/driver_contract.hpp>

namespace crosswind::vehicle::driver {

/// Table 1 of the paper, and the 0.5 m activation threshold of its text.
struct YoshimotoParams {
  double preview_time = 2.0;   ///< τ [s]
  double gain = 3.9;           ///< H [N per metre of predicted deviation] (see docs/theory.md on its unit)
  double reaction_interval = 0.6; ///< T_r [s]
  double threshold = 0.5;      ///< |ε| that first wakes the driver [m]
  /// Largest rim force the driver applies [N]; 0: no bound (the paper's eq 8). A driver's
  /// strength is finite: F_d = −H ε is limited to ±max_force (issue 21; the default stays
  /// the paper's until a published figure for drivers' steering forces is chosen).
  double max_force = 0.0;

  void validate() const {
    CROSSWIND_REQUIRE(preview_time >= 0.0, "driver.preview_time must be >= 0, got {} s", preview_time);
    CROSSWIND_REQUIRE(gain >= 0.0, "driver.H must be >= 0, got {}", gain);
    CROSSWIND_REQUIRE(reaction_interval > 0.0, "driver.reaction_interval must be positive, got {} s", reaction_interval);
    CROSSWIND_REQUIRE(threshold >= 0.0, "driver.threshold must be >= 0, got {} m", threshold);
    CROSSWIND_REQUIRE(max_force >= 0.0, "driver.max_force must be >= 0 (0: no bound), got {} N", max_force);
  }
};

/// \brief ε = Y(t+τ) ≈ Y + τ dY/dt + τ²/2 d²Y/dt² (eq 8); F_d = −H ε, sampled and held,
/// limited to ±max_force when that is set.
///
/// Sign: the paper writes F_d = H ε in its own axes; in ours (Y and the rim force + left)
/// the driver corrects the predicted deviation, so the force opposes ε. The driver wakes
/// at the first step where |ε| exceeds the threshold, then re-samples ε every T_r
/// (a zero-order hold, the paper's discrete reaction); before that F_d = 0 and the
/// steering wheel is free (eq 9 is integrated with F_d = 0).
class Yoshimoto {
public:
  static constexpr const char* name = "yoshimoto";

  Yoshimoto() = default;
  explicit Yoshimoto(const YoshimotoParams& p) : p_(p) { p_.validate(); }

  void synchronize(const DriverInput& in) {
    const double tau = p_.preview_time;
    epsilon_ = in.Y + tau * in.dY + 0.5 * tau * tau * in.ddY;
    if (!active_) {
      if (std::abs(epsilon_) <= p_.threshold) return;
      active_ = true;
      activation_time_ = in.t;
      samples_ = 0;
    }
    // Sample instants are counted from the activation, so that they do not drift with
    // round-off of the step sum; a step start within 1 ns of an instant takes it.
    const double next = activation_time_ + samples_ * p_.reaction_interval;
    if (in.t >= next - 1e-9) {
      force_ = -p_.gain * epsilon_;
      const double bound = p_.max_force;
      if (bound > 0.0) force_ = force_ > bound ? bound : (force_ < -bound ? -bound : force_);
      ++samples_;
    }
  }

  /// The hold: whether the driver has woken, when, how many samples since, ε and F_d.
  void save_state(io::CheckpointWriter& out) const {
    out.put(active_);
    out.put(activation_time_);
    out.put(samples_);
    out.put(epsilon_);
    out.put(force_);
  }
  void restore_state(io::CheckpointReader& in) {
    in.get(active_);
    in.get(activation_time_);
    in.get(samples_);
    in.get(epsilon_);
    in.get(force_);
  }

  double steering_force() const { return force_; }
  bool holds_wheel() const { return false; }

  bool active() const { return active_; }
  double activation_time() const { return activation_time_; }  ///< [s], meaningful once active()
  double predicted_deviation() const { return epsilon_; }      ///< ε at the last synchronize [m]
  const YoshimotoParams& params() const { return p_; }

private:
  YoshimotoParams p_{};
  bool active_ = false;
  double activation_time_ = 0.0;
  long samples_ = 0;
  double epsilon_ = 0.0;
  double force_ = 0.0;
};

} // namespace crosswind::vehicle::driver
