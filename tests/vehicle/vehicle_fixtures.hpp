#pragma once
// Shared set-up of the vehicle tests: the default truck with a chosen tire, driver and
// aerodynamics, and a provider with no aerodynamic load at all.
#include <array>
#include <string>

#include <crosswind/aero.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/vehicle/driver/none.hpp>
#include <crosswind/vehicle/driver/yoshimoto.hpp>
#include <crosswind/vehicle/planar_vehicle.hpp>
#include <crosswind/vehicle/steering/paper_steering.hpp>
#include <crosswind/vehicle/tire.hpp>

namespace crosswind::test {

/// No air at all: isolates the vehicle, tires and steering from aerodynamics.
struct StillAir {
  static constexpr const char* name = "still_air";
  AeroLoads evaluate(const BodyKinematics&) const { return {}; }
};

template <class Tire>
Tire make_tire();
template <>
inline vehicle::tire::Linear make_tire<vehicle::tire::Linear>() { return vehicle::tire::Linear{}; }
template <>
inline vehicle::tire::MagicFormula make_tire<vehicle::tire::MagicFormula>() {
  return vehicle::tire::MagicFormula(vehicle::tire::pac2002_truck_315_80R22_5());
}
template <>
inline vehicle::tire::Table make_tire<vehicle::tire::Table>() {
  return vehicle::tire::Table::from_csv(std::string(CROSSWIND_TEST_DATA_DIR) + "/tires/truck_tire_315_80R22.5_table.csv");
}

template <class Tire, class Driver = vehicle::driver::None>
auto make_truck(const vehicle::VehicleState& initial, const Driver& driver = Driver{},
                const vehicle::TruckParams& params = vehicle::TruckParams{}) {
  const Tire t = make_tire<Tire>();
  return vehicle::PlanarVehicle<Tire, Driver, vehicle::steering::PaperSteering>(
      params, std::array<Tire, 3>{t, t, t}, driver, vehicle::steering::PaperSteering{}, initial);
}

} // namespace crosswind::test
