#pragma once
/// \file toml_parser.hpp
/// \brief The definitions of `parse_toml` and `toml_string_text` (declared in case_node.hpp):
/// toml++ turned into a CaseNode tree. The only header of crosswind that includes toml++.
///
/// Host compiler only: toml++ 3.3 cannot be compiled by nvcc (CUDA's `__noinline__` macro,
/// then a cudafe failure on one of its generic lambdas), and in a CUDA build nvcc compiles
/// every translation unit that uses Kokkos. So the functions here are not inline: compile
/// this header in exactly one translation unit of a program, one compiled by the host
/// compiler and without Kokkos. The CMake target `crosswind_toml_parser`
/// (crosswind::toml_parser, linked by crosswind::crosswind) is that translation unit;
/// everything else includes case_node.hpp and calls the functions through their declarations.

#if defined(__CUDACC__)
#error "crosswind/io/toml_parser.hpp is for the host compiler only (toml++ does not compile with nvcc); include crosswind/io/case_node.hpp instead"
#endif

#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include <crosswind/io/case_node.hpp>

namespace crosswind::io {

namespace detail {

inline SourcePosition toml_position(const toml::source_region& r) { return {r.begin.line, r.begin.column}; }

inline CaseNode from_toml(const toml::node& n) {
  const SourcePosition at = toml_position(n.source());
  switch (n.type()) {
  case toml::node_type::table: {
    CaseNode t = CaseNode::make_table(at);
    for (const auto& entry : *n.as_table())
      t.insert(std::string(entry.first.str()), from_toml(entry.second), toml_position(entry.first.source()));  // keys are unique
    return t;
  }
  case toml::node_type::array: {
    CaseNode a = CaseNode::make_array(at);
    for (const toml::node& e : *n.as_array()) a.push_back(from_toml(e));
    return a;
  }
  case toml::node_type::string: return CaseNode::make_string(n.as_string()->get(), at);
  case toml::node_type::integer: return CaseNode::make_integer(n.as_integer()->get(), at);
  case toml::node_type::floating_point: return CaseNode::make_floating(n.as_floating_point()->get(), at);
  case toml::node_type::boolean: return CaseNode::make_boolean(n.as_boolean()->get(), at);
  case toml::node_type::date: return CaseNode::make_date_time(CaseNodeKind::date, at);
  case toml::node_type::time: return CaseNode::make_date_time(CaseNodeKind::time, at);
  default: return CaseNode::make_date_time(CaseNodeKind::date_time, at);
  }
}

[[noreturn]] inline void throw_toml_parse_error(const std::string& origin, const toml::parse_error& e) {
  throw TomlParseError(origin, e.source().begin.line, e.source().begin.column, std::string(e.description()));
}

} // namespace detail

CaseNode parse_toml(std::string_view text, const std::string& origin) {
#if TOML_EXCEPTIONS
  toml::table doc;
  try {
    doc = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    detail::throw_toml_parse_error(origin, e);
  }
#else
  toml::parse_result parsed = toml::parse(text, origin);
  if (!parsed) detail::throw_toml_parse_error(origin, parsed.error());
  const toml::table doc = std::move(parsed).table();
#endif
  return detail::from_toml(doc);
}

std::string toml_string_text(std::string_view value) {
  std::ostringstream out;
  out << toml::value<std::string>(std::string(value));
  return out.str();
}

} // namespace crosswind::io
