// The .vtp export of a triangle surface parses back to the same points, triangles and
// per-triangle values; the write is atomic and errors name the file.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <crosswind/body/vtp_writer.hpp>

#include "body_test_support.hpp"

namespace body = crosswind::body;
using crosswind::test::contains;

namespace {

// The numbers of the DataArray whose opening tag contains `tag_part`.
std::vector<double> data_array(const std::string& xml, const std::string& tag_part) {
  const auto tag = xml.find(tag_part);
  EXPECT_NE(tag, std::string::npos) << tag_part;
  if (tag == std::string::npos) return {};
  const auto begin = xml.find('>', tag) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

long attribute(const std::string& xml, const std::string& name) {
  const auto at = xml.find(name + "=\"");
  EXPECT_NE(at, std::string::npos) << name;
  return std::strtol(xml.c_str() + at + name.size() + 2, nullptr, 10);
}

TEST(Vtp, SurfaceParsesBack) {
  const auto tris = crosswind::test::icosphere_triangles({0.5, 0.0, -0.25}, 0.3, 1);
  const body::TriangleSurface<Kokkos::HostSpace> surface(tris, "icosphere");
  std::vector<double> index(surface.triangle_count());
  for (std::size_t t = 0; t < index.size(); ++t) index[t] = 0.5 * static_cast<double>(t);
  const std::string path = crosswind::test::write_scratch("", ".vtp");
  body::write_surface_vtp(path, surface, {{"half_index", index}});
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const std::string xml = crosswind::test::read_text(path);
  std::remove(path.c_str());
  EXPECT_TRUE(contains(xml, "<VTKFile type=\"PolyData\""));
  EXPECT_EQ(attribute(xml, "NumberOfPoints"), surface.vertex_count());
  EXPECT_EQ(attribute(xml, "NumberOfPolys"), surface.triangle_count());
  const auto points = data_array(xml, "NumberOfComponents=\"3\"");
  ASSERT_EQ(points.size(), 3u * surface.vertex_count());
  for (int v = 0; v < surface.vertex_count(); ++v) {
    EXPECT_EQ(points[3 * v], surface.vertices()[v].x);
    EXPECT_EQ(points[3 * v + 2], surface.vertices()[v].z);
  }
  const auto connectivity = data_array(xml, "Name=\"connectivity\"");
  ASSERT_EQ(connectivity.size(), 3u * surface.triangle_count());
  for (int t = 0; t < surface.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(connectivity[3 * t + k], surface.faces()[t][k]);
  const auto offsets = data_array(xml, "Name=\"offsets\"");
  ASSERT_EQ(offsets.size(), static_cast<std::size_t>(surface.triangle_count()));
  EXPECT_EQ(offsets.back(), 3.0 * surface.triangle_count());
  EXPECT_EQ(data_array(xml, "Name=\"half_index\""), index);
}

TEST(Vtp, ErrorsNameTheFile) {
  const body::TriangleSurface<Kokkos::HostSpace> surface(
      crosswind::test::cube_triangles({0.0, 0.0, 0.0}, 1.0), "cube");
  const auto m1 = crosswind::test::error_of([&] { body::write_surface_vtp("/nonexistent/dir/s.vtp", surface); });
  EXPECT_TRUE(contains(m1, "/nonexistent/dir/s.vtp")) << m1;
  const auto m2 = crosswind::test::error_of(
      [&] { body::write_surface_vtp("/tmp/never.vtp", surface, {{"cp", std::vector<double>(3, 0.0)}}); });
  EXPECT_TRUE(contains(m2, "has 3 values for 12 triangles")) << m2;
  const auto m3 = crosswind::test::error_of(
      [&] { body::write_surface_vtp("/tmp/never.vtp", surface, {{"bad name", std::vector<double>(12, 0.0)}}); });
  EXPECT_TRUE(contains(m3, "'bad name'")) << m3;
}

} // namespace
