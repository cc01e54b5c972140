#pragma once
/// \file case_config.hpp
/// \brief Case files: TOML layered over an embedded default that is also the schema.
///
/// A case starts from a default TOML text that names every key with its default value.
/// Layers (a preset, the user's file, `--set key=value` overrides) may only change keys
/// the default has, with a value of the same kind, so a misspelt key or a string where a
/// number belongs ends the run with a message naming the key and where it came from.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <crosswind/core/error.hpp>
#include <crosswind/io/case_node.hpp>

namespace crosswind::io {

/// The optimal-string-alignment (Damerau–Levenshtein) distance of two names: insertions,
/// deletions, substitutions and swaps of two neighbouring characters each count one.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  return at(n, m);
}

/// The candidate closest to `name` by edit distance, when it is close enough to be a likely
/// misspelling (distance <= max(2, length / 3)); else the shortest candidate that `name`
/// (3 characters or more) begins ("beta" for "beta_deg"); "" otherwise. Ties: the first.
inline std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t dist = edit_distance(name, c);
    if (dist < best_d) best_d = dist, best = c;
  }
  if (best.empty() && name.size() >= 3)
    for (const std::string& c : candidates)
      if (c.size() > name.size() && c.compare(0, name.size(), name) == 0 && (best.empty() || c.size() < best.size()))
        best = c;
  return best;
}

/// " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
inline std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string best = closest_name(name, candidates);
  return best.empty() ? std::string{} : fmt::format(" (did you mean '{}'?)", best);
}

class CaseConfig {
public:
  /// \param default_toml the embedded default (every key of the schema)
  /// \param origin       a name for it in messages
  explicit CaseConfig(std::string_view default_toml, std::string origin = "embedded default") {
    table_ = parse_text(default_toml, origin);
    sources_.push_back(std::move(origin));
  }

