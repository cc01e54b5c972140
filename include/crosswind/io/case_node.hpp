#pragma once
/// \file case_node.hpp
/// \brief A parsed TOML document as a plain value tree (`CaseNode`), free of the TOML
/// library (tomlplusplus) and of Kokkos.
///
/// Why: tomlplusplus cannot be compiled by nvcc, and in a CUDA build every translation unit that
/// uses Kokkos is. So the case readers (case_config.hpp, flow_case.hpp, pac2002_file.hpp)
/// work on this tree, and the one function that runs tomlplusplus, `parse_toml`, is only declared
/// here: io/toml_parser.hpp defines it, compiled once by the host compiler into the library
/// `crosswind_toml_parser` that `crosswind::crosswind` links.
///
/// A table lists its keys in tomlplusplus's order (byte-wise lexicographic), so that whatever
/// iterates a table (CaseConfig::dump, the [[body]] reader) sees the keys as it did when it
/// iterated tomlplusplus's tables.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>

namespace crosswind::io {

/// Where a node starts in its TOML text: line and column from 1, as tomlplusplus counts them
/// (0 for a node made in code).
struct SourcePosition {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

/// The kinds of TOML value. Dates and times (`date`, `time`, `date_time`) are kept by kind
/// only: case files do not use them, but a message must still say what was given.
enum class CaseNodeKind { table, array, string, integer, floating, boolean, date, time, date_time };

struct CaseEntry;

/// \brief One TOML value: a table, an array, a string, an integer (64-bit, as TOML's), a
/// floating-point number, a boolean, or a date/time (kind only).
class CaseNode {
public:
  using Kind = CaseNodeKind;

  /// An empty table.
  CaseNode() = default;

  static CaseNode make_table(SourcePosition at = {});
  static CaseNode make_array(SourcePosition at = {});
  static CaseNode make_string(std::string value, SourcePosition at = {});
  static CaseNode make_integer(std::int64_t value, SourcePosition at = {});
  static CaseNode make_floating(double value, SourcePosition at = {});
  static CaseNode make_boolean(bool value, SourcePosition at = {});
  /// A date, time or date-time (`kind` one of those), whose value is not kept.
  static CaseNode make_date_time(Kind kind, SourcePosition at = {});

  Kind kind() const { return kind_; }
  SourcePosition source() const { return source_; }

  bool is_table() const { return kind_ == Kind::table; }
  bool is_array() const { return kind_ == Kind::array; }
  bool is_string() const { return kind_ == Kind::string; }
  bool is_integer() const { return kind_ == Kind::integer; }
  bool is_floating() const { return kind_ == Kind::floating; }
  /// An integer or a floating-point number.
  bool is_number() const { return is_integer() || is_floating(); }
  bool is_boolean() const { return kind_ == Kind::boolean; }
  bool is_date_time() const { return kind_ == Kind::date || kind_ == Kind::time || kind_ == Kind::date_time; }

  /// The value of a string, integer, floating-point or boolean node (checked in debug builds).
  const std::string& string_value() const {
    CROSSWIND_ASSERT(is_string());
    return string_;
  }
  std::int64_t integer_value() const {
    CROSSWIND_ASSERT(is_integer());
    return integer_;
  }
  double floating_value() const {
    CROSSWIND_ASSERT(is_floating());
    return floating_;
  }
  bool boolean_value() const {
    CROSSWIND_ASSERT(is_boolean());
    return boolean_;
  }

  /// The elements of an array; nullptr for any other kind.
  const std::vector<CaseNode>* as_array() const { return is_array() ? &elements_ : nullptr; }
  std::vector<CaseNode>* as_array() { return is_array() ? &elements_ : nullptr; }
  /// Appends to an array.
  void push_back(CaseNode value) {
    CROSSWIND_ASSERT(is_array());
    elements_.push_back(std::move(value));
  }

  /// The entries of a table, in key order (empty for any other kind).
  const std::vector<CaseEntry>& entries() const { return entries_; }
  /// True for a table or an array without entries.
  bool empty() const;
  /// The value of `key` in a table; nullptr when absent or when this is not a table.
  const CaseNode* get(std::string_view key) const;
  CaseNode* get(std::string_view key);
  /// The entry of `key` in a table (for the key's position); nullptr when absent.
  const CaseEntry* get_entry(std::string_view key) const;
  /// Adds `key` to a table unless it is there; the node under `key` and whether it was added.
  std::pair<CaseNode*, bool> insert(std::string key, CaseNode value, SourcePosition key_at = {});

  /// The node at the dotted key `path` below this one ("les.cells_x": table keys separated by
  /// '.', as the schema names them); nullptr when any part is missing or not a table.
  const CaseNode* at_path(std::string_view path) const;

private:
  static CaseNode make(Kind kind, SourcePosition at);
  std::vector<CaseEntry>::const_iterator lower_bound(std::string_view key) const;

