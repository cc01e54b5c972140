#pragma once
// Helpers of the tire tests: paths of the shipped tire data (and the shared helpers).

#include <string>

#include <test_support.hpp>

namespace crosswind::test {

inline std::string tire_data(const std::string& file) { return std::string(CROSSWIND_TEST_DATA_DIR) + "/tires/" + file; }
inline std::string pac2002_toml() { return tire_data("pac2002_truck_315_80R22.5.toml"); }
inline std::string shipped_table_csv() { return tire_data("truck_tire_315_80R22.5_table.csv"); }

} // namespace crosswind::test
