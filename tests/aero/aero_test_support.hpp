#pragma once
// Helpers shared by the aero tests: error-message capture and temporary CSV files.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include <crosswind/core/error.hpp>

namespace crosswind::aero::test {

/// The message of the crosswind::Error that f throws, or "<no error>".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const crosswind::Error& e) {
    return e.what();
  }
  return "<no error>";
}

/// A file in the temporary directory, unique to this process and test, removed at scope end.
class TempFile {
public:
  TempFile(const std::string& tag, const std::string& contents) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::temp_directory_path() /
             ("crosswind_aero_" + std::to_string(::getpid()) + "_" + info->name() + "_" + tag + ".csv"))
                .string();
    std::ofstream(path_) << contents;
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace crosswind::aero::test