  Kind kind_ = Kind::table;
  SourcePosition source_;
  std::string string_;
  std::int64_t integer_ = 0;
  double floating_ = 0.0;
  bool boolean_ = false;
  std::vector<CaseNode> elements_;  ///< an array's elements
  std::vector<CaseEntry> entries_;  ///< a table's entries, sorted by key
};

/// One key of a table with its value.
struct CaseEntry {
  std::string key;
  SourcePosition key_source;  ///< where the key is written
  CaseNode value;
};

inline CaseNode CaseNode::make(Kind kind, SourcePosition at) {
  CaseNode n;
  n.kind_ = kind;
  n.source_ = at;
  return n;
}
inline CaseNode CaseNode::make_table(SourcePosition at) { return make(Kind::table, at); }
inline CaseNode CaseNode::make_array(SourcePosition at) { return make(Kind::array, at); }
inline CaseNode CaseNode::make_string(std::string value, SourcePosition at) {
  CaseNode n = make(Kind::string, at);
  n.string_ = std::move(value);
  return n;
}
inline CaseNode CaseNode::make_integer(std::int64_t value, SourcePosition at) {
  CaseNode n = make(Kind::integer, at);
  n.integer_ = value;
  return n;
}
inline CaseNode CaseNode::make_floating(double value, SourcePosition at) {
  CaseNode n = make(Kind::floating, at);
  n.floating_ = value;
  return n;
}
inline CaseNode CaseNode::make_boolean(bool value, SourcePosition at) {
  CaseNode n = make(Kind::boolean, at);
  n.boolean_ = value;
  return n;
}
inline CaseNode CaseNode::make_date_time(Kind kind, SourcePosition at) {
  CROSSWIND_ASSERT(kind == Kind::date || kind == Kind::time || kind == Kind::date_time);
  return make(kind, at);
}

inline bool CaseNode::empty() const { return is_table() ? entries_.empty() : is_array() ? elements_.empty() : false; }

inline std::vector<CaseEntry>::const_iterator CaseNode::lower_bound(std::string_view key) const {
  return std::lower_bound(entries_.begin(), entries_.end(), key,
                          [](const CaseEntry& e, std::string_view k) { return std::string_view(e.key) < k; });
}

inline const CaseEntry* CaseNode::get_entry(std::string_view key) const {
  if (!is_table()) return nullptr;
  const auto it = lower_bound(key);
  return it != entries_.end() && it->key == key ? &*it : nullptr;
}
inline const CaseNode* CaseNode::get(std::string_view key) const {
  const CaseEntry* e = get_entry(key);
  return e ? &e->value : nullptr;
}
inline CaseNode* CaseNode::get(std::string_view key) {
  return const_cast<CaseNode*>(static_cast<const CaseNode&>(*this).get(key));
}

inline std::pair<CaseNode*, bool> CaseNode::insert(std::string key, CaseNode value, SourcePosition key_at) {
  CROSSWIND_ASSERT(is_table());
  const auto at = entries_.begin() + (lower_bound(key) - entries_.cbegin());
  if (at != entries_.end() && at->key == key) return {&at->value, false};
  const auto added = entries_.insert(at, CaseEntry{std::move(key), key_at, std::move(value)});
  return {&added->value, true};
}
inline const CaseNode* CaseNode::at_path(std::string_view path) const {
  const CaseNode* current = this;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    current = current->get(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (current == nullptr || dot == std::string_view::npos) return current;
    start = dot + 1;
  }
}

/// The value of a number node (integer or floating point) as a double; an integer beyond
/// 2^53, which has no exact double, is rounded, as a case takes a decimal literal.
inline double node_number(const CaseNode& n) {
  if (n.is_integer()) return static_cast<double>(n.integer_value());
  return n.floating_value();
}

/// The value of an integer node that fits an int (the counts of a case); none otherwise, so
/// that 2^32 + 16 cells is an error and not 16 cells.
inline std::optional<int> node_int(const CaseNode& n) {
  if (!n.is_integer() || n.integer_value() < std::numeric_limits<int>::min() ||
      n.integer_value() > std::numeric_limits<int>::max())
    return std::nullopt;
  return static_cast<int>(n.integer_value());
}

/// What a TOML value is, for error messages ("a table", "the number 3", …).
inline std::string node_kind(const CaseNode& n) {
  switch (n.kind()) {
  case CaseNodeKind::table: return "a table";
  case CaseNodeKind::array: return "an array";
  case CaseNodeKind::string: return fmt::format("the string \"{}\"", n.string_value());
  case CaseNodeKind::integer: return fmt::format("the number {}", n.integer_value());
  case CaseNodeKind::floating: return fmt::format("the number {}", n.floating_value());
  case CaseNodeKind::boolean: return n.boolean_value() ? "true" : "false";
  default: return "a date/time";
  }
}

/// A TOML text that is not valid TOML: where tomlplusplus stopped (line and column from 1) and
/// its description. `what()` is "origin:line:column: description".
class TomlParseError : public Error {
public:
  TomlParseError(const std::string& origin, std::uint32_t line, std::uint32_t column, std::string description)
      : Error(fmt::format("{}:{}:{}: {}", origin, line, column, description)), line_(line), column_(column),
        description_(std::move(description)) {}
  std::uint32_t line() const { return line_; }
  std::uint32_t column() const { return column_; }
  const std::string& description() const { return description_; }

private:
  std::uint32_t line_;
  std::uint32_t column_;
  std::string description_;
};

/// \brief Parses a TOML document into its root table.
/// \param text   the document
/// \param origin its name (a path) for tomlplusplus's source records
/// \throws TomlParseError when `text` is not valid TOML.
/// Defined in io/toml_parser.hpp (not inline: compiled once, by the host compiler, into
/// crosswind_toml_parser).
CaseNode parse_toml(std::string_view text, const std::string& origin);

/// `value` as a TOML string, exactly as tomlplusplus prints a string value (quoted and escaped,
/// or as a literal or multi-line string where tomlplusplus chooses one). Defined in
/// io/toml_parser.hpp, as parse_toml.
std::string toml_string_text(std::string_view value);

} // namespace crosswind::io
