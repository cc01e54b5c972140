// The steering system on its end stop, inside the vehicle (eq 9 with the wheels resting on
// the stop): a driver pushing the rim with a constant force larger than any aligning torque
// can answer drives the front wheels onto the stop; there the column is a torsion spring
// between the steering wheel and the stop, and the steering wheel settles where
//   K_st (n A − δ_lock) = F_d r / n,   i.e.   A = (δ_lock + F_d r / (n K_st)) / n,
// whatever the tires do (they push on the stop, not on the column). The column rings at
// about 41 rad/s with a damping ratio of 0.89 (docs/theory.md), so 3 s are hundreds of
// decay times: A must sit at the balance to round-off.
//
// Before the fix of issue 21 the stop was decided from δ == lock exactly; the vehicle's
// implicit solve returns δ within 1e-13 of the lock on either side, about half the RK4
// stages took the off-stop branch (the column torque −T instead of the twist), and A wound
// up far past the balance.
#include "vehicle_fixtures.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <report.hpp>

namespace cw = crosswind;

namespace {

// A driver that pushes the rim with a constant force from the start.
struct ConstantForce {
  static constexpr const char* name = "constant_force";
  double force = 0.0;
  void synchronize(const cw::vehicle::driver::DriverInput&) {}
  double steering_force() const { return force; }
  bool holds_wheel() const { return false; }
};

template <class Tire>
void settles_at_the_balance(double force) {
  const cw::aero::QuasiSteady aero(cw::aero::QuasiSteadyParams{}, cw::wind::CrosswindBand{});
  auto truck = cw::test::make_truck<Tire>(cw::vehicle::VehicleState{}, ConstantForce{force});
  const auto& sp = truck.steering().params();
  const double n = sp.ratio_inverse;
  const double lock = force > 0 ? sp.lock : -sp.lock;
  const double balance = (lock + force * sp.wheel_radius / (n * sp.stiffness)) / n;
  double worst_late = 0.0;
  for (int k = 0; k < 5000; ++k) {  // 5 s in 1 ms pieces at dt = 5e-5 s
    truck.advance(1e-3, 5e-5, aero);
    const auto e = truck.evaluate(truck.state(), truck.time(), aero);
    if (truck.time() > 3.0) {
      // The solve returns δ within its tolerance (1e-13) of the lock, on either side.
      ASSERT_NEAR(std::abs(e.delta), sp.lock, 1e-12) << "t = " << truck.time() << ": the wheels left the stop";
      worst_late = std::max(worst_late, std::abs(truck.state().A - balance));
    }
  }
  std::printf("[steering stop] %s, F_d = %.0f N: balance A = %.6f rad, A(5 s) = %.6f rad, max |A - balance| over "
              "3-5 s %.3e rad, dA/dt(5 s) %.3e rad/s\n",
              Tire::name, force, balance, truck.state().A, worst_late, truck.state().dA);
  cw::test::report(std::string("steering_stop.") + Tire::name + ".A_error", std::abs(truck.state().A - balance));
  // After 2 s (80 decay times of the ringing) the transient is below 1e-30 of its start;
  // what is left is round-off of A (~1e-14 of 30 rad). 1e-9 rad leaves room for the
  // column's slow drift with the truck's own deceleration, which does not enter eq 9 on
  // the stop at all: any larger error is the wrong branch.
  EXPECT_LE(std::abs(truck.state().A - balance), 1e-9 * std::abs(balance));
  EXPECT_LE(std::abs(truck.state().dA), 1e-9);
}

} // namespace

TEST(SteeringStop, SteeringWheelSettlesAtTheBalanceOfEq9Linear) { settles_at_the_balance<cw::vehicle::tire::Linear>(3000.0); }
TEST(SteeringStop, SteeringWheelSettlesAtTheBalanceOfEq9MagicFormula) {
  settles_at_the_balance<cw::vehicle::tire::MagicFormula>(-400.0);
}
