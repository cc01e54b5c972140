#pragma once
// Shared by the body tests: triangulated cube and icosphere, STL files written from them
// (ASCII and binary; saved with test_support.hpp's TempFile).

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <crosswind/body/triangle_surface.hpp>

#include "test_support.hpp"

namespace crosswind::test {

using body::Triangle;
using body::Vec3;

/// The 12 triangles of the box centre ± half, anticlockwise seen from outside.
inline std::vector<Triangle> cube_triangles(const Vec3& centre, double half) {
  auto corner = [&](int i) {
    return Vec3{centre.x + ((i & 1) ? half : -half), centre.y + ((i & 2) ? half : -half),
                centre.z + ((i & 4) ? half : -half)};
  };
  // Quads (outward, anticlockwise) as corner indices (bit 0 x, bit 1 y, bit 2 z).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Triangle> t;
  for (const auto& q : quads) {
    t.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    t.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return t;
}

/// A sphere of radius r about `centre`: an icosahedron whose triangles are split into four
/// `levels` times, every vertex projected onto the sphere (20·4^levels triangles, outward).
inline std::vector<Triangle> icosphere_triangles(const Vec3& centre, double r, int levels) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                         {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& x : v) x = body::normalized(x);
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  std::vector<Triangle> tris;
  for (const auto& t : f) tris.push_back({v[t[0]], v[t[1]], v[t[2]]});
  for (int l = 0; l < levels; ++l) {
    std::vector<Triangle> finer;
    finer.reserve(4 * tris.size());
    auto mid = [](const Vec3& a, const Vec3& b) { return body::normalized(0.5 * (a + b)); };
    for (const auto& t : tris) {
      const Vec3 ab = mid(t.a, t.b), bc = mid(t.b, t.c), ca = mid(t.c, t.a);
      finer.push_back({t.a, ab, ca});
      finer.push_back({ab, t.b, bc});
      finer.push_back({ca, bc, t.c});
      finer.push_back({ab, bc, ca});
    }
    tris = std::move(finer);
  }
  for (auto& t : tris) t = {centre + r * t.a, centre + r * t.b, centre + r * t.c};
  return tris;
}

/// The smallest distance from `centre` to the plane of a triangle (inscribed-sphere radius).
inline double inscribed_radius(const std::vector<Triangle>& tris, const Vec3& centre) {
  double r = 1e300;
  for (const auto& t : tris) {
    const Vec3 n = body::normalized(body::cross(t.b - t.a, t.c - t.a));
    r = std::min(r, std::abs(body::dot(t.a - centre, n)));
  }
  return r;
}

inline std::string ascii_stl(const std::vector<Triangle>& tris, const std::string& name = "test") {
  std::string s = "solid " + name + "\n";
  for (const auto& t : tris) {
    const Vec3 n = body::normalized(body::cross(t.b - t.a, t.c - t.a));
    s += fmt::format("  facet normal {:.17g} {:.17g} {:.17g}\n    outer loop\n", n.x, n.y, n.z);
    for (const Vec3& c : {t.a, t.b, t.c}) s += fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", c.x, c.y, c.z);
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid " + name + "\n";
}

/// A binary STL (float32 corners) with the given 80-byte header text.
inline std::string binary_stl(const std::vector<Triangle>& tris, const std::string& header = "binary test") {
  std::string s(84 + 50 * tris.size(), '\0');
  std::memcpy(&s[0], header.data(), std::min<std::size_t>(header.size(), 80));
  const auto put_u32 = [&](std::size_t at, std::uint32_t v) {
    for (int b = 0; b < 4; ++b) s[at + b] = static_cast<char>((v >> (8 * b)) & 0xffu);
  };
  const auto put_f32 = [&](std::size_t at, double v) {
    const float f = static_cast<float>(v);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put_u32(at, bits);
  };
  put_u32(80, static_cast<std::uint32_t>(tris.size()));
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const std::size_t at = 84 + 50 * t + 12;
    const Vec3 c[3] = {tris[t].a, tris[t].b, tris[t].c};
    for (int k = 0; k < 3; ++k) {
      put_f32(at + 12 * k, c[k].x);
      put_f32(at + 12 * k + 4, c[k].y);
      put_f32(at + 12 * k + 8, c[k].z);
    }
  }
  return s;
}

} // namespace crosswind::test
