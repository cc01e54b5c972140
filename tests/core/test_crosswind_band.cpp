#include <crosswind/wind/crosswind_band.hpp>

#include <gtest/gtest.h>

using crosswind::wind::CrosswindBand;
using crosswind::wind::CrosswindBandParams;

TEST(CrosswindBand, StepHasPaperWidthAndPeak) {
  CrosswindBandParams p;
  p.x_start = 100.0;
  p.rise_length = 0.0;
  const CrosswindBand band(p);
  EXPECT_EQ(band(99.999), 0.0);
  EXPECT_EQ(band(100.001), 25.1);
  EXPECT_EQ(band(150.299), 25.1);
  EXPECT_EQ(band(150.301), 0.0);
  EXPECT_EQ(band(100.0), 0.5 * 25.1);
}

TEST(CrosswindBand, RampIsCentredOnTheEdgesAndMonotone) {
  CrosswindBandParams p;
  p.x_start = 10.0;
  p.rise_length = 4.0;
  p.direction = -1.0;
  const CrosswindBand band(p);
  EXPECT_EQ(band(8.0), 0.0);
  EXPECT_NEAR(band(10.0), -0.5 * 25.1, 1e-12);
  EXPECT_DOUBLE_EQ(band(12.0), -25.1);
  EXPECT_NEAR(band(60.3), -0.5 * 25.1, 1e-12);
  double previous = 0.0;
  for (double x = 7.0; x <= 13.0; x += 0.01) {
    const double v = -band(x);
    EXPECT_GE(v, previous - 1e-15);
    previous = v;
  }
}

TEST(CrosswindBand, RejectsBadParameters) {
  CrosswindBandParams p;
  p.width = -1.0;
  EXPECT_THROW(CrosswindBand{p}, crosswind::Error);
  p = CrosswindBandParams{};
  p.direction = 0.5;
  EXPECT_THROW(CrosswindBand{p}, crosswind::Error);
}
