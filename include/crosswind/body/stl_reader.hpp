#pragma once
/// \file stl_reader.hpp
/// \brief Reads an STL file (ASCII or binary) into triangles or a `TriangleSurface`.
///
/// The format is told from the contents, not the name. A binary STL is an 80-byte header,
/// a little-endian uint32 triangle count N and N records of 50 bytes (normal, three
/// corners as float32, a 2-byte attribute), so its size is exactly 84 + 50 N. Binary
/// files may begin with "solid" (many exporters write it into the header), so:
///  - a file of exactly 84 + 50 N bytes is binary;
///  - otherwise a file whose first word is "solid" and that has no NUL byte in its first
///    kilobyte is ASCII (`solid name`, then per facet `facet normal nx ny nz`,
///    `outer loop`, three `vertex x y z`, `endloop`, `endfacet`; `endsolid` closes a
///    solid, and several solids may follow each other);
///  - anything else is a binary file whose size does not match its count: truncated.
/// Facet normals are read but not used (the corner order and the enclosed volume orient
/// the surface, triangle_surface.hpp). Every error is a crosswind::Error that names the
/// file and the problem (with the line for ASCII). `parse_stl_triangles` reads the same
/// formats from memory (the file reader's parser; the fuzz target's entry point).

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/body/vec3.hpp>
#include <crosswind/core/error.hpp>

namespace crosswind::body {

namespace detail {

/// Whitespace-separated tokens of an ASCII STL with their line numbers.
class StlTokens {
public:
  StlTokens(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  /// The next token ("" at the end of the file).
  std::string next() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }
  void expect(const char* word) {
    const std::string t = next();
    CROSSWIND_REQUIRE(t == word, "'{}' line {}: malformed ASCII STL: expected '{}', found {}", path_, line_, word,
                      describe(t));
  }
  double number() {
    const std::string t = next();
    char* end = nullptr;
    const double v = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
    CROSSWIND_REQUIRE(!t.empty() && end == t.c_str() + t.size(),
                      "'{}' line {}: malformed ASCII STL: expected a number, found {}", path_, line_, describe(t));
    return v;
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  int line() const { return line_; }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  static std::string describe(const std::string& t) { return t.empty() ? "the end of the file" : "'" + t + "'"; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view text_;
  const std::string& path_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

inline std::vector<Triangle> parse_ascii_stl(std::string_view text, const std::string& path) {
  StlTokens in(text, path);
  std::vector<Triangle> triangles;
  while (!in.at_end()) {
    in.expect("solid");
    in.skip_line();  // the solid's name, if any
    for (;;) {
      const int line = in.line();
      const std::string word = in.next();
      if (word == "endsolid") {
        in.skip_line();
        break;
      }
      CROSSWIND_REQUIRE(word == "facet", "'{}' line {}: malformed ASCII STL: expected 'facet' or 'endsolid', found {}",
                        path, line, word.empty() ? std::string("the end of the file") : "'" + word + "'");
      in.expect("normal");
      for (int k = 0; k < 3; ++k) in.number();
      in.expect("outer");
      in.expect("loop");
      Vec3 corner[3];
      for (auto& c : corner) {
        in.expect("vertex");
        c.x = in.number();
        c.y = in.number();
        c.z = in.number();
      }
      in.expect("endloop");
      in.expect("endfacet");
      triangles.push_back({corner[0], corner[1], corner[2]});
    }
  }
  return triangles;
}

inline std::uint32_t read_le_u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline double read_le_f32(const unsigned char* p) {
  const std::uint32_t bits = read_le_u32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return static_cast<double>(f);
}

inline std::vector<Triangle> parse_binary_stl(std::string_view bytes, const std::string& path) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint64_t count = read_le_u32(data + 80);
  CROSSWIND_REQUIRE(count > 0, "'{}': the binary STL holds no triangles", path);
  std::vector<Triangle> triangles(count);
  for (std::uint64_t t = 0; t < count; ++t) {
    const unsigned char* r = data + 84 + 50 * t + 12;  // after the normal
    Vec3 c[3];
    for (int k = 0; k < 3; ++k) c[k] = {read_le_f32(r + 12 * k), read_le_f32(r + 12 * k + 4), read_le_f32(r + 12 * k + 8)};
    triangles[t] = {c[0], c[1], c[2]};
  }
  return triangles;
}

/// True when the text's first word is `solid`.
inline bool starts_with_solid(std::string_view text) {
  std::size_t p = 0;
  while (p < text.size() && (text[p] == ' ' || text[p] == '\t' || text[p] == '\r' || text[p] == '\n')) ++p;
  return text.compare(p, 5, "solid") == 0;
}

} // namespace detail

/// \brief The triangles of an STL held in memory: `bytes` is the whole file, `name` names
/// it in messages. The same checks and messages as `read_stl_triangles`.
inline std::vector<Triangle> parse_stl_triangles(std::string_view bytes, const std::string& name) {
  CROSSWIND_REQUIRE(!bytes.empty(), "'{}': the STL file is empty", name);
  const std::uint64_t size = bytes.size();
  const std::uint64_t count =
      size >= 84 ? detail::read_le_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80) : 0;
  if (size >= 84 && size == 84 + 50 * count) return detail::parse_binary_stl(bytes, name);
  const bool text = detail::starts_with_solid(bytes) && bytes.find('\0') >= std::min<std::size_t>(bytes.size(), 1024);
  if (text) return detail::parse_ascii_stl(bytes, name);
  CROSSWIND_REQUIRE(size >= 84,
                    "'{}': not an STL file: {} bytes, neither ASCII (no leading 'solid') nor binary (shorter than "
                    "the 84-byte header)",
                    name, size);
  throw Error(fmt::format("'{}': truncated or corrupt binary STL: the header announces {} triangles, which take "
                          "84 + 50·{} = {} bytes, but the file has {} bytes",
                          name, count, count, 84 + 50 * count, size));
}

/// \brief The triangles of the STL file `path` (ASCII or binary, told from the contents).
/// Checks the file and its syntax only; the surface checks are `TriangleSurface`'s.
inline std::vector<Triangle> read_stl_triangles(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  CROSSWIND_REQUIRE(in.is_open(), "cannot read STL file '{}': it does not exist or is not readable", path);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CROSSWIND_REQUIRE(!in.bad(), "cannot read STL file '{}': reading failed", path);
  return parse_stl_triangles(bytes, path);
}

/// \brief Reads the STL file `path` into a checked, outward-oriented `TriangleSurface`.
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
TriangleSurface<MemorySpace> read_stl(const std::string& path) {
  return TriangleSurface<MemorySpace>(read_stl_triangles(path), path);
}

} // namespace crosswind::body
