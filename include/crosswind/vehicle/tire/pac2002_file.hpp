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
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <toml++/toml.h>

#include <crosswind/core/error.hpp>
#include <crosswind/vehicle/tire/pac2002_params.hpp>

namespace crosswind::vehicle::tire {

namespace detail {

inline const char* toml_type_name(toml::node_type t) {
  switch (t) {
  case toml::node_type::string: return "a string";
  case toml::node_type::boolean: return "a boolean";
  case toml::node_type::array: return "an array";
  case toml::node_type::table: return "a table";
  case toml::node_type::date: return "a date";
  case toml::node_type::time: return "a time";
  case toml::node_type::date_time: return "a date-time";
  default: return "not a number";
  }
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
  {
    // toml++ reports an unreadable file as a parse error at line 0; say it plainly instead.
    std::ifstream probe(path);
    CROSSWIND_REQUIRE(probe.good(), "cannot open PAC2002 tire file '{}'", path);
  }
  toml::table doc;
#if TOML_EXCEPTIONS
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}:{}: not valid TOML: {}", path, e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
#else
  toml::parse_result parsed = toml::parse_file(path);
  if (!parsed) {
    const auto& e = parsed.error();
    throw Error(fmt::format("{}:{}:{}: not valid TOML: {}", path, e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
  doc = std::move(parsed).table();
#endif

  static constexpr const char* sections[] = {"model", "dimension", "vertical", "lateral", "aligning", "scaling"};
  Pac2002Params p;
  for (const char* section : sections) {
    const toml::node* node = doc.get(section);
    if (node == nullptr) continue;
    const toml::table* table = node->as_table();
    CROSSWIND_REQUIRE(table != nullptr, "{}:{}: '{}' must be a table ([{}]), it is {}", path,
                      node->source().begin.line, section, section, detail::toml_type_name(node->type()));
    for (const auto& [key, value] : *table) {
      const Pac2002Field* field = detail::find_pac2002_field(section, key.str());
      CROSSWIND_REQUIRE(field != nullptr, "{}:{}: unknown key '{}' in section [{}] (not a PAC2002 coefficient this "
                        "model knows; check the spelling)", path, key.source().begin.line, key.str(), section);
      const std::optional<double> number = value.is_number() ? value.value<double>() : std::nullopt;
      CROSSWIND_REQUIRE(number.has_value() && std::isfinite(*number),
                        "{}:{}: key '{}' in section [{}] must be a finite number, it is {}", path,
                        value.source().begin.line, key.str(), section,
                        number ? fmt::format("{}", *number) : std::string(detail::toml_type_name(value.type())));
      p.*(field->member) = *number;
    }
  }
  for (const auto& f : pac2002_fields()) {
    if (f.need != Pac2002Need::required) continue;
    const toml::node* node = doc.at_path(std::string(f.section) + "." + f.key).node();
    CROSSWIND_REQUIRE(node != nullptr, "{}: missing required key '{}' in section [{}]", path, f.key, f.section);
  }
  return p;
}

} // namespace crosswind::vehicle::tire
