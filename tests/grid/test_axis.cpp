#include <crosswind/grid/axis.hpp>

#include <cmath>

#include <gtest/gtest.h>
#include <test_support.hpp>

using crosswind::grid::Axis;

TEST(Axis, UniformCellsAreEqual) {
  const Axis a = Axis::uniform(-1.0, 2.0, 30);
  ASSERT_EQ(a.cells(), 30);
  for (int i = 0; i < 30; ++i) EXPECT_NEAR(a.width(i), 0.1, 1e-14);
  EXPECT_EQ(a.node(0), -1.0);
  EXPECT_EQ(a.node(30), 2.0);
  EXPECT_NEAR(a.max_growth(), 1.0, 1e-12);
}

TEST(Axis, ClusteredCellsFollowTheTanhDensity) {
  // A 100 m axis with a 12 m band (a truck) and cells up to 8x finer there.
  const double lo = -40.0, hi = 60.0, band_lo = -6.0, band_hi = 6.0, ratio = 8.0, w = 3.0;
  const int n = 200;
  const Axis a = Axis::clustered(lo, hi, n, band_lo, band_hi, ratio, w);
  ASSERT_EQ(a.cells(), n);
  EXPECT_EQ(a.node(0), lo);
  EXPECT_EQ(a.node(n), hi);
  auto density = [&](double x) { return 1.0 + (ratio - 1.0) * 0.5 * (std::tanh((x - band_lo) / w) - std::tanh((x - band_hi) / w)); };
  // Node i sits where the integral of the density reaches i/n of its total, so each
  // cell holds 1/n of it: width * density(centre) is the same for every cell, to the
  // midpoint rule's O(width^2 density'') error (below 0.5 % for these cells).
  const double per_cell = a.width(n / 2) * density(a.centre(n / 2));
  for (int i = 0; i < n; ++i) {
    ASSERT_GT(a.width(i), 0.0);
    EXPECT_NEAR(a.width(i) * density(a.centre(i)), per_cell, 5e-3 * per_cell) << "cell " << i;
  }
  // Hence finer cells in the band: the density there is 1 + 7 tanh(2) = 7.75.
  EXPECT_GT(a.width(0) / a.width(n * 2 / 5), 7.5);
  // And smooth: neighbours differ by at most exp(width |ln(density)'|), here below 15 %.
  EXPECT_LT(a.max_growth(), 1.15);
}

TEST(Axis, UserNodesMustIncrease) {
  EXPECT_EQ(Axis::from_nodes({0.0, 0.5, 2.0}).cells(), 2);
  const std::string what = crosswind::test::error_of([] { Axis::from_nodes({0.0, 1.0, 1.0}); });
  EXPECT_TRUE(crosswind::test::contains(what, "node 2")) << what;
  crosswind::test::error_of([] { Axis::uniform(1.0, 0.0, 4); });
  crosswind::test::error_of([] { Axis::clustered(0.0, 1.0, 10, 0.4, 0.6, 0.5, 0.1); });
}
