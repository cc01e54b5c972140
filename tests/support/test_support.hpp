#pragma once
// Helpers shared by all test suites: error-message capture and scratch files.

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include <crosswind/core/error.hpp>

namespace crosswind::test {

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

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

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
  const std::string stem = std::string("crosswind_") + std::to_string(::getpid()) + "_" +
                           (info ? info->name() : "test") + "_" + std::to_string(counter++) + suffix;
  const std::string path = (std::filesystem::temp_directory_path() / stem).string();
  std::ofstream(path) << text;
  return path;
}

/// A scratch file removed at scope end.
class TempFile {
public:
  TempFile(const std::string& tag, const std::string& contents) : path_(write_scratch(contents, "_" + tag + ".csv")) {}
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

} // namespace crosswind::test
