#pragma once
/// \file vtk_rectilinear_writer.hpp
/// \brief Snapshots of the flow as VTK XML RectilinearGrid files (.vtr) for ParaView and
/// VisIt: the staggered velocity interpolated to the cell centres, p, ν_t and any other
/// cell field.
///
/// Our own writer, about two hundred lines, rather than a library: Debian's VTK
/// (`libvtk9-dev`) is a very large dependency, with Qt, MPI and dozens of libraries among
/// its own, for writing one small XML format, and a header-only library should not
/// impose it on every user. The format is VTK's documented XML file format
/// ("VTK File Formats", RectilinearGrid, appended raw data).
///
/// What is written. The rectilinear coordinates are the centres of the interior cells
/// (x_c,i = (x_i + x_{i+1}) / 2 for i = 0 … n−1 along each axis) and every field is
/// PointData at those points. Cell-centred values then sit exactly where they were
/// computed, the velocity needs only the one interpolation the solver also uses (the mean
/// of the two faces of a cell), and ParaView shows smooth fields and runs stream tracers,
/// contours and slices on them directly. The price: the plotted box ends at the outermost
/// cell centres, half a cell inside the walls. (Node coordinates with CellData would show
/// the whole box, but as piecewise-constant cells until a CellDatatoPointData filter is
/// applied.)
///
/// File layout: an XML header (`byte_order` from the writing machine, checked at run time;
/// `header_type="UInt64"`), every DataArray `format="appended"`, then one
/// `<AppendedData encoding="raw">` block: `_`, and for each array in turn a UInt64 byte
/// count followed by the raw values (x fastest, then y, then z; vector components
/// interleaved). The `offset` of a DataArray counts bytes from just after the `_`. Field
/// values are Float64 or Float32 (`VtkPrecision`); coordinates are always Float64, so a
/// stretched grid is written exactly.
///
/// Files are written atomically: to `PATH.tmp`, flushed and checked, then renamed onto
/// `PATH`. On any failure the temporary file is removed, a previous file at `PATH` is left
/// as it was, and a `crosswind::Error` names the file.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/io/atomic_file.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace crosswind::io {

/// Precision of the field values in a .vtr file (coordinates are always Float64).
enum class VtkPrecision {
  float64,  ///< exact copies of the solver's doubles
  float32,  ///< half the size; about 7 significant digits
};

/// \brief One named array of point data, produced on the host when the file is written.
///
/// `values()` is called once, while writing, and returns `components` values per point,
/// components fastest, then x, y, z (so a large snapshot holds one array at a time).
struct VtkPointArray {
  std::string name;                             ///< DataArray Name (letters, digits, `_ . : -`)
  int components = 1;                           ///< 1 (scalar) … 9 (tensor)
  std::function<std::vector<double>()> values;  ///< components × points values
};

/// A named cell-centred field of the solver to be written with a snapshot.
template <class MemorySpace>
struct VtkCellField {
  std::string name;                         ///< DataArray Name
  grid::Field<double, MemorySpace> field;   ///< at Cell, ghosts included (interior written)
};

namespace detail {

/// True on a little-endian host (the raw bytes are written in the host's order and the
/// header says which).
inline bool host_is_little_endian() {
  const std::uint32_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// `text` with the five XML special characters escaped, for attribute values.
inline std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

inline bool valid_array_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '.' || c == ':' || c == '-';
    if (!ok) return false;
  }
  return true;
}

/// One appended block: the UInt64 byte count, then the values as Float64 or Float32.
inline void write_block(std::ostream& out, const std::vector<double>& values, VtkPrecision precision) {
  const std::uint64_t bytes = values.size() * (precision == VtkPrecision::float64 ? 8u : 4u);
  out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  if (precision == VtkPrecision::float64) {
    out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(bytes));
    return;
  }
  std::vector<float> chunk;
  constexpr std::size_t chunk_size = 4096;
  for (std::size_t first = 0; first < values.size(); first += chunk_size) {
    const std::size_t count = std::min(chunk_size, values.size() - first);
    chunk.assign(values.begin() + static_cast<std::ptrdiff_t>(first),
                 values.begin() + static_cast<std::ptrdiff_t>(first + count));
    out.write(reinterpret_cast<const char*>(chunk.data()), static_cast<std::streamsize>(count * sizeof(float)));
  }
}

} // namespace detail

