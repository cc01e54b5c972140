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

TEST(CaseConfig, EditDistanceCountsASwapAsOneEdit) {
  using crosswind::io::edit_distance;
  EXPECT_EQ(edit_distance("cells_x", "cells_x"), 0u);
  EXPECT_EQ(edit_distance("cell_x", "cells_x"), 1u);   // a deletion
  EXPECT_EQ(edit_distance("clels_x", "cells_x"), 1u);  // two neighbours swapped
  EXPECT_EQ(edit_distance("cells_y", "cells_x"), 1u);  // a substitution
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(CaseConfig, ClosestNameOnlyWhenReasonablyClose) {
  using crosswind::io::closest_name;
  const std::vector<std::string> keys{"duration", "steps", "name", "flags"};
  EXPECT_EQ(closest_name("durration", keys), "duration");
  EXPECT_EQ(closest_name("step", keys), "steps");
  EXPECT_EQ(closest_name("colour", keys), "");  // 4 edits from any: no suggestion
  // Up to max(2, length / 3) edits: a long name tolerates more.
  EXPECT_EQ(closest_name("outptu_intervall", {"output_interval"}), "output_interval");
  EXPECT_EQ(closest_name("beta", {"beta_deg", "speed"}), "beta_deg");  // a name cut short
  EXPECT_EQ(closest_name("be", {"beta_deg", "speed"}), "");             // too short to tell
  EXPECT_EQ(crosswind::io::did_you_mean("nmae", keys), " (did you mean 'name'?)");
  EXPECT_EQ(crosswind::io::did_you_mean("zzzz", keys), "");
}

TEST(CaseConfig, UnknownKeySuggestsTheNearestKey) {
  CaseConfig c(schema);
  auto message = [&](const std::string& assignment) { return crosswind::test::error_of([&] { c.set(assignment); }); };
  // The same table first.
  EXPECT_NE(message("run.durration=3.0").find("unknown case key 'run.durration' (did you mean 'run.duration'?)"),
            std::string::npos);
  // A key of that name in another table.
  EXPECT_NE(message("run.on=true").find("(did you mean 'run.inner.on'?)"), std::string::npos) << message("run.on=true");
  // Nothing near: no suggestion.
  const std::string far = message("run.colour=1");
  EXPECT_NE(far.find("unknown case key 'run.colour'"), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(CaseConfig, UnknownSectionSuggestsTheNearestSection) {
  CaseConfig c(schema);
  const std::string nested = crosswind::test::error_of([&] { c.set("run.iner.on=true"); });
  EXPECT_NE(nested.find("unknown case section '[run.iner]' (did you mean '[run.inner]'?)"), std::string::npos) << nested;
  const std::string path = write_temp("crosswind_unknown_section.toml", "[rnu]\nduration = 3.0\n");
  const std::string top = crosswind::test::error_of([&] { c.merge_file(path); });
  EXPECT_NE(top.find(path + ": unknown case section '[rnu]' (did you mean '[run]'?)"), std::string::npos) << top;
}

TEST(CaseConfig, EmptyOrMissingCaseFilesAreRejected) {
  CaseConfig c(schema);
  auto message = [&](const std::string& path) { return crosswind::test::error_of([&] { c.merge_file(path); }); };
  EXPECT_NE(message(write_temp("crosswind_empty.toml", "")).find("the case file is empty"), std::string::npos);
  EXPECT_NE(message(write_temp("crosswind_blank.toml", " \n\t\n")).find("the case file is empty"), std::string::npos);
  EXPECT_NE(message(write_temp("crosswind_comments.toml", "# nothing\n")).find("sets no key"), std::string::npos);
  EXPECT_NE(message("/nonexistent/case.toml").find("cannot read the case file '/nonexistent/case.toml': it does not exist"),
            std::string::npos);
  EXPECT_NE(message(write_temp("crosswind_prose.toml", "just prose\n")).find("not a valid TOML case file"),
            std::string::npos);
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
