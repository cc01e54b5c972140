// PAC2002 data sets: the shipped TOML file is the embedded set, and bad files fail with a
// message that names the file and the key.
#include <crosswind/vehicle/tire/magic_formula.hpp>
#include <crosswind/vehicle/tire/pac2002_file.hpp>

#include <regex>
#include <set>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "tire_test_support.hpp"

namespace tire = crosswind::vehicle::tire;
using crosswind::test::error_of;
using crosswind::test::write_scratch;

namespace {

// Every double of the struct is listed once in pac2002_fields(): the loader and operator==
// cannot miss a coefficient that someone adds to the struct.
constexpr std::size_t field_count = std::extent_v<std::remove_reference_t<decltype(tire::pac2002_fields())>>;
static_assert(sizeof(tire::Pac2002Params) == field_count * sizeof(double),
              "every Pac2002Params member must appear in pac2002_fields()");

std::string shipped_text() { return crosswind::test::read_text(crosswind::test::pac2002_toml()); }

// The shipped file with the line that starts with `key =` replaced by `replacement`.
std::string with_line(const std::string& key, const std::string& replacement) {
  const std::regex line("(^|\n)" + key + " = [^\n]*");
  std::string text = std::regex_replace(shipped_text(), line, "$1" + replacement, std::regex_constants::format_first_only);
  EXPECT_NE(text, shipped_text()) << "no line for " << key;
  return text;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

} // namespace

TEST(Pac2002File, FieldListHasUniqueKeysAndPointers) {
  std::set<std::string> keys;
  const auto& fields = tire::pac2002_fields();
  for (const auto& f : fields) {
    EXPECT_TRUE(keys.insert(std::string(f.section) + "." + f.key).second) << f.key;
    // Member pointers have no order: compare each pair.
    for (const auto& g : fields)
      if (&f != &g) {
        EXPECT_FALSE(f.member == g.member) << f.key << " and " << g.key;
      }
  }
}

TEST(Pac2002File, ShippedFileIsTheEmbeddedSet) {
  const tire::Pac2002Params loaded = tire::load_pac2002(crosswind::test::pac2002_toml());
  const tire::Pac2002Params embedded = tire::pac2002_truck_315_80R22_5();
  for (const auto& f : tire::pac2002_fields()) // field by field, so a mismatch names its key
    EXPECT_EQ(loaded.*(f.member), embedded.*(f.member)) << "[" << f.section << "] " << f.key;
  EXPECT_TRUE(loaded == embedded);
  EXPECT_EQ(embedded.pky1, -10.289); // spot check of the embedded numbers themselves
  EXPECT_EQ(embedded.fnomin, 35000.0);
}

TEST(Pac2002File, KeepsTheProvenanceComments) {
  const std::string text = shipped_text();
  EXPECT_TRUE(contains(text, "Tire and Vehicle Dynamics"));
  EXPECT_TRUE(contains(text, "CityBus_Pac02Tire.tir"));
}

TEST(Pac2002File, MissingRequiredKeyIsNamed) {
  const std::string path = write_scratch(with_line("PKY1", "# PKY1 removed"), ".toml");
  const std::string what = error_of([&] { tire::load_pac2002(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_TRUE(contains(what, "PKY1")) << what;
  EXPECT_TRUE(contains(what, "[lateral]")) << what;
  EXPECT_TRUE(contains(what, "missing")) << what;
}

TEST(Pac2002File, MissingOptionalKeyStaysZero) {
  const std::string path = write_scratch(with_line("PTY1", "# PTY1 removed"), ".toml");
  EXPECT_EQ(tire::load_pac2002(path).pty1, 0.0);
}

TEST(Pac2002File, ValueThatIsNotANumberIsNamedWithItsLine) {
  const std::string path = write_scratch(with_line("PDY1", "PDY1 = \"0.74\""), ".toml");
  const std::string what = error_of([&] { tire::load_pac2002(path); });
  EXPECT_TRUE(contains(what, path + ":")) << what;
  EXPECT_TRUE(contains(what, "PDY1")) << what;
  EXPECT_TRUE(contains(what, "a string")) << what;
  const std::string inf = write_scratch(with_line("PDY2", "PDY2 = inf"), ".toml");
  EXPECT_TRUE(contains(error_of([&] { tire::load_pac2002(inf); }), "finite number"));
}

TEST(Pac2002File, IntegerValuesAreNumbers) {
  const std::string path = write_scratch(with_line("FNOMIN", "FNOMIN = 35000"), ".toml");
  EXPECT_EQ(tire::load_pac2002(path).fnomin, 35000.0);
}

TEST(Pac2002File, UnknownKeyIsAnError) {
  const std::string path = write_scratch(with_line("PKY3", "PKY3 = -0.25732\nPKY9 = 1.0"), ".toml");
  const std::string what = error_of([&] { tire::load_pac2002(path); });
  EXPECT_TRUE(contains(what, "unknown key 'PKY9'")) << what;
  EXPECT_TRUE(contains(what, path)) << what;
}

TEST(Pac2002File, OtherSectionsAreIgnored) {
  // [longitudinal] and [rolling] hold keys this model does not know; they must not matter.
  const std::string path = write_scratch(shipped_text() + "\n[overturning]\nQSX1 = 0.1\n", ".toml");
  EXPECT_TRUE(tire::load_pac2002(path) == tire::pac2002_truck_315_80R22_5());
}

TEST(Pac2002File, ScalingSectionIsRead) {
  const std::string path = write_scratch(shipped_text() + "\n[scaling]\nLKY = 0.5\nLMUY = 0.9\n", ".toml");
  const tire::Pac2002Params p = tire::load_pac2002(path);
  EXPECT_EQ(p.lky, 0.5);
  EXPECT_EQ(p.lmuy, 0.9);
  EXPECT_EQ(p.lcy, 1.0);
  // LKY scales the cornering stiffness Ky linearly.
  const double k = tire::MagicFormula(p).lateral_coefficients(35000.0).Ky;
  const double k1 = tire::MagicFormula().lateral_coefficients(35000.0).Ky;
  EXPECT_DOUBLE_EQ(k, 0.5 * k1);
}

TEST(Pac2002File, UnreadablePathIsNamed) {
  const std::string path = "/nonexistent/crosswind/no_such_tire.toml";
  const std::string what = error_of([&] { tire::load_pac2002(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_TRUE(contains(what, "cannot open")) << what;
}

TEST(Pac2002File, ParseErrorNamesFileLineAndColumn) {
  // Line 1 of the scratch file is the broken one, so the position is known.
  const std::string path = write_scratch("PKY1 = = -10.289\n" + shipped_text(), ".toml");
  const std::string what = error_of([&] { tire::load_pac2002(path); });
  EXPECT_TRUE(contains(what, path + ":1:")) << what;
  EXPECT_TRUE(contains(what, "TOML")) << what;
}

TEST(Pac2002File, SectionThatIsNotATableIsNamed) {
  const std::string path = write_scratch("lateral = 3\n", ".toml");
  const std::string what = error_of([&] { tire::load_pac2002(path); });
  EXPECT_TRUE(contains(what, "lateral")) << what;
  EXPECT_TRUE(contains(what, "must be a table")) << what;
}

TEST(MagicFormulaParams, RejectsAnotherSignConvention) {
  tire::Pac2002Params p = tire::pac2002_truck_315_80R22_5();
  p.pky1 = 10.289; // as a data set in a convention with Fy > 0 for positive slip would have it
  EXPECT_TRUE(contains(error_of([&] { tire::MagicFormula{p}; }), "PKY1"));
  p = tire::pac2002_truck_315_80R22_5();
  p.fnomin = 0;
  EXPECT_TRUE(contains(error_of([&] { tire::MagicFormula{p}; }), "FNOMIN"));
}
