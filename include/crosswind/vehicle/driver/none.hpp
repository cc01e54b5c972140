#pragma once
/// \file none.hpp
/// \brief No driver: the steering wheel is held at its initial angle.

#include <crosswind/vehicle/driver/driver_contract.hpp>

namespace crosswind::vehicle::driver {

/// The steering wheel is held fixed (eq 9 is not integrated); the front wheels still turn
/// by the column's compliance under the aligning torque (eq 10).
class None {
public:
  static constexpr const char* name = "none";
  void synchronize(const DriverInput&) {}
  double steering_force() const { return 0.0; }
  bool holds_wheel() const { return true; }
};

} // namespace crosswind::vehicle::driver
