#pragma once
/// \file vtp_writer.hpp
/// \brief Writes a `TriangleSurface` as a VTK XML PolyData file (.vtp) for ParaView, with
/// optional per-triangle arrays (the surface pressure coefficient, for instance).
///
/// Our own small writer (see io/vtk_rectilinear_writer.hpp for why not VTK). The format is
/// VTK's documented XML PolyData: one Piece with `NumberOfPoints` merged vertices
/// (Points, Float64) and `NumberOfPolys` triangles (Polys: `connectivity` and `offsets`,
/// Int64), CellData arrays in the order of `TriangleSurface::faces()`. The arrays are
/// written as ASCII (17 significant digits, exact for doubles): surfaces are small beside
/// flow fields, and the file stays readable by any XML tool (scripts/plot_truck_geometry.py
/// reads it with the Python standard library).
///
/// The write is atomic: the text goes to `PATH.tmp`, which is closed, checked and renamed
/// onto `PATH`; on failure the temporary file is removed, an older `PATH` is kept, and a
/// crosswind::Error names the file.

#include <array>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/io/atomic_file.hpp>

namespace crosswind::body {

/// A named per-triangle array of a .vtp file (one value per triangle, in `faces()` order).
struct VtpCellArray {
  std::string name;            ///< DataArray Name (letters, digits, `_ . : -`)
  std::vector<double> values;  ///< one per triangle
};

namespace detail {

/// The XML text of a .vtp file for `vertices`, `faces` and `arrays`.
inline std::string vtp_text(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& faces,
                            const std::vector<VtpCellArray>& arrays) {
  fmt::memory_buffer out;
  const auto it = std::back_inserter(out);
  fmt::format_to(it, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      vertices.size(), faces.size());
  fmt::format_to(it, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& v : vertices) fmt::format_to(it, "{:.17g} {:.17g} {:.17g}\n", v.x, v.y, v.z);
  fmt::format_to(it, "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& f : faces) fmt::format_to(it, "{} {} {}\n", f[0], f[1], f[2]);
  fmt::format_to(it, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t t = 0; t < faces.size(); ++t) fmt::format_to(it, "{}\n", 3 * (t + 1));
  fmt::format_to(it, "</DataArray>\n</Polys>\n");
  if (!arrays.empty()) {
    fmt::format_to(it, "<CellData>\n");
    for (const auto& a : arrays) {
      fmt::format_to(it, "<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", a.name);
      for (const double v : a.values) fmt::format_to(it, "{:.17g}\n", v);
      fmt::format_to(it, "</DataArray>\n");
    }
    fmt::format_to(it, "</CellData>\n");
  }
  fmt::format_to(it, "</Piece>\n</PolyData>\n</VTKFile>\n");
  return fmt::to_string(out);
}

} // namespace detail

/// \brief Writes `surface` (and per-triangle `arrays`) to the .vtp file `path`, atomically.
template <class MemorySpace>
void write_surface_vtp(const std::string& path, const TriangleSurface<MemorySpace>& surface,
                       const std::vector<VtpCellArray>& arrays = {}) {
  for (const auto& a : arrays) {
    bool name_ok = !a.name.empty();
    for (const char c : a.name)
      name_ok = name_ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                            c == '_' || c == '.' || c == ':' || c == '-');
    CROSSWIND_REQUIRE(name_ok, "cannot write '{}': the array name '{}' is empty or has characters other than "
                      "letters, digits and _ . : -", path, a.name);
    CROSSWIND_REQUIRE(a.values.size() == surface.faces().size(),
                      "cannot write '{}': the array '{}' has {} values for {} triangles", path, a.name,
                      a.values.size(), surface.faces().size());
  }
  const std::string text = detail::vtp_text(surface.vertices(), surface.faces(), arrays);
  io::write_text_atomically(path, text);
}

} // namespace crosswind::body
