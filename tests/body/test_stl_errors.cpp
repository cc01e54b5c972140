// Every malformed STL input ends with a crosswind::Error naming the file and the problem.
#include <string>

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <crosswind/body/stl_reader.hpp>

#include "body_test_support.hpp"

namespace body = crosswind::body;
using crosswind::test::contains;
using crosswind::test::error_of;
using crosswind::test::TempFile;

namespace {

std::string read_error(const std::string& bytes) {
  const TempFile file("stl", bytes);
  const std::string message = error_of([&] { body::read_stl<Kokkos::HostSpace>(file.path()); });
  EXPECT_TRUE(contains(message, file.path())) << message;
  return message;
}

const std::string cube = crosswind::test::ascii_stl(crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0));

TEST(StlErrors, MissingFile) {
  const std::string message = error_of([] { body::read_stl("/nonexistent/folder/truck.stl"); });
  EXPECT_TRUE(contains(message, "/nonexistent/folder/truck.stl")) << message;
  EXPECT_TRUE(contains(message, "does not exist or is not readable")) << message;
}

TEST(StlErrors, EmptyFile) { EXPECT_TRUE(contains(read_error(""), "the STL file is empty")); }

TEST(StlErrors, TruncatedBinary) {
  const std::string full = crosswind::test::binary_stl(crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0));
  const std::string message = read_error(full.substr(0, full.size() - 30));
  EXPECT_TRUE(contains(message, "truncated")) << message;
  EXPECT_TRUE(contains(message, "announces 12 triangles")) << message;
  EXPECT_TRUE(contains(message, "684 bytes, but the file has 654 bytes")) << message;
  // Truncated, though its header begins with "solid".
  const std::string solid = crosswind::test::binary_stl(crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0),
                                                        "solid but binary");
  EXPECT_TRUE(contains(read_error(solid.substr(0, 400)), "truncated"));
  EXPECT_TRUE(contains(read_error("xyz"), "not an STL file"));
}

TEST(StlErrors, BadAsciiToken) {
  std::string bad = cube;
  bad.replace(bad.find("vertex", 200), 6, "vertx");
  const std::string message = read_error(bad);
  EXPECT_TRUE(contains(message, "malformed ASCII STL: expected 'vertex', found 'vertx'")) << message;
  EXPECT_TRUE(contains(message, " line ")) << message;
  std::string number = cube;
  number.replace(number.find("vertex") + 7, 1, "1.0.3");
  EXPECT_TRUE(contains(read_error(number), "expected a number, found '1.0.3"));
  EXPECT_TRUE(contains(read_error(cube.substr(0, cube.find("endloop"))), "found the end of the file"));
}

TEST(StlErrors, NanVertex) {
  std::string bad = cube;
  const auto at = bad.find("vertex") + 7;
  bad.replace(at, bad.find(' ', at) - at, "nan");
  const std::string message = read_error(bad);
  EXPECT_TRUE(contains(message, "triangle 1 has a non-finite coordinate (nan)")) << message;
}

TEST(StlErrors, DegenerateTriangle) {
  auto tris = crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0);
  tris[3].c = tris[3].a + 0.5 * (tris[3].b - tris[3].a);  // on the line a–b
  const std::string message = read_error(crosswind::test::binary_stl(tris));
  EXPECT_TRUE(contains(message, "triangle 4 is degenerate (zero area)")) << message;
}

TEST(StlErrors, OpenSurface) {
  auto tris = crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0);
  tris.pop_back();
  const std::string message = read_error(crosswind::test::ascii_stl(tris));
  EXPECT_TRUE(contains(message, "the surface is not closed")) << message;
  EXPECT_TRUE(contains(message, "belongs to 1 triangle(s)")) << message;
  EXPECT_TRUE(contains(message, "3 such edge(s)")) << message;
}

TEST(StlErrors, InconsistentOrientation) {
  auto tris = crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0);
  std::swap(tris[5].b, tris[5].c);
  EXPECT_TRUE(contains(read_error(crosswind::test::ascii_stl(tris)), "not consistently oriented"));
}

TEST(StlErrors, NoTriangles) {
  EXPECT_TRUE(contains(read_error("solid empty\nendsolid empty\n"), "the surface has no triangles"));
}

// The in-memory parser (the fuzz target's entry point) reads what the file reader reads and
// names its source as given.
TEST(StlErrors, FromMemory) {
  const auto cube_tris = crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0);
  EXPECT_EQ(body::parse_stl_triangles(cube, "cube.stl").size(), 12u);
  EXPECT_EQ(body::parse_stl_triangles(crosswind::test::binary_stl(cube_tris), "cube.stl").size(), 12u);
  const std::string message = error_of([] { body::parse_stl_triangles("xyz", "bytes in memory"); });
  EXPECT_TRUE(contains(message, "'bytes in memory': not an STL file: 3 bytes")) << message;
  EXPECT_TRUE(contains(error_of([] { body::parse_stl_triangles("", "nothing"); }), "'nothing': the STL file is empty"));
}

} // namespace
