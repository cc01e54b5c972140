// body_preview: the simplified truck's signed-distance field, projected to its side, top
// and front views, as CSV for scripts/plot_truck_geometry.py (which draws
// docs/truck_geometry.png from it):
//
//   body_preview [--out DIR] [--cell SIZE] [--wheels]
//
// The field is built on a uniform grid around the truck (in the truck's frame, truck.hpp)
// by crosswind::body::fill_signed_distance; each view holds, per pixel, the smallest
// distance along the line of sight (negative where the truck is in view): side.csv
// (x, z, d over y), top.csv (x, y, d over z), front.csv (y, z, d over x).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/body/distance_field.hpp>
#include <crosswind/body/truck.hpp>
#include <crosswind/core/log.hpp>
#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace {

constexpr const char* usage =
    "usage: body_preview [--out DIR] [--cell SIZE] [--wheels]\n"
    "  Writes DIR/side.csv, DIR/top.csv and DIR/front.csv (default DIR out/body_preview):\n"
    "  the simplified truck's signed distance, smallest along each line of sight, on a\n"
    "  grid of SIZE metre cells (default 0.025). --wheels adds the six wheels.\n";

// Writes `path` with the header `columns` and one row per (a, b) of the n_a × n_b view.
void write_view(const std::string& path, const char* columns, const std::vector<double>& a,
                const std::vector<double>& b, const std::vector<double>& d) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  CROSSWIND_REQUIRE(f != nullptr, "cannot write '{}'", path);
  fmt::print(f, "{}\n", columns);
  for (std::size_t j = 0; j < b.size(); ++j)
    for (std::size_t i = 0; i < a.size(); ++i) fmt::print(f, "{:.4f},{:.4f},{:.5f}\n", a[i], b[j], d[i + a.size() * j]);
  const bool ok = std::ferror(f) == 0;
  CROSSWIND_REQUIRE(std::fclose(f) == 0 && ok, "writing '{}' failed", path);
}

} // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  namespace body = crosswind::body;
  namespace grid = crosswind::grid;
  try {
    std::string out = "out/body_preview";
    double cell = 0.025;
    body::TruckGeometry geometry;
    for (int k = 1; k < argc; ++k) {
      const std::string arg = argv[k];
      if (arg == "-h" || arg == "--help") {
        fmt::print("{}", usage);
        return 0;
      } else if (arg == "--out" && k + 1 < argc) out = argv[++k];
      else if (arg == "--cell" && k + 1 < argc) cell = std::atof(argv[++k]);
      else if (arg == "--wheels") geometry.wheels = true;
      else throw crosswind::Error(fmt::format("unknown or incomplete argument '{}'\n{}", arg, usage));
    }
    CROSSWIND_REQUIRE(cell >= 0.005 && cell <= 0.5, "--cell must lie in [0.005, 0.5] m, got {}", cell);
    const body::Truck truck(geometry);
    const body::Vec3 lo = geometry.bounds_lo(), hi = geometry.bounds_hi();
    const double margin = 0.3;  // around the truck; the z axis starts at the road
    auto axis = [&](double a, double b, double below) {
      const int n = static_cast<int>((b - a + below + margin) / cell + 0.5);
      return grid::Axis::uniform(a - below, a - below + n * cell, n);
    };
    using Mem = Kokkos::DefaultExecutionSpace::memory_space;
    const grid::RectilinearGrid<Mem> g({axis(lo.x, hi.x, margin), axis(lo.y, hi.y, margin), axis(0.0, hi.z, 0.0)}, 1, {false, false, false});
    auto d = grid::make_field<grid::Cell>(g, "body_preview::distance");
    body::fill_signed_distance(g, truck, d);
    Kokkos::fence();
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);

    const int nx = g.cells(0), ny = g.cells(1), nz = g.cells(2);
    std::vector<double> c[3];
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < g.cells(a); ++i) c[a].push_back(g.axis(a).centre(i));
    std::vector<double> side(nx * nz, 1e9), top(nx * ny, 1e9), front(ny * nz, 1e9);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double v = h(i + 1, j + 1, k + 1);
          side[i + nx * k] = std::min(side[i + nx * k], v);
          top[i + nx * j] = std::min(top[i + nx * j], v);
          front[j + ny * k] = std::min(front[j + ny * k], v);
        }
    std::filesystem::create_directories(out);
    write_view(out + "/side.csv", "x,z,d", c[0], c[2], side);
    write_view(out + "/top.csv", "x,y,d", c[0], c[1], top);
    write_view(out + "/front.csv", "y,z,d", c[1], c[2], front);
    crosswind::log::info("truck {} x {} x {} m, ground clearance {} m{}; {} cells of {} m; wrote {}/{{side,top,front}}.csv",
                         geometry.length, geometry.width, geometry.height, geometry.ground_clearance,
                         geometry.wheels ? ", wheels" : "", g.cell_count(), cell, out);
    return 0;
  } catch (const std::exception& e) {
    crosswind::log::error("{}", e.what());
    return 1;
  }
}
