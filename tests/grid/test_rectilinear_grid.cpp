#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>

#include <string>

#include <gtest/gtest.h>
#include <test_support.hpp>

using namespace crosswind::grid;

namespace {
RectilinearGrid<> box(bool periodic_x) {
  return RectilinearGrid<>({Axis::clustered(0.0, 10.0, 20, 4.0, 6.0, 4.0, 1.0), Axis::uniform(0.0, 1.0, 8),
                            Axis::uniform(-1.0, 1.0, 6)},
                           2, {periodic_x, true, false});
}
} // namespace

TEST(RectilinearGrid, GhostNodesContinueTheAxis) {
  const auto grid = box(true);
  const int g = grid.ghosts(), n = grid.cells(0);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.nodes(0));
  auto dx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.widths(0));
  ASSERT_EQ(static_cast<int>(x.extent(0)), n + 1 + 2 * g);
  EXPECT_EQ(x(g), 0.0);
  EXPECT_EQ(x(g + n), 10.0);
  // Periodic: the ghost cells have the widths of the cells they wrap onto.
  for (int m = 0; m < g; ++m) {
    EXPECT_NEAR(dx(m), dx(m + n), 1e-12);
    EXPECT_NEAR(dx(g + n + m), dx(g + m), 1e-12);
  }
  // A wall (z): ghost cells mirror the first interior ones.
  const auto walls = box(false);
  auto dz = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), walls.widths(2));
  auto dxw = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), walls.widths(0));
  EXPECT_NEAR(dz(g - 1), dz(g), 1e-15);
  EXPECT_NEAR(dxw(g - 2), dxw(g + 1), 1e-12);
}

TEST(RectilinearGrid, DerivedMetricsMatchTheirDefinitions) {
  // The inverses, weights and cube roots the kernels multiply by, against the widths and centres, on
  // the stretched axis and across its ghosts (periodic and mirrored).
  for (const bool periodic : {true, false}) {
    const auto grid = box(periodic);
    for (int d = 0; d < 3; ++d) {
      auto to_host = [](const auto& v) { return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v); };
      const auto w = to_host(grid.widths(d)), xc = to_host(grid.centres(d));
      const auto iw = to_host(grid.inverse_widths(d)), is = to_host(grid.inverse_spacings(d)),
                 nw = to_host(grid.node_weights(d));
      ASSERT_EQ(iw.extent(0), w.extent(0));
      ASSERT_EQ(is.extent(0), w.extent(0));
      ASSERT_EQ(nw.extent(0), w.extent(0));
      const auto cr = to_host(grid.width_cube_roots(d));
      ASSERT_EQ(cr.extent(0), w.extent(0));
      for (std::size_t s = 0; s < w.extent(0); ++s) {
        EXPECT_NEAR(iw(s) * w(s), 1.0, 1e-15) << "axis " << d << ", index " << s;
        EXPECT_NEAR(cr(s) * cr(s) * cr(s) / w(s), 1.0, 1e-15) << "axis " << d << ", index " << s;
        if (s == 0) continue;
        EXPECT_NEAR(is(s) * (xc(s) - xc(s - 1)), 1.0, 1e-15) << "axis " << d << ", index " << s;
        // The linear-interpolation weight of centre s at node s.
        const auto node = to_host(grid.nodes(d));
        EXPECT_NEAR(nw(s), (node(s) - xc(s - 1)) / (xc(s) - xc(s - 1)), 1e-14) << "axis " << d << ", index " << s;
        if (d > 0) {
          EXPECT_NEAR(nw(s), 0.5, 1e-14);  // y and z are uniform
        }
      }
    }
  }
}

TEST(RectilinearGrid, StaggeredFieldsHaveTheirExtentsAndLabels) {
  const auto grid = box(true);
  const StaggeredFields<> f(grid);
  const int g = grid.ghosts();
  EXPECT_EQ(f.u.extent(0), static_cast<std::size_t>(20 + 1 + 2 * g));
  EXPECT_EQ(f.u.extent(1), static_cast<std::size_t>(8 + 2 * g));
  EXPECT_EQ(f.v.extent(1), static_cast<std::size_t>(8 + 1 + 2 * g));
  EXPECT_EQ(f.w.extent(2), static_cast<std::size_t>(6 + 1 + 2 * g));
  EXPECT_EQ(f.p.extent(0), static_cast<std::size_t>(20 + 2 * g));
  for (const auto& label : {f.u.label(), f.v.label(), f.w.label(), f.p.label(), f.nu_t.label(), grid.nodes(0).label()})
    EXPECT_EQ(label.rfind("crosswind::", 0), 0u) << label;
}

TEST(RectilinearGrid, RejectsTooFewCellsForTheGhosts) {
  const std::string what = crosswind::test::error_of([] {
    RectilinearGrid<>({Axis::uniform(0, 1, 1), Axis::uniform(0, 1, 8), Axis::uniform(0, 1, 8)}, 2, {true, true, true});
  });
  EXPECT_TRUE(crosswind::test::contains(what, "the x axis has 1 cells, fewer than the 2 ghost layers")) << what;
}
