#include <crosswind/io/csv.hpp>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

using crosswind::io::CsvTable;
using crosswind::io::CsvWriter;

TEST(Csv, WriterOutputReadsBack) {
  const std::string path = ::testing::TempDir() + "crosswind_csv_roundtrip.csv";
  {
    CsvWriter w(path, {"t", "Fw"});
    w.row({0.0, 1.5});
    w.row({0.01, -2.25e4});
  }
  const CsvTable t = CsvTable::read(path);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("Fw")[1], -2.25e4);
  EXPECT_THROW(t.column("Mw"), crosswind::Error);
}

TEST(Csv, BadCellNamesFileLineAndColumn) {
  const std::string path = ::testing::TempDir() + "crosswind_csv_bad.csv";
  std::ofstream(path) << "t,Fw\n0,1\n0.1,abc\n";
  try {
    CsvTable::read(path);
    FAIL();
  } catch (const crosswind::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":3"), std::string::npos) << what;
    EXPECT_NE(what.find("'Fw'"), std::string::npos) << what;
  }
  std::ofstream(path) << "t,Fw\n0,1,2\n";
  EXPECT_THROW(CsvTable::read(path), crosswind::Error);
  EXPECT_THROW(CsvTable::read("/nonexistent.csv"), crosswind::Error);
}
