#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>

#include <cmath>

#include <gtest/gtest.h>

namespace {

// The kernel in a free function: CUDA allows no device lambda in a private member function
// such as GoogleTest's TestBody.
double math_in_a_kernel() {
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "crosswind::test::math", Kokkos::RangePolicy<>(0, 16),
      KOKKOS_LAMBDA(const int i, double& acc) {
        const double x = 0.1 * (i + 1);
        acc += crosswind::math::sqrt(x) + crosswind::math::atan2(x, 1.0) + crosswind::math::exp(-x) +
               crosswind::math::max(x, 0.5) - crosswind::math::abs(-x);
      },
      sum);
  return sum;
}

} // namespace

TEST(MathCompat, ForwardsToKokkosInsideAKernel) {
  // The forwarding header must give the same numbers as std:: on the host, evaluated in a kernel.
  const double sum = math_in_a_kernel();
  double expected = 0.0;
  for (int i = 0; i < 16; ++i) {
    const double x = 0.1 * (i + 1);
    expected += std::sqrt(x) + std::atan2(x, 1.0) + std::exp(-x) + std::max(x, 0.5) - std::abs(-x);
  }
  EXPECT_NEAR(sum, expected, 1e-13 * std::abs(expected));
}

TEST(Error, RequireNamesTheConditionAndMessage) {
  try {
    CROSSWIND_REQUIRE(1 + 1 == 3, "key {} is wrong", "vehicle.mass");
    FAIL() << "CROSSWIND_REQUIRE did not throw";
  } catch (const crosswind::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("key vehicle.mass is wrong"), std::string::npos) << what;
    EXPECT_NE(what.find("1 + 1 == 3"), std::string::npos) << what;
  }
}
