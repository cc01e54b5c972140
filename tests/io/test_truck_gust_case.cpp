#include <crosswind/coupling/truck_gust_case.hpp>

#include <string>

#include <gtest/gtest.h>
#include <test_support.hpp>

using crosswind::coupling::default_truck_gust_toml;
using crosswind::coupling::read_truck_gust_case;
using crosswind::io::CaseConfig;

TEST(TruckGustCase, DefaultIsThePapersCase) {
  const CaseConfig c(default_truck_gust_toml());
  const auto k = read_truck_gust_case(c);
  EXPECT_EQ(k.vehicle.mass, 9000.0);
  EXPECT_EQ(k.initial.U, 25.1);
  EXPECT_EQ(k.gust.width, 50.3);
  EXPECT_EQ(k.gust.peak_speed, 25.1);
  EXPECT_EQ(k.run.vehicle_dt, 5.0e-5);
  EXPECT_EQ(k.steering.stiffness, 9.7e4);
  EXPECT_EQ(k.driver_H_unit, "N/cm");
  EXPECT_DOUBLE_EQ(k.driver.gain, 390.0);  // 3.9 N/cm
  EXPECT_EQ(k.body.length, 12.0);
  EXPECT_DOUBLE_EQ(k.x_nose() - k.x_tail(), 12.0);
}

TEST(TruckGustCase, ReadingsAreSelectable) {
  CaseConfig c(default_truck_gust_toml());
  c.set("driver.H_unit=N/mm");
  c.set("aero.moment_reference=mid_wheelbase");
  const auto k = read_truck_gust_case(c);
  EXPECT_DOUBLE_EQ(k.driver.gain, 3900.0);
  EXPECT_DOUBLE_EQ(k.aero.x_moment_ref, k.vehicle.l_front - 0.5 * k.vehicle.wheelbase());
  EXPECT_EQ(k.les.mesh_motion, "moving_body");  // the default
  c.set("les.mesh_motion=rotating_frame");
  EXPECT_EQ(read_truck_gust_case(c).les.mesh_motion, "rotating_frame");
}

TEST(TruckGustCase, BadValuesNameTheirKey) {
  auto message = [](const std::string& assignment) {
    CaseConfig c(default_truck_gust_toml());
    c.set(assignment);
    return crosswind::test::error_of([&] { read_truck_gust_case(c); });
  };
  EXPECT_NE(message("vehicle.mass=-1").find("vehicle.mass"), std::string::npos);
  EXPECT_NE(message("driver.H_unit=furlong").find("driver.H_unit"), std::string::npos);
  EXPECT_NE(message("tire.model=bias_ply").find("tire.model"), std::string::npos);
  EXPECT_NE(message("gust.width=0").find("gust.width"), std::string::npos);
  EXPECT_NE(message("run.output_interval=0.01234").find("run.output_interval"), std::string::npos);
  EXPECT_NE(message("aero.strip.slices=0").find("aero.strip.slices"), std::string::npos);
  EXPECT_NE(message("les.cells_x=4294967312").find("case key 'les.cells_x' must be an integer from"), std::string::npos);
  const std::string motion = message("les.mesh_motion=ale");
  EXPECT_NE(motion.find("les.mesh_motion"), std::string::npos);
  EXPECT_NE(motion.find("rotating_frame"), std::string::npos);  // names the allowed values
}
