// The .vtr snapshot writer and the .pvd collection: what is written reads back (header,
// extents, coordinates, offsets, values), and failed writes leave nothing behind.

#include <crosswind/io/pvd_collection.hpp>
#include <crosswind/io/vtk_rectilinear_writer.hpp>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io_output_support.hpp"
#include "test_support.hpp"

using namespace crosswind;
using namespace crosswind::test::io;
using crosswind::test::contains;
using crosswind::test::error_of;

namespace {

const Fn fu = [](double x, double y, double z) { return std::sin(x) + y * z; };
const Fn fv = [](double x, double y, double z) { return std::cos(y) * x + z; };
const Fn fw = [](double x, double y, double z) { return std::exp(0.5 * z) - x * y; };
const Fn fp = [](double x, double y, double z) { return x * x + 2.0 * y - z; };
const Fn fnu = [](double x, double y, double z) { return 1e-3 * (1.0 + x * y * z * z); };
const Fn fq = [](double x, double y, double z) { return x + 10.0 * y + 100.0 * z; };

// Ghost points hold this, so a writer that read a ghost would show it.
constexpr double poison = 1e30;

struct Snapshot {
  Grid grid;
  grid::StaggeredFields<double> fields;
  FieldView q;
  explicit Snapshot(int ghosts)
      : grid(stretched_grid(ghosts)), fields(grid), q(grid::make_field<grid::Cell>(grid, "test::io::q")) {
    fill<grid::FaceX>(grid, fields.u, fu, &poison);
    fill<grid::FaceY>(grid, fields.v, fv, &poison);
    fill<grid::FaceZ>(grid, fields.w, fw, &poison);
    fill<grid::Cell>(grid, fields.p, fp, &poison);
    fill<grid::Cell>(grid, fields.nu_t, fnu, &poison);
    fill<grid::Cell>(grid, q, fq, &poison);
  }
  void write(const std::string& path, io::VtkPrecision precision = io::VtkPrecision::float64) const {
    io::write_flow_vtr(path, grid, fields, {{"q", q}}, precision);
  }
};

// Compares a read-back file with the analytic fields; `tol` relative to max(1, |expected|).
void check_snapshot(const Grid& grid, const VtrFile& f, const std::string& value_type, double tol) {
  const int nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  EXPECT_EQ(f.byte_order, "LittleEndian");  // every machine we build on
  EXPECT_EQ(f.header_type, "UInt64");
  const std::string extent = "0 " + std::to_string(nx - 1) + " 0 " + std::to_string(ny - 1) + " 0 " + std::to_string(nz - 1);
  EXPECT_EQ(f.whole_extent, extent);
  EXPECT_EQ(f.piece_extent, extent);
  EXPECT_EQ(f.point_data_order, (std::vector<std::string>{"velocity", "p", "nu_t", "q"}));
  EXPECT_EQ(f.trailer, "\n  </AppendedData>\n</VTKFile>\n");  // the last block ends where the file does

  // Coordinates: the interior cell centres, exactly (always Float64).
  for (int d = 0; d < 3; ++d) {
    const auto& c = f.coordinates.at(std::string(1, "xyz"[d]));
    EXPECT_EQ(c.type, "Float64");
    ASSERT_EQ(c.values.size(), static_cast<std::size_t>(grid.cells(d)));
    for (int i = 0; i < grid.cells(d); ++i) EXPECT_EQ(c.values[static_cast<std::size_t>(i)], grid.axis(d).centre(i));
  }
  // The offsets are consecutive: each block is its 8-byte count plus its values.
  std::uint64_t expected_offset = 0;
  const std::size_t value_bytes = value_type == "Float64" ? 8 : 4;
  for (const auto& name : f.point_data_order) {
    const auto& a = f.point_data.at(name);
    EXPECT_EQ(a.offset, expected_offset) << name;
    EXPECT_EQ(a.type, value_type) << name;
    ASSERT_EQ(a.values.size(), static_cast<std::size_t>(a.components) * nx * ny * nz) << name;
    expected_offset += 8 + value_bytes * a.values.size();
  }
  EXPECT_EQ(f.coordinates.at("x").offset, expected_offset);

  const auto& vel = f.point_data.at("velocity");
  EXPECT_EQ(vel.components, 3);
  auto near = [tol](double got, double want) { return std::abs(got - want) <= tol * std::max(1.0, std::abs(want)); };
  const auto& ax = grid.axis(0);
  const auto& ay = grid.axis(1);
  const auto& az = grid.axis(2);
  int bad = 0;
  std::size_t point = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++point) {
        const double xc = ax.centre(i), yc = ay.centre(j), zc = az.centre(k);
        const double want[3] = {0.5 * (fu(ax.node(i), yc, zc) + fu(ax.node(i + 1), yc, zc)),
                                0.5 * (fv(xc, ay.node(j), zc) + fv(xc, ay.node(j + 1), zc)),
                                0.5 * (fw(xc, yc, az.node(k)) + fw(xc, yc, az.node(k + 1)))};
        for (int c = 0; c < 3; ++c)
          if (!near(vel.values[3 * point + static_cast<std::size_t>(c)], want[c]) && bad++ < 5)
            ADD_FAILURE() << "velocity[" << c << "] at cell " << i << "," << j << "," << k << ": "
                          << vel.values[3 * point + static_cast<std::size_t>(c)] << ", expected " << want[c];
        const std::pair<const char*, const Fn*> scalars[] = {{"p", &fp}, {"nu_t", &fnu}, {"q", &fq}};
        for (const auto& [name, fn] : scalars) {
          const double got = f.point_data.at(name).values[point], expected = (*fn)(xc, yc, zc);
          if (!near(got, expected) && bad++ < 5)
            ADD_FAILURE() << name << " at cell " << i << "," << j << "," << k << ": " << got << ", expected " << expected;
        }
      }
  EXPECT_EQ(bad, 0);
}

} // namespace

