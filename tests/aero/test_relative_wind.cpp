#include <crosswind/aero/relative_wind.hpp>

#include <gtest/gtest.h>

#include <cmath>

using crosswind::aero::relative_wind;
using crosswind::math::pi;

TEST(AeroRelativeWind, CrosswindEqualToSpeedGives45Degrees) {
  const auto w = relative_wind(25.1, 0.0, 1.0, 25.1, 0.0);
  EXPECT_DOUBLE_EQ(w.ax, -25.1);
  EXPECT_DOUBLE_EQ(w.ay, 25.1);
  EXPECT_NEAR(w.beta, pi / 4.0, 1e-15);
  EXPECT_NEAR(w.VR, 25.1 * std::sqrt(2.0), 1e-12);
}

TEST(AeroRelativeWind, StillAirIsAHeadwind) {
  const auto w = relative_wind(0.0, std::sin(0.1), std::cos(0.1), 20.0, 0.0);
  EXPECT_EQ(w.beta, 0.0);
  EXPECT_DOUBLE_EQ(w.VR, 20.0);
}

TEST(AeroRelativeWind, YawAndLateralVelocityEnter) {
  // Nose turned towards +Y (ψ > 0) into a wind towards +Y: part of the wind becomes a tailwind.
  const double psi = 0.2, Vcw = 10.0, U = 25.0, V = 0.5;
  const auto w = relative_wind(Vcw, std::sin(psi), std::cos(psi), U, V);
  EXPECT_DOUBLE_EQ(w.ax, Vcw * std::sin(psi) - U);
  EXPECT_DOUBLE_EQ(w.ay, Vcw * std::cos(psi) - V);
  EXPECT_NEAR(w.beta, std::atan2(Vcw * std::cos(psi) - V, U - Vcw * std::sin(psi)), 1e-15);
  // Moving sideways with the wind lowers β; the vehicle drifting at the wind speed sees none.
  EXPECT_LT(w.beta, relative_wind(Vcw, std::sin(psi), std::cos(psi), U, 0.0).beta);
  EXPECT_NEAR(relative_wind(Vcw, 0.0, 1.0, U, Vcw).beta, 0.0, 1e-15);
}

TEST(AeroRelativeWind, IsOddInTheLateralComponent) {
  for (double ay : {0.3, 4.0, 25.0}) {
    const auto a = relative_wind(ay, 0.0, 1.0, 25.0, 0.0);
    const auto b = relative_wind(-ay, 0.0, 1.0, 25.0, 0.0);
    EXPECT_EQ(a.beta, -b.beta);
    EXPECT_EQ(a.VR, b.VR);
  }
}
