// No wind and no steering: the truck stays on the track exactly. Wind from -Y and from +Y:
// mirrored trajectories. For every tire model, with the Yoshimoto driver.
#include "vehicle_fixtures.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <report.hpp>

namespace cw = crosswind;

namespace {
template <class Tire>
class Symmetry : public ::testing::Test {};
using Tires = ::testing::Types<cw::vehicle::tire::Linear, cw::vehicle::tire::MagicFormula, cw::vehicle::tire::Table>;
TYPED_TEST_SUITE(Symmetry, Tires);

template <class Tire>
std::vector<cw::vehicle::VehicleState> drive(double direction, double peak) {
  cw::wind::CrosswindBandParams g;
  g.direction = direction;
  g.peak_speed = peak;
  const cw::aero::QuasiSteady aero(cw::aero::QuasiSteadyParams{}, cw::wind::CrosswindBand(g));
  auto truck = cw::test::make_truck<Tire>(cw::vehicle::VehicleState{}, cw::vehicle::driver::Yoshimoto{});
  std::vector<cw::vehicle::VehicleState> out;
  for (int k = 0; k < 200; ++k) {  // 20 s in 0.1 s pieces
    truck.advance(0.1, 5.0e-4, aero);
    out.push_back(truck.state());
  }
  return out;
}
} // namespace

TYPED_TEST(Symmetry, NoWindNoSteeringStaysOnTheTrack) {
  const auto path = drive<TypeParam>(1.0, 0.0);
  for (const auto& s : path) {
    // Left and right tires cancel exactly at zero slip (mirror rule), so nothing ever
    // leaves zero: round-off would show as a nonzero value.
    ASSERT_EQ(s.Y, 0.0);
    ASSERT_EQ(s.psi, 0.0);
    ASSERT_EQ(s.V, 0.0);
    ASSERT_EQ(s.r, 0.0);
  }
  EXPECT_NEAR(path.back().X, 25.1 * 20.0, 1e-9);
}

TYPED_TEST(Symmetry, WindFromEitherSideGivesMirroredTrajectories) {
  const auto a = drive<TypeParam>(1.0, 25.1);
  const auto b = drive<TypeParam>(-1.0, 25.1);
  double y_max = 0.0;
  for (const auto& s : a) y_max = std::max(y_max, std::abs(s.Y));
  ASSERT_GT(y_max, 0.5);  // the gust does move the truck
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k].Y + b[k].Y));
  crosswind::test::report(std::string("mirror.") + TypeParam::name + ".max_abs_Y", y_max);
  crosswind::test::report(std::string("mirror.") + TypeParam::name + ".max_abs_Y_plus_mirrored_Y", worst);
  for (std::size_t k = 0; k < a.size(); ++k) {
    // Mirroring only reorders floating-point sums, so the paths agree to round-off
    // amplified over 20 s: 1e-9 of the deviation's size.
    EXPECT_NEAR(a[k].Y, -b[k].Y, 1e-9 * y_max);
    EXPECT_NEAR(a[k].psi, -b[k].psi, 1e-9);
    EXPECT_NEAR(a[k].X, b[k].X, 1e-9 * a[k].X);
  }
}
