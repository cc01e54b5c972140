// Table tire: bilinear interpolation by hand, the behaviour outside the grid, the CSV
// round trip and the errors for malformed files.
#include <crosswind/vehicle/tire/linear.hpp>
#include <crosswind/vehicle/tire/table.hpp>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tire_test_support.hpp"

namespace tire = crosswind::vehicle::tire;
using crosswind::test::error_of;
using crosswind::test::write_scratch;

namespace {

// Loads 10 and 20 kN, slip 0 and 0.1 rad; values chosen so every interpolation is a
// short hand calculation.
const char* small_csv = "# hand-made table\n"
                        "Fz,alpha,Fy,Mz\n"
                        "20000,0.1,1800,-80\n"
                        "10000,0,0,0\n"
                        "10000,0.1,1000,-50\n"
                        "20000,0,0,0\n";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

} // namespace

TEST(TableTire, BilinearBetweenNodesByHand) {
  const tire::Table t = tire::Table::from_csv(write_scratch(small_csv, ".csv"));
  // Midpoint: the mean of the four corners. Fy = (0 + 1000 + 0 + 1800)/4 = 700 N,
  // Mz = (0 − 50 + 0 − 80)/4 = −32.5 N·m.
  const tire::TireForces mid = t.evaluate(15000.0, 0.05, tire::Side::left);
  EXPECT_DOUBLE_EQ(mid.Fy, 700.0);
  EXPECT_DOUBLE_EQ(mid.Mz, -32.5);
  // Off-centre: Fz weight 0.3, alpha weight 0.25: Fy = 0.25·(0.7·1000 + 0.3·1800) = 310 N.
  EXPECT_DOUBLE_EQ(t.evaluate(13000.0, 0.025, tire::Side::left).Fy, 310.0);
  // Nodes are reproduced exactly.
  EXPECT_EQ(t.evaluate(20000.0, 0.1, tire::Side::left).Fy, 1800.0);
  EXPECT_EQ(t.evaluate(10000.0, 0.1, tire::Side::left).Mz, -50.0);
  // Right tire: the mirror image.
  EXPECT_DOUBLE_EQ(t.evaluate(15000.0, -0.05, tire::Side::right).Fy, -700.0);
  EXPECT_DOUBLE_EQ(t.evaluate(15000.0, -0.05, tire::Side::right).Mz, 32.5);
  // Slope at zero slip: 0 is the first node, so only the right-hand cell counts and the
  // left side is saturated: (0 + 14000 N/rad)/2 at 15 kN.
  EXPECT_DOUBLE_EQ(t.cornering_stiffness(15000.0), 0.5 * 14000.0);
}

TEST(TableTire, OutsideTheGrid) {
  const tire::Table t = tire::Table::from_csv(write_scratch(small_csv, ".csv"));
  // Slip beyond the table: saturated at the edge value.
  EXPECT_EQ(t.evaluate(20000.0, 0.4, tire::Side::left).Fy, 1800.0);
  EXPECT_EQ(t.evaluate(10000.0, -0.2, tire::Side::left).Fy, 0.0);
  // Load above the table: clamped.
  EXPECT_EQ(t.evaluate(50000.0, 0.1, tire::Side::left).Fy, 1800.0);
  // Load below the smallest (10 kN): that row scaled with Fz/10 kN, down to 0.
  EXPECT_DOUBLE_EQ(t.evaluate(2500.0, 0.1, tire::Side::left).Fy, 250.0);
  EXPECT_DOUBLE_EQ(t.evaluate(2500.0, 0.1, tire::Side::left).Mz, -12.5);
  EXPECT_EQ(t.evaluate(0.0, 0.1, tire::Side::left).Fy, 0.0);
  // NaN in gives NaN out (never a finite force from a broken state).
  EXPECT_TRUE(std::isnan(t.evaluate(15000.0, std::nan(""), tire::Side::left).Fy));
}

TEST(TableTire, RoundTripThroughCsv) {
  const tire::Linear linear;
  const tire::Table made = tire::tabulate(linear, tire::uniform_nodes(0.0, 40000.0, 5000.0),
                                          tire::uniform_nodes(-0.2, 0.2, 0.05));
  EXPECT_TRUE(made.uniform());
  const std::string path = write_scratch("", ".csv");
  made.write_csv(path, {"round trip"});
  const tire::Table read = tire::Table::from_csv(path);
  ASSERT_EQ(read.loads().size(), 9u);
  ASSERT_EQ(read.slip_angles().size(), 9u);
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t j = 0; j < 9; ++j) {
      // 10 significant digits in the file: relative 5e-10 of the value.
      const auto& a = made.node(i, j);
      const auto& b = read.node(i, j);
      EXPECT_NEAR(a.Fy, b.Fy, 1e-9 * std::abs(a.Fy) + 1e-12);
      EXPECT_NEAR(a.Mz, b.Mz, 1e-9 * std::abs(a.Mz) + 1e-12);
    }
  // Linear in alpha, so the table is exact between slip nodes at a node load.
  EXPECT_NEAR(read.evaluate(20000.0, 0.123, tire::Side::left).Fy, linear.evaluate(20000.0, 0.123, tire::Side::left).Fy,
              1e-9 * 20000.0);
}

