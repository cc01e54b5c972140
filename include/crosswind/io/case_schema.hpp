#pragma once
/// \file case_schema.hpp
/// \brief Writing the embedded default of a case schema: one line per key, grouped into
/// TOML tables, each value with its comment (the text CaseConfig layers files over).
///
/// A case's field table (coupling/flow_case.hpp) gives each key's value text and comment;
/// `schema_toml` groups consecutive keys of one table under its `[header]`.

#include <string>
#include <vector>

#include <fmt/format.h>

namespace crosswind::io {

/// A real number as TOML writes it: the shortest text that reads back to the same double,
/// always with a decimal point or exponent, so that it reads back as a float (3.0, not 3).
inline std::string toml_real(double x) {
  std::string t = fmt::format("{}", x);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

/// One key of a schema: its dotted name, its default as TOML text, what it means.
struct SchemaLine {
  std::string key;      ///< e.g. "grid.x.cells"
  std::string value;    ///< TOML text, e.g. "32" or "\"uniform\""
  std::string comment;  ///< written after the value
};

/// \brief The default TOML text of a schema: `title` (a comment line), then every key in
/// order, a `[table]` header whenever the table changes.
inline std::string schema_toml(const std::string& title, const std::vector<SchemaLine>& lines) {
  std::string text = "# " + title + "\n";
  std::string table;
  for (const SchemaLine& line : lines) {
    const auto dot = line.key.find_last_of('.');
    const std::string t = dot == std::string::npos ? std::string{} : line.key.substr(0, dot);
    if (t != table) {
      table = t;
      text += fmt::format("\n[{}]\n", table);
    }
    text += fmt::format("{} = {}  # {}\n", line.key.substr(dot + 1), line.value, line.comment);
  }
  return text;
}

} // namespace crosswind::io