  /// Lays a TOML file over the current values. Relative paths in it stay as written; use
  /// `base_dir()` to resolve them against the file's folder.
  /// A missing, unreadable, empty (or comments-only) or non-TOML file is an error naming
  /// the file: an empty case file is more likely a mistake than a wish for the defaults,
  /// which running without a case file gives.
  void merge_file(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status))
      throw Error(fmt::format("cannot read the case file '{}': it does not exist", path));
    if (std::filesystem::is_directory(status))
      throw Error(fmt::format("cannot read the case file '{}': it is a folder, not a file", path));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read the case file '{}': it is not readable", path));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
      throw Error(fmt::format("{}: the case file is empty; give at least one key (or no case file for the defaults)",
                              path));
    CaseNode layer;
    try {
      layer = parse_toml(text, path);
    } catch (const TomlParseError& e) {
      throw Error(fmt::format("{}:{}:{}: not a valid TOML case file: {}", path, e.line(), e.column(),
                              e.description()));
    }
    if (layer.empty())
      throw Error(fmt::format("{}: the case file sets no key (only comments); give at least one key (or no case "
                              "file for the defaults)", path));
    merge(table_, layer, "", path);
    sources_.push_back(path);
    const auto slash = path.find_last_of('/');
    base_dir_ = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  }

  /// Lays a TOML text (a preset) over the current values.
  void merge_text(std::string_view text, const std::string& origin) {
    const CaseNode layer = parse_text(text, origin);
    merge(table_, layer, "", origin);
    sources_.push_back(origin);
  }

  /// Applies one `key=value` override (value in TOML syntax; a bare word is a string).
  void set(const std::string& assignment) {
    const auto eq = assignment.find('=');
    CROSSWIND_REQUIRE(eq != std::string::npos && eq > 0, "--set expects key=value, got '{}'", assignment);
    const std::string key = trim(assignment.substr(0, eq));
    const std::string value = trim(assignment.substr(eq + 1));
    CaseNode parsed;
    try {
      parsed = parse_toml("v = " + value, "");
    } catch (const TomlParseError&) {
      parsed = CaseNode::make_table();
      parsed.insert("v", CaseNode::make_string(value));
    }
    // Build a one-key layer shaped like the schema, then merge it as any other layer.
    CaseNode layer;
    CaseNode* cursor = &layer;
    std::size_t start = 0;
    for (;;) {
      const auto dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      CROSSWIND_REQUIRE(!part.empty(), "--set: malformed key '{}'", key);
      if (dot == std::string::npos) {
        cursor->insert(part, *parsed.get("v"));
        break;
      }
      cursor = cursor->insert(part, CaseNode::make_table()).first;
      if (!cursor->is_table()) cursor = nullptr;
      CROSSWIND_REQUIRE(cursor != nullptr, "--set: malformed key '{}'", key);
      start = dot + 1;
    }
    merge(table_, layer, "", "--set " + assignment);
  }

  double number(const std::string& key) const {
    const CaseNode& n = node(key);
    if (n.is_number()) return node_number(n);
    throw Error(fmt::format("case key '{}' must be a number, it is {}", key, kind(n)));
  }
  int integer(const std::string& key) const {
    const CaseNode& n = node(key);
    if (const std::optional<int> i = node_int(n)) return *i;
    if (n.is_integer())
      throw Error(fmt::format("case key '{}' must be an integer from {} to {}, it is {}", key,
                              std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), kind(n)));
    throw Error(fmt::format("case key '{}' must be an integer, it is {}", key, kind(n)));
  }
  bool boolean(const std::string& key) const {
    const CaseNode& n = node(key);
    if (n.is_boolean()) return n.boolean_value();
    throw Error(fmt::format("case key '{}' must be true or false, it is {}", key, kind(n)));
  }
  std::string string(const std::string& key) const {
    const CaseNode& n = node(key);
    if (n.is_string()) return n.string_value();
    throw Error(fmt::format("case key '{}' must be a string, it is {}", key, kind(n)));
  }
  std::vector<double> numbers(const std::string& key) const {
    const CaseNode& n = node(key);
    const std::vector<CaseNode>* a = n.as_array();
    CROSSWIND_REQUIRE(a != nullptr, "case key '{}' must be an array of numbers, it is {}", key, kind(n));
    std::vector<double> out;
    for (const auto& e : *a) {
      CROSSWIND_REQUIRE(e.is_number(), "case key '{}' must hold numbers only", key);
      out.push_back(node_number(e));
    }
    return out;
  }

  /// A string key naming a file, resolved against the folder of the last merged file
  /// when relative (empty stays empty).
  std::string path(const std::string& key) const {
    const std::string p = string(key);
    if (p.empty() || p.front() == '/') return p;
    return base_dir_ + "/" + p;
  }

  /// The whole configuration as TOML (written next to the outputs for reproducibility),
  /// numbers in their shortest exact form.
  std::string dump() const {
    std::string out;
    dump_table(table_, "", out);
    return out;
  }
  /// The resolved configuration: the default with every layer merged in.
  const CaseNode& root() const { return table_; }
  const std::vector<std::string>& sources() const { return sources_; }
  const std::string& base_dir() const { return base_dir_; }
  /// Resolves relative paths against `dir` from now on (a restart reads the case from its
  /// output folder but must find the files where the first run found them).
  void set_base_dir(std::string dir) { base_dir_ = std::move(dir); }

