#pragma once
// Helpers of the output tests: scratch folders, a small stretched non-periodic grid, fields
// filled from analytic functions at their staggered points (ghosts included), and a reader
// of the .vtr files our writer produces.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace crosswind::test::io {

using Grid = crosswind::grid::RectilinearGrid<>;
using FieldView = crosswind::grid::Field<double, Grid::memory_space>;
using Fn = std::function<double(double, double, double)>;

/// A fresh folder in the temporary directory, named after the running test, removed with
/// everything in it at scope end.
class ScratchDir {
public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("crosswind_io_") + std::to_string(::getpid()) + "_" + (info ? info->name() : "test"));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

/// Names of the files in `dir` (not recursive), sorted.
inline std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Stretched, non-periodic, with different cell counts per axis so that a transposed axis
/// shows: x clustered by 3 around [1, 2] on [0, 3], y from uneven nodes, z uniform.
inline Grid stretched_grid(int ghosts) {
  using crosswind::grid::Axis;
  return Grid({Axis::clustered(0.0, 3.0, 6, 1.0, 2.0, 3.0, 0.3), Axis::from_nodes({0.0, 0.1, 0.3, 0.6, 1.0, 1.5}),
               Axis::uniform(-1.0, 1.0, 4)},
              ghosts, {false, false, false});
}

/// Host copies of the grid's node and centre coordinates, ghosts included.
struct HostCoordinates {
  std::array<Kokkos::View<double*, Kokkos::HostSpace>, 3> nodes, centres;
  explicit HostCoordinates(const Grid& grid) {
    for (int d = 0; d < 3; ++d) {
      nodes[static_cast<std::size_t>(d)] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.nodes(d));
      centres[static_cast<std::size_t>(d)] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.centres(d));
    }
  }
  /// Coordinate of array index s along axis d for a variable at Location.
  template <class Location>
  double at(int d, int s) const {
    return Location::normal == d ? nodes[static_cast<std::size_t>(d)](s) : centres[static_cast<std::size_t>(d)](s);
  }
};

/// Sets every point of `field` (at Location) to f at its coordinates; ghost points too
/// (at the grid's ghost coordinates) unless `ghost_value` is given, which they get instead.
template <class Location>
void fill(const Grid& grid, const FieldView& field, const Fn& f, const double* ghost_value = nullptr) {
  const HostCoordinates c(grid);
  const int g = grid.ghosts();
  auto h = Kokkos::create_mirror_view(field);
  for (int k = 0; k < static_cast<int>(h.extent(2)); ++k)
    for (int j = 0; j < static_cast<int>(h.extent(1)); ++j)
      for (int i = 0; i < static_cast<int>(h.extent(0)); ++i) {
        const int idx[3] = {i, j, k};
        bool ghost = false;
        for (int d = 0; d < 3; ++d) {
          const int n = crosswind::grid::points_along<Location>(d, grid.cells(d));
          ghost = ghost || idx[d] < g || idx[d] >= n + g;
        }
        h(i, j, k) = ghost && ghost_value ? *ghost_value : f(c.at<Location>(0, i), c.at<Location>(1, j), c.at<Location>(2, k));
      }
  Kokkos::deep_copy(field, h);
}

/// A .vtr file as our writer lays it out, read back: header attributes, and each appended
/// array located by its offset and decoded.
struct VtrFile {
  struct Array {
    std::string type;
    int components = 0;
    std::uint64_t offset = 0;
    std::vector<double> values;
  };
  std::string byte_order, header_type, whole_extent, piece_extent;
  std::map<std::string, Array> point_data, coordinates;
  std::vector<std::string> point_data_order;
  std::size_t bytes_after_data = 0;  // file bytes past the last array (the closing tags)
  std::string trailer;

  static std::string attribute(const std::string& xml, const std::string& name) {
    const std::regex re(name + "=\"([^\"]*)\"");
    std::smatch m;
    return std::regex_search(xml, m, re) ? m[1].str() : std::string{};
  }

  static VtrFile read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    VtrFile f;
    const std::string tag = "<AppendedData encoding=\"raw\">";
    const auto appended = text.find(tag);
    if (appended == std::string::npos) {
      ADD_FAILURE() << path << ": no raw AppendedData";
      return f;
    }
    const auto underscore = text.find('_', appended + tag.size());
    const std::size_t data = underscore + 1;
    const std::string xml = text.substr(0, appended);
    f.byte_order = attribute(xml, "byte_order");
    f.header_type = attribute(xml, "header_type");
    f.whole_extent = attribute(xml, "WholeExtent");
    f.piece_extent = attribute(xml, "Extent");
    const auto coordinates_at = xml.find("<Coordinates>");
    const std::regex array_re(
        "<DataArray type=\"(\\w+)\" Name=\"([^\"]+)\" NumberOfComponents=\"(\\d+)\" format=\"appended\" offset=\"(\\d+)\"/>");
    std::size_t end_of_data = data;
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), array_re); it != std::sregex_iterator(); ++it) {
      const auto& m = *it;
      Array a;
      a.type = m[1].str();
      a.components = std::stoi(m[3].str());
      a.offset = std::stoull(m[4].str());
      std::uint64_t bytes = 0;
      std::memcpy(&bytes, text.data() + data + a.offset, sizeof bytes);
      const std::size_t first = data + a.offset + sizeof bytes;
      if (a.type == "Float64") {
        a.values.resize(bytes / 8);
        std::memcpy(a.values.data(), text.data() + first, bytes);
      } else {
        std::vector<float> v(bytes / 4);
        std::memcpy(v.data(), text.data() + first, bytes);
        a.values.assign(v.begin(), v.end());
      }
      end_of_data = std::max(end_of_data, first + bytes);
      const bool is_coordinate = static_cast<std::size_t>(m.position(0)) > coordinates_at;
      if (!is_coordinate) f.point_data_order.push_back(m[2].str());
      (is_coordinate ? f.coordinates : f.point_data)[m[2].str()] = std::move(a);
    }
    f.trailer = text.substr(end_of_data);
    return f;
  }
};

} // namespace crosswind::test::io