/// \brief Writes a .vtr file of point data on the rectilinear coordinates `coordinates`.
///
/// \param path         the file (written atomically, see the file comment)
/// \param coordinates  x, y, z point coordinates, each strictly increasing and non-empty [m]
/// \param arrays       point arrays; names unique and made of letters, digits, `_ . : -`
/// \param precision    of the array values
/// Blocks until the file is written; throws crosswind::Error naming the file or the array.
inline void write_vtr(const std::string& path, const std::array<std::vector<double>, 3>& coordinates,
                      const std::vector<VtkPointArray>& arrays, VtkPrecision precision = VtkPrecision::float64) {
  static const char* axis_names[3] = {"x", "y", "z"};
  std::uint64_t points = 1;
  for (int d = 0; d < 3; ++d) {
    const auto& c = coordinates[static_cast<std::size_t>(d)];
    CROSSWIND_REQUIRE(!c.empty(), "{}: no {} coordinates", path, axis_names[d]);
    for (std::size_t i = 1; i < c.size(); ++i)
      CROSSWIND_REQUIRE(c[i] > c[i - 1], "{}: {} coordinate {} ({}) does not exceed the one before ({})", path,
                        axis_names[d], i, c[i], c[i - 1]);
    points *= c.size();
  }
  for (std::size_t a = 0; a < arrays.size(); ++a) {
    const VtkPointArray& array = arrays[a];
    CROSSWIND_REQUIRE(detail::valid_array_name(array.name),
                      "{}: array name '{}' is empty or has characters other than letters, digits and _ . : -", path,
                      array.name);
    CROSSWIND_REQUIRE(array.components >= 1 && array.components <= 9, "{}: array '{}' has {} components (1 to 9)", path,
                      array.name, array.components);
    CROSSWIND_REQUIRE(static_cast<bool>(array.values), "{}: array '{}' has no values", path, array.name);
    for (std::size_t b = 0; b < a; ++b)
      CROSSWIND_REQUIRE(arrays[b].name != array.name, "{}: two arrays are named '{}'", path, array.name);
  }

  const char* value_type = precision == VtkPrecision::float64 ? "Float64" : "Float32";
  const std::uint64_t value_bytes = precision == VtkPrecision::float64 ? 8 : 4;
  const int nx = static_cast<int>(coordinates[0].size()), ny = static_cast<int>(coordinates[1].size()),
            nz = static_cast<int>(coordinates[2].size());
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", nx - 1, ny - 1, nz - 1);
  std::string scalars, vectors;
  for (const auto& array : arrays) {
    if (array.components == 1 && scalars.empty()) scalars = array.name;
    if (array.components == 3 && vectors.empty()) vectors = array.name;
  }

  std::string header = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n"
      "  <RectilinearGrid WholeExtent=\"{}\">\n"
      "    <Piece Extent=\"{}\">\n",
      detail::host_is_little_endian() ? "LittleEndian" : "BigEndian", extent, extent);
  header += "      <PointData";
  if (!scalars.empty()) header += fmt::format(" Scalars=\"{}\"", scalars);
  if (!vectors.empty()) header += fmt::format(" Vectors=\"{}\"", vectors);
  header += ">\n";
  std::uint64_t offset = 0;
  for (const auto& array : arrays) {
    header += fmt::format(
        "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
        value_type, array.name, array.components, offset);
    offset += sizeof(std::uint64_t) + value_bytes * points * static_cast<std::uint64_t>(array.components);
  }
  header += "      </PointData>\n      <CellData>\n      </CellData>\n      <Coordinates>\n";
  for (int d = 0; d < 3; ++d) {
    header += fmt::format(
        "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"1\" format=\"appended\" offset=\"{}\"/>\n",
        axis_names[d], offset);
    offset += sizeof(std::uint64_t) + 8 * coordinates[static_cast<std::size_t>(d)].size();
  }
  header += "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n  <AppendedData encoding=\"raw\">\n   _";

  io::write_file_atomically(path, [&](std::ostream& out) {
    out << header;
    for (const auto& array : arrays) {
      const std::vector<double> values = array.values();
      const std::uint64_t expected = points * static_cast<std::uint64_t>(array.components);
      CROSSWIND_REQUIRE(values.size() == expected, "{}: array '{}' has {} values, expected {} ({} components x {} points)",
                        path, array.name, values.size(), expected, array.components, points);
      detail::write_block(out, values, precision);
    }
    for (const auto& c : coordinates) detail::write_block(out, c, VtkPrecision::float64);
    out << "\n  </AppendedData>\n</VTKFile>\n";
  });
}

