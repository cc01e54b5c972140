// Test main: the one place a test executable initializes Kokkos (the library never does).
#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // CTest discovers the tests by listing them; Kokkos would print its start-up warnings
  // into that list, so listing runs without it.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  Kokkos::ScopeGuard guard(argc, argv);
  return RUN_ALL_TESTS();
}
