#pragma once
/// \file pac2002_file.hpp
/// \brief Reading a PAC2002 data set from TOML into `Pac2002Params`.
///
/// The file holds the .tir sections as TOML tables with the .tir key names:
/// [model], [dimension], [vertical], [lateral], [aligning] and, optionally, [scaling]
/// (LFZO, LMUY, LKY, LCY, LEY, LHY, LVY, LTR, LRES; each 1 when absent). Other sections
/// ([longitudinal], [rolling], ...) are ignored. Inside the sections that are read, every
/// key must be one `Pac2002Params` knows (a misspelt key is an error, not a silent
/// default), every value a finite number, and every coefficient the zero-camber pure
/// side-slip formulas use must be present (`pac2002_fields()` marks them). Coefficients
/// that are known but absent stay 0. See data/tires/pac2002_truck_315_80R22.5.toml.

#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>
#include <crosswind/io/case_node.hpp>
#include <crosswind/vehicle/tire/pac2002_params.hpp>

namespace crosswind::vehicle::tire {

namespace detail {

inline const char* pac2002_kind_name(io::CaseNodeKind t) {
  switch (t) {
  case io::CaseNodeKind::string: return "a string";
  case io::CaseNodeKind::boolean: return "a boolean";
  case io::CaseNodeKind::array: return "an array";
  case io::CaseNodeKind::table: return "a table";
  case io::CaseNodeKind::date: return "a date";
  case io::CaseNodeKind::time: return "a time";
  case io::CaseNodeKind::date_time: return "a date-time";
  default: return "not a number";
  }
}

/// A number node as a double when the double is exact: a floating-point value, or an
/// integer of magnitude up to 2^53 (none for a larger one, or for another kind).
inline std::optional<double> pac2002_number(const io::CaseNode& n) {
  constexpr std::int64_t largest_whole_double = std::int64_t{1} << 53;
  if (n.is_floating()) return n.floating_value();
  if (n.is_integer() && n.integer_value() >= -largest_whole_double && n.integer_value() <= largest_whole_double)
    return static_cast<double>(n.integer_value());
  return std::nullopt;
}

inline const Pac2002Field* find_pac2002_field(std::string_view section, std::string_view key) {
  for (const auto& f : pac2002_fields())
    if (section == f.section && key == f.key) return &f;
  return nullptr;
}

} // namespace detail

/// \brief Reads a PAC2002 data set (TOML, see the file documentation).
/// \param path the TOML file.
/// \throws crosswind::Error naming the file (and line, column, section and key where they
/// apply) when the file cannot be read or parsed, a key is unknown or missing, or a value is
/// not a finite number.
inline Pac2002Params load_pac2002(const std::string& path) {
  std::ostringstream text;
  {
    std::ifstream probe(path, std::ios::binary);
    CROSSWIND_REQUIRE(probe.good(), "cannot open PAC2002 tire file '{}'", path);
    text << probe.rdbuf();  // a read error (a folder) leaves it empty: then every required key is missing
  }
  io::CaseNode doc;
  try {
    doc = io::parse_toml(text.str(), path);
  } catch (const io::TomlParseError& e) {
    throw Error(fmt::format("{}:{}:{}: not valid TOML: {}", path, e.line(), e.column(), e.description()));
  }

  static constexpr const char* sections[] = {"model", "dimension", "vertical", "lateral", "aligning", "scaling"};
  Pac2002Params p;
  for (const char* section : sections) {
    const io::CaseNode* node = doc.get(section);
    if (node == nullptr) continue;
    const io::CaseNode* table = node->is_table() ? node : nullptr;
    CROSSWIND_REQUIRE(table != nullptr, "{}:{}: '{}' must be a table ([{}]), it is {}", path,
                      node->source().line, section, section, detail::pac2002_kind_name(node->kind()));
    for (const io::CaseEntry& entry : table->entries()) {
      const std::string& key = entry.key;
      const io::CaseNode& value = entry.value;
      const Pac2002Field* field = detail::find_pac2002_field(section, key);
      CROSSWIND_REQUIRE(field != nullptr, "{}:{}: unknown key '{}' in section [{}] (not a PAC2002 coefficient this "
                        "model knows; check the spelling)", path, entry.key_source.line, key, section);
      const std::optional<double> number = detail::pac2002_number(value);
      CROSSWIND_REQUIRE(number.has_value() && std::isfinite(*number),
                        "{}:{}: key '{}' in section [{}] must be a finite number, it is {}", path,
                        value.source().line, key, section,
                        number ? fmt::format("{}", *number) : std::string(detail::pac2002_kind_name(value.kind())));
      p.*(field->member) = *number;
    }
  }
  for (const auto& f : pac2002_fields()) {
    if (f.need != Pac2002Need::required) continue;
    const io::CaseNode* node = doc.at_path(std::string(f.section) + "." + f.key);
    CROSSWIND_REQUIRE(node != nullptr, "{}: missing required key '{}' in section [{}]", path, f.key, f.section);
  }
  return p;
}

} // namespace crosswind::vehicle::tire