/// The centres of the interior cells along each axis: the coordinates of the .vtr points.
template <class MemorySpace>
std::array<std::vector<double>, 3> vtk_cell_centres(const grid::RectilinearGrid<MemorySpace>& grid) {
  std::array<std::vector<double>, 3> c;
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < grid.cells(d); ++i) c[static_cast<std::size_t>(d)].push_back(grid.axis(d).centre(i));
  return c;
}

namespace detail {
template <class Location, class View, class MemorySpace>
void require_extents(const View& f, const grid::RectilinearGrid<MemorySpace>& grid, const std::string& name) {
  const int g = grid.ghosts();
  for (int d = 0; d < 3; ++d)
    CROSSWIND_REQUIRE(static_cast<int>(f.extent(static_cast<unsigned>(d))) ==
                          grid::points_along<Location>(d, grid.cells(d)) + 2 * g,
                      "field '{}' has extent {} along axis {}, the grid needs {}", name,
                      f.extent(static_cast<unsigned>(d)), d, grid::points_along<Location>(d, grid.cells(d)) + 2 * g);
}
} // namespace detail

/// \brief The interior of a cell field as a scalar point array (copied to the host with
/// `create_mirror_view_and_copy` when the file is written; that copy blocks).
template <class Scalar, class MemorySpace>
VtkPointArray vtk_cell_scalar(const std::string& name, const grid::RectilinearGrid<MemorySpace>& grid,
                              const grid::Field<Scalar, MemorySpace>& field) {
  detail::require_extents<grid::Cell>(field, grid, name);
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  return {name, 1, [field, g, nx, ny, nz]() {
            const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), field);
            std::vector<double> out;
            out.reserve(static_cast<std::size_t>(nx) * ny * nz);
            for (int k = 0; k < nz; ++k)
              for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i) out.push_back(static_cast<double>(h(i + g, j + g, k + g)));
            return out;
          }};
}

/// \brief The staggered velocity at the cell centres, 3 components: u_c = (u_{i} + u_{i+1}) / 2
/// of the two x-faces of the cell, and likewise v, w (copied to the host when written).
template <class Scalar, class MemorySpace>
VtkPointArray vtk_cell_velocity(const grid::RectilinearGrid<MemorySpace>& grid,
                                const grid::StaggeredFields<Scalar, MemorySpace>& fields,
                                const std::string& name = "velocity") {
  detail::require_extents<grid::FaceX>(fields.u, grid, "u");
  detail::require_extents<grid::FaceY>(fields.v, grid, "v");
  detail::require_extents<grid::FaceZ>(fields.w, grid, "w");
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  const auto u = fields.u, v = fields.v, w = fields.w;
  return {name, 3, [u, v, w, g, nx, ny, nz]() {
            const auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
            const auto hv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
            const auto hw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), w);
            std::vector<double> out;
            out.reserve(3 * static_cast<std::size_t>(nx) * ny * nz);
            for (int k = g; k < nz + g; ++k)
              for (int j = g; j < ny + g; ++j)
                for (int i = g; i < nx + g; ++i) {
                  out.push_back(0.5 * (static_cast<double>(hu(i, j, k)) + static_cast<double>(hu(i + 1, j, k))));
                  out.push_back(0.5 * (static_cast<double>(hv(i, j, k)) + static_cast<double>(hv(i, j + 1, k))));
                  out.push_back(0.5 * (static_cast<double>(hw(i, j, k)) + static_cast<double>(hw(i, j, k + 1))));
                }
            return out;
          }};
}

/// \brief Writes a flow snapshot: point data "velocity" (3 components, face means), "p",
/// "nu_t", then each of `extra` under its name, at the interior cell centres.
///
/// Copies each field from its memory space to the host in turn (blocking); meant for
/// output every so many steps, not for a hot loop. Throws crosswind::Error naming the
/// file (or the field) on failure, leaving no partial file at `path`.
template <class Scalar, class MemorySpace>
void write_flow_vtr(const std::string& path, const grid::RectilinearGrid<MemorySpace>& grid,
                    const grid::StaggeredFields<Scalar, MemorySpace>& fields,
                    const std::vector<VtkCellField<MemorySpace>>& extra = {},
                    VtkPrecision precision = VtkPrecision::float64) {
  std::vector<VtkPointArray> arrays;
  arrays.push_back(vtk_cell_velocity(grid, fields));
  arrays.push_back(vtk_cell_scalar("p", grid, fields.p));
  arrays.push_back(vtk_cell_scalar("nu_t", grid, fields.nu_t));
  for (const auto& f : extra) arrays.push_back(vtk_cell_scalar(f.name, grid, f.field));
  write_vtr(path, vtk_cell_centres(grid), arrays, precision);
}

} // namespace crosswind::io