TEST(TableTire, UniformAndNonUniformLookupsAgree) {
  // The same nodes except one slip node removed: the O(1) and binary-search lookups must
  // give the same numbers in the cells the two grids share.
  const tire::Linear linear;
  const auto loads = tire::uniform_nodes(0.0, 40000.0, 5000.0);
  const auto angles = tire::uniform_nodes(-0.2, 0.2, 0.05);
  auto holes = angles;
  holes.erase(holes.begin() + 2);
  const tire::Table uniform = tire::tabulate(linear, loads, angles);
  const tire::Table gappy = tire::tabulate(linear, loads, holes);
  EXPECT_TRUE(uniform.uniform());
  EXPECT_FALSE(gappy.uniform());
  for (double Fz : {1234.0, 17500.0, 39999.0})
    for (double a : {-0.2, -0.17, 0.0, 0.031, 0.1, 0.2, 0.35}) {
      EXPECT_NEAR(uniform.evaluate(Fz, a, tire::Side::left).Fy, gappy.evaluate(Fz, a, tire::Side::left).Fy,
                  1e-9 * std::abs(uniform.evaluate(Fz, a, tire::Side::left).Fy) + 1e-9)
          << Fz << " " << a;
    }
}

TEST(TableTire, MissingColumnIsNamed) {
  const std::string path = write_scratch("Fz,alpha,Fy\n1,0,0\n1,1,1\n2,0,0\n2,1,1\n", ".csv");
  const std::string what = error_of([&] { tire::Table::from_csv(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_TRUE(contains(what, "missing: Mz")) << what;
}

TEST(TableTire, NonRectangularGridNamesTheMissingNode) {
  const std::string path = write_scratch("Fz,alpha,Fy,Mz\n10000,0,0,0\n10000,0.1,1000,-50\n20000,0,0,0\n", ".csv");
  const std::string what = error_of([&] { tire::Table::from_csv(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_TRUE(contains(what, "not a rectangular grid")) << what;
  EXPECT_TRUE(contains(what, "Fz = 20000 N, alpha = 0.1 rad")) << what;
}

TEST(TableTire, DuplicateNodeIsNamed) {
  const std::string path = write_scratch(std::string(small_csv) + "10000,0.1,1000,-50\n", ".csv");
  const std::string what = error_of([&] { tire::Table::from_csv(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_TRUE(contains(what, "duplicate node (Fz = 10000 N, alpha = 0.1 rad)")) << what;
  EXPECT_TRUE(contains(what, "rows 3 and 5")) << what;
}

TEST(TableTire, TooFewValuesOnAnAxis) {
  const std::string one_slip = write_scratch("Fz,alpha,Fy,Mz\n10000,0,0,0\n20000,0,0,0\n", ".csv");
  std::string what = error_of([&] { tire::Table::from_csv(one_slip); });
  EXPECT_TRUE(contains(what, one_slip)) << what;
  EXPECT_TRUE(contains(what, "at least 2 distinct slip angles")) << what;
  const std::string one_load = write_scratch("Fz,alpha,Fy,Mz\n10000,0,0,0\n10000,0.1,1,0\n", ".csv");
  what = error_of([&] { tire::Table::from_csv(one_load); });
  EXPECT_TRUE(contains(what, "at least 2 distinct loads")) << what;
}

TEST(TableTire, BadNumbersAndBadPaths) {
  const std::string text = write_scratch("Fz,alpha,Fy,Mz\n10000,0,zero,0\n", ".csv");
  std::string what = error_of([&] { tire::Table::from_csv(text); });
  EXPECT_TRUE(contains(what, text + ":2")) << what; // file and line from the CSV reader
  EXPECT_TRUE(contains(what, "Fy")) << what;
  const std::string negative = write_scratch("Fz,alpha,Fy,Mz\n-5,0,0,0\n-5,1,0,0\n5,0,0,0\n5,1,0,0\n", ".csv");
  EXPECT_TRUE(contains(error_of([&] { tire::Table::from_csv(negative); }), "negative load"));
  what = error_of([&] { tire::Table::from_csv("/nonexistent/tire.csv"); });
  EXPECT_TRUE(contains(what, "/nonexistent/tire.csv")) << what;
}

TEST(TableTire, UniformNodesAreExactAtTheEnds) {
  const auto x = tire::uniform_nodes(-0.5, 0.5, 0.005);
  ASSERT_EQ(x.size(), 201u);
  EXPECT_EQ(x.front(), -0.5);
  EXPECT_EQ(x[100], 0.0);
  EXPECT_EQ(x.back(), 0.5);
  EXPECT_TRUE(contains(error_of([] { tire::uniform_nodes(0.0, 1.0, 0.3); }), "whole number"));
}
