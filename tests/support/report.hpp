#pragma once
// Prints a measured value of a verification test ("[ measured ] name = value"), so that
// `ctest -L verification -V` shows the numbers docs/validation.md quotes, and records it
// as a test property (GoogleTest's XML output).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace crosswind::test {
inline void report(const std::string& name, double value) {
  std::printf("[ measured ] %s = %.10g\n", name.c_str(), value);
  ::testing::Test::RecordProperty(name, std::to_string(value));
}
} // namespace crosswind::test
