#pragma once
// Helpers shared by the tire tests: paths of the shipped data and scratch files.

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <crosswind/core/error.hpp>

namespace crosswind::test {

inline std::string tire_data(const std::string& file) { return std::string(CROSSWIND_TEST_DATA_DIR) + "/tires/" + file; }
inline std::string pac2002_toml() { return tire_data("pac2002_truck_315_80R22.5.toml"); }
inline std::string shipped_table_csv() { return tire_data("truck_tire_315_80R22.5_table.csv"); }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes `text` to a fresh file in the temporary directory, named after the running test.
inline std::string write_scratch(const std::string& text, const std::string& suffix) {
  static std::atomic<int> counter{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem = std::string("crosswind_") + (info ? info->name() : "tire") + "_" +
                           std::to_string(counter++) + suffix;
  const std::string path = (std::filesystem::temp_directory_path() / stem).string();
  std::ofstream(path) << text;
  return path;
}

/// The message of the crosswind::Error that `f` throws ("" and a test failure if none, or
/// if it throws something else).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const crosswind::Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected crosswind::Error, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a crosswind::Error, nothing was thrown";
  return {};
}

} // namespace crosswind::test