TEST(VtkRectilinearWriter, FlowSnapshotReadsBackFloat64) {
  const ScratchDir dir;
  const Snapshot s(2);
  const std::string path = dir / "flow.vtr";
  s.write(path);
  check_snapshot(s.grid, VtrFile::read(path), "Float64", 1e-12);
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"flow.vtr"});  // no .tmp left
}

TEST(VtkRectilinearWriter, FlowSnapshotReadsBackFloat32) {
  const ScratchDir dir;
  const Snapshot s(1);
  const std::string path = dir / "flow32.vtr";
  s.write(path, io::VtkPrecision::float32);
  check_snapshot(s.grid, VtrFile::read(path), "Float32", 1e-6);  // float's 2^-24 = 6e-8, relative
}

TEST(VtkRectilinearWriter, WritesPlainPointArrays) {
  const ScratchDir dir;
  const std::string path = dir / "plain.vtr";
  io::write_vtr(path, {std::vector<double>{0.0, 1.0}, {0.0}, {-1.0, 0.5, 2.0}},
                {{"index", 1, [] { return std::vector<double>{0, 1, 2, 3, 4, 5}; }}});
  const VtrFile f = VtrFile::read(path);
  EXPECT_EQ(f.whole_extent, "0 1 0 0 0 2");
  EXPECT_EQ(f.point_data.at("index").values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(f.coordinates.at("z").values, (std::vector<double>{-1.0, 0.5, 2.0}));
}

TEST(VtkRectilinearWriter, MissingFolderThrowsNamingThePathAndLeavesNothing) {
  const ScratchDir dir;
  const Snapshot s(1);
  const std::string path = dir / "no_such_folder/flow.vtr";
  const std::string what = error_of([&] { s.write(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_TRUE(listing(dir.path()).empty());
}

TEST(VtkRectilinearWriter, FailedWriteKeepsThePreviousFile) {
  const ScratchDir dir;
  const Snapshot s(1);
  const std::string path = dir / "flow.vtr";
  s.write(path);
  const std::string before = crosswind::test::read_text(path);
  // The temporary name is taken by a folder: the write cannot start.
  std::filesystem::create_directory(path + ".tmp");
  const std::string what = error_of([&] { s.write(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_EQ(crosswind::test::read_text(path), before);
  std::filesystem::remove(path + ".tmp");
  // An array that fails while the file is written: the temporary file is removed.
  const std::string other = dir / "other.vtr";
  const std::string short_what = error_of([&] {
    io::write_vtr(other, io::vtk_cell_centres(s.grid), {{"short", 1, [] { return std::vector<double>(3); }}});
  });
  EXPECT_TRUE(contains(short_what, "'short'")) << short_what;
  EXPECT_TRUE(contains(short_what, other)) << short_what;
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"flow.vtr"});
}

TEST(VtkRectilinearWriter, OverwritesAnOlderSnapshot) {
  const ScratchDir dir;
  const std::string path = dir / "plain.vtr";
  const std::vector<double> x{0.0, 1.0}, y{0.0}, z{0.0};
  io::write_vtr(path, {x, y, z}, {{"a", 1, [] { return std::vector<double>{1, 2}; }}});
  io::write_vtr(path, {x, y, z}, {{"a", 1, [] { return std::vector<double>{3, 4}; }}});
  EXPECT_EQ(VtrFile::read(path).point_data.at("a").values, (std::vector<double>{3, 4}));
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"plain.vtr"});
}

TEST(VtkRectilinearWriter, RejectsBadArraysBeforeWriting) {
  const ScratchDir dir;
  const Snapshot s(1);
  const std::string path = dir / "flow.vtr";
  std::string what = error_of([&] { io::write_flow_vtr(path, s.grid, s.fields, {{"p", s.q}}); });
  EXPECT_TRUE(contains(what, "two arrays are named 'p'")) << what;
  what = error_of([&] { io::write_flow_vtr(path, s.grid, s.fields, {{"my field", s.q}}); });
  EXPECT_TRUE(contains(what, "'my field'")) << what;
  what = error_of([&] { io::write_flow_vtr(path, s.grid, s.fields, {{"u_face", s.fields.u}}); });
  EXPECT_TRUE(contains(what, "'u_face'")) << what;  // a FaceX field is not a cell field
  EXPECT_TRUE(listing(dir.path()).empty());
}

namespace {
struct PvdEntry {
  std::string timestep, file;
};
std::vector<PvdEntry> read_pvd(const std::string& path) {
  const std::string text = crosswind::test::read_text(path);
  EXPECT_TRUE(contains(text, "<VTKFile type=\"Collection\"")) << text;
  std::vector<PvdEntry> out;
  const std::regex re("<DataSet timestep=\"([^\"]*)\" group=\"\" part=\"0\" file=\"([^\"]*)\"/>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1].str(), (*it)[2].str()});
  return out;
}
} // namespace

TEST(PvdCollection, ListsSnapshotsRelativeToItsFolderAfterEachAdd) {
  const ScratchDir dir;
  const Snapshot s(1);
  std::filesystem::create_directories(dir.path() / "snapshots");
  io::PvdCollection pvd(dir / "flow.pvd");
  const double times[3] = {0.0, 0.125, 0.1 + 0.2};  // 0.30000000000000004 must round-trip
  for (int n = 0; n < 3; ++n) {
    const std::string file = dir / ("snapshots/flow_" + std::to_string(n) + ".vtr");
    s.write(file);
    pvd.add(times[n], file);
    const auto entries = read_pvd(pvd.path());
    ASSERT_EQ(entries.size(), static_cast<std::size_t>(n + 1));
    for (int m = 0; m <= n; ++m) {
      EXPECT_EQ(entries[static_cast<std::size_t>(m)].file, "snapshots/flow_" + std::to_string(m) + ".vtr");
      EXPECT_EQ(std::stod(entries[static_cast<std::size_t>(m)].timestep), times[m]);
      EXPECT_TRUE(std::filesystem::exists(dir.path() / entries[static_cast<std::size_t>(m)].file));
    }
  }
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"flow.pvd", "snapshots"}));
}

TEST(PvdCollection, PathsFromAnotherFolderAndEscaping) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "pvd");
  io::PvdCollection pvd(dir / "pvd/run.pvd");
  pvd.add(1.0, dir / "data/a&b.vtr");
  pvd.add(2.0, (dir.path() / "pvd" / "." / "c.vtr").string());
  const auto entries = read_pvd(pvd.path());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].file, "../data/a&amp;b.vtr");
  EXPECT_EQ(entries[1].file, "c.vtr");
  EXPECT_EQ(pvd.entries()[0].file, "../data/a&b.vtr");
}

TEST(PvdCollection, RejectsTimesThatDoNotIncreaseAndMissingFolders) {
  const ScratchDir dir;
  io::PvdCollection pvd(dir / "flow.pvd");
  pvd.add(1.0, dir / "a.vtr");
  std::string what = error_of([&] { pvd.add(1.0, dir / "b.vtr"); });
  EXPECT_TRUE(contains(what, "does not come after")) << what;
  what = error_of([&] { pvd.add(std::nan(""), dir / "b.vtr"); });
  EXPECT_TRUE(contains(what, "not finite")) << what;
  EXPECT_EQ(pvd.entries().size(), 1u);
  EXPECT_EQ(read_pvd(pvd.path()).size(), 1u);

  const std::string lost = dir / "missing/flow.pvd";
  io::PvdCollection nowhere(lost);
  what = error_of([&] { nowhere.add(0.0, dir / "a.vtr"); });
  EXPECT_TRUE(contains(what, lost)) << what;
  EXPECT_TRUE(nowhere.entries().empty());  // the failed add is undone
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"flow.pvd"});
}