private:
  static CaseNode parse_text(std::string_view text, const std::string& origin) {
    try {
      return parse_toml(text, origin);
    } catch (const TomlParseError& e) {
      throw Error(fmt::format("{}:{}:{}: {}", origin, e.line(), e.column(), e.description()));
    }
  }

  static std::string value_text(const CaseNode& n) {
    if (n.is_floating()) {
      std::string t = fmt::format("{}", n.floating_value());
      if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
      return t;
    }
    if (n.is_integer()) return fmt::format("{}", n.integer_value());
    if (n.is_boolean()) return n.boolean_value() ? "true" : "false";
    if (n.is_string()) return toml_string_text(n.string_value());
    if (const std::vector<CaseNode>* a = n.as_array()) {
      std::string t = "[";
      for (std::size_t i = 0; i < a->size(); ++i) t += (i ? ", " : "") + value_text((*a)[i]);
      return t + "]";
    }
    if (n.is_table()) {  // an entry of an array of tables ([[body]]), inline
      std::string text = "{";
      bool first = true;
      for (const CaseEntry& e : n.entries()) {
        text += fmt::format("{}{} = {}", first ? " " : ", ", e.key, value_text(e.value));
        first = false;
      }
      return text + " }";
    }
    return "\"\""; // dates and times: not used in case files
  }

  static void dump_table(const CaseNode& t, const std::string& name, std::string& out) {
    if (!name.empty()) out += fmt::format("\n[{}]\n", name);
    for (const CaseEntry& e : t.entries())
      if (!e.value.is_table()) out += fmt::format("{} = {}\n", e.key, value_text(e.value));
    for (const CaseEntry& e : t.entries())
      if (e.value.is_table()) dump_table(e.value, name.empty() ? e.key : name + "." + e.key, out);
  }

  static std::string kind(const CaseNode& n) { return node_kind(n); }

  static bool same_kind(const CaseNode& a, const CaseNode& b) {
    if (a.is_number() && b.is_number()) return true;
    return a.kind() == b.kind();
  }

  /// Every key (leaves, dotted) and every table (dotted) of the schema.
  static void schema_names(const CaseNode& t, const std::string& prefix, std::vector<std::string>& keys,
                           std::vector<std::string>& tables) {
    for (const CaseEntry& e : t.entries()) {
      const std::string name = prefix.empty() ? e.key : prefix + "." + e.key;
      if (e.value.is_table()) {
        tables.push_back(name);
        schema_names(e.value, name, keys, tables);
      } else {
        keys.push_back(name);
      }
    }
  }

  /// The suggestion for an unknown key or section `key` (dotted) met in the table `into`:
  /// the closest name of the same table, else the closest dotted name of the whole schema,
  /// else a key of that leaf name in another table.
  std::string suggestion(const CaseNode& into, const std::string& prefix, const std::string& leaf,
                         bool is_table) const {
    std::vector<std::string> siblings;
    for (const CaseEntry& e : into.entries())
      if (e.value.is_table() == is_table) siblings.push_back(e.key);
    const std::string near = closest_name(leaf, siblings);
    if (!near.empty()) return prefix.empty() ? near : prefix + "." + near;
    std::vector<std::string> keys, tables;
    schema_names(table_, "", keys, tables);
    const std::string full = prefix.empty() ? leaf : prefix + "." + leaf;
    const std::string far = closest_name(full, is_table ? tables : keys);
    if (!far.empty()) return far;
    for (const std::string& k : is_table ? tables : keys) {
      const auto dot = k.find_last_of('.');
      if (k.substr(dot == std::string::npos ? 0 : dot + 1) == leaf) return k;
    }
    return {};
  }

  void merge(CaseNode& into, const CaseNode& layer, const std::string& prefix, const std::string& origin) {
    for (const CaseEntry& entry : layer.entries()) {
      const std::string& k = entry.key;
      const CaseNode& v = entry.value;
      const std::string key = prefix.empty() ? k : prefix + "." + k;
      CaseNode* existing = into.get(k);
      if (existing == nullptr) {
        const std::string near = suggestion(into, prefix, k, v.is_table());
        if (v.is_table())
          throw Error(fmt::format("{}: unknown case section '[{}]'{}", origin, key,
                                  near.empty() ? std::string{} : fmt::format(" (did you mean '[{}]'?)", near)));
        throw Error(fmt::format("{}: unknown case key '{}'{}", origin, key,
                                near.empty() ? std::string{} : fmt::format(" (did you mean '{}'?)", near)));
      }
      if (existing->is_table()) {
        if (!v.is_table())
          throw Error(fmt::format("{}: case key '{}' is a table ([{}]), got {}", origin, key, key, kind(v)));
        merge(*existing, v, key, origin);
        continue;
      }
      if (!same_kind(*existing, v))
        throw Error(fmt::format("{}: case key '{}' must be like its default ({}), got {}", origin, key,
                                kind(*existing), kind(v)));
      // An integer default (a count) must stay an integer; a real one stays real.
      if (existing->is_integer() && v.is_floating())
        throw Error(fmt::format("{}: case key '{}' must be an integer, got {}", origin, key, kind(v)));
      if (existing->is_floating() && v.is_integer())
        *existing = CaseNode::make_floating(static_cast<double>(v.integer_value()), v.source());
      else
        *existing = v;
    }
  }

  const CaseNode& node(const std::string& key) const {
    const CaseNode* n = table_.at_path(key);
    CROSSWIND_REQUIRE(n != nullptr, "case key '{}' is not in the schema", key);
    return *n;
  }

  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
  }

  CaseNode table_;
  std::vector<std::string> sources_;
  std::string base_dir_ = ".";
};

} // namespace crosswind::io
