#include <crosswind/io/case_config.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <test_support.hpp>

using crosswind::io::CaseConfig;

namespace {
const char* schema = R"([run]
duration = 20.0
steps = 10
name = "a"
flags = [1.0, 2.0]
[run.inner]
on = true
)";

std::string write_temp(const std::string& name, const std::string& text) {
  return crosswind::test::write_scratch(text, name);
}
} // namespace

TEST(CaseConfig, LayersOverrideTheDefault) {
  CaseConfig c(schema);
  c.merge_text("[run]\nduration = 5\n", "preset");
  c.set("run.name=b");
  c.set("run.inner.on=false");
  c.set("run.flags=[3, 4, 5]");
  EXPECT_EQ(c.number("run.duration"), 5.0);
  EXPECT_EQ(c.string("run.name"), "b");
  EXPECT_FALSE(c.boolean("run.inner.on"));
  EXPECT_EQ(c.numbers("run.flags").size(), 3u);
  EXPECT_EQ(c.integer("run.steps"), 10);
}

TEST(CaseConfig, UnknownKeyNamesTheKeyAndTheFile) {
  CaseConfig c(schema);
  const std::string path = write_temp("crosswind_unknown.toml", "[run]\ndurration = 3.0\n");
  const std::string what = crosswind::test::error_of([&] { c.merge_file(path); });
  EXPECT_NE(what.find("unknown case key 'run.durration'"), std::string::npos) << what;
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(crosswind::test::error_of([&] { c.set("run.inner.off=1"); }).find("'run.inner.off'"), std::string::npos);
}

TEST(CaseConfig, WrongKindsAreRejected) {
  CaseConfig c(schema);
  EXPECT_NE(crosswind::test::error_of([&] { c.set("run.duration=\"long\""); }).find("run.duration"), std::string::npos);
  EXPECT_NE(crosswind::test::error_of([&] { c.set("run.steps=2.5"); }).find("must be an integer"), std::string::npos);
  EXPECT_NE(crosswind::test::error_of([&] { c.set("run=3"); }).find("is a table"), std::string::npos);
  EXPECT_NE(crosswind::test::error_of([&] { c.set("nonsense"); }).find("key=value"), std::string::npos);
}

TEST(CaseConfig, SyntaxErrorNamesFileLineAndColumn) {
  CaseConfig c(schema);
  const std::string path = write_temp("crosswind_syntax.toml", "[run]\nduration = = 3\n");
  const std::string what = crosswind::test::error_of([&] { c.merge_file(path); });
  EXPECT_NE(what.find(path + ":2:"), std::string::npos) << what;
  EXPECT_NE(crosswind::test::error_of([&] { c.merge_file("/nonexistent/case.toml"); }).find("/nonexistent/case.toml"),
            std::string::npos);
}

TEST(CaseConfig, DumpReadsBackToTheSameValues) {
  CaseConfig c(schema);
  c.set("run.duration=0.1");
  c.set("run.name=\"with \\\"quotes\\\"\"");
  const std::string path = write_temp("crosswind_dump.toml", c.dump());
  CaseConfig d(schema);
  d.merge_file(path);
  EXPECT_EQ(d.number("run.duration"), 0.1);  // shortest exact form: no digits lost
  EXPECT_EQ(d.string("run.name"), "with \"quotes\"");
  EXPECT_EQ(d.dump(), c.dump());
}

// 2^53 + 1 has no double: toml++'s value<double>() is then empty, and reading it anyway was
// undefined behaviour (an empty std::optional dereferenced; found for the fuzz target,
// tests/fuzz). A real key takes such an integer rounded; a message prints it exactly.
TEST(CaseConfig, IntegersBeyondTwoToThe53AreNumbers) {
  CaseConfig c(schema);
  c.merge_text("[run]\nduration = 9007199254740993\nflags = [9007199254740993, 1]\n", "big");
  EXPECT_EQ(c.number("run.duration"), 9007199254740992.0);
  EXPECT_EQ(c.numbers("run.flags").front(), 9007199254740992.0);
  const std::string what = crosswind::test::error_of([&] { c.set("run.name=9007199254740993"); });
  EXPECT_NE(what.find("case key 'run.name' must be like its default (the string \"a\"), got the number "
                      "9007199254740993"),
            std::string::npos)
      << what;
}

// A count read into an int: 2^32 + 16 cells used to become 16 cells.
TEST(CaseConfig, IntegersBeyondAnIntAreErrors) {
  CaseConfig c(schema);
  c.set("run.steps=4294967312");
  const std::string what = crosswind::test::error_of([&] { (void)c.integer("run.steps"); });
  EXPECT_NE(what.find("case key 'run.steps' must be an integer from -2147483648 to 2147483647, it is the number "
                      "4294967312"),
            std::string::npos)
      << what;
}
