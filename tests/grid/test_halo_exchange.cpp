#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/staggered_fields.hpp>

#include <gtest/gtest.h>

using namespace crosswind::grid;

namespace {

// Value of interior point (i, j, k) of a periodic lattice with periods (nx, ny, nz),
// indices wrapped into [0, n).
KOKKOS_INLINE_FUNCTION double tag(int i, int j, int k, int nx, int ny, int nz) {
  const int a = ((i % nx) + nx) % nx, b = ((j % ny) + ny) % ny, c = ((k % nz) + nz) % nz;
  return a + 100.0 * b + 10000.0 * c;
}

template <class Location>
void check_location() {
  const RectilinearGrid<> grid({Axis::uniform(0, 1, 6), Axis::uniform(0, 1, 5), Axis::uniform(0, 1, 4)}, 2,
                               {true, true, true});
  const int g = grid.ghosts(), nx = 6, ny = 5, nz = 4;
  auto f = make_field<Location>(grid, "test::halo");
  // Interior points (a face field along its own axis has n + 1 of them; its last is the
  // image of its first) get their tag; ghosts get garbage.
  const int ex = points_along<Location>(0, nx), ey = points_along<Location>(1, ny), ez = points_along<Location>(2, nz);
  Kokkos::parallel_for(
      "crosswind::test::halo_fill",
      Kokkos::MDRangePolicy<Kokkos::Rank<3>>({0, 0, 0}, {ex + 2 * g, ey + 2 * g, ez + 2 * g}),
      KOKKOS_LAMBDA(const int i, const int j, const int k) {
        const bool interior = i >= g && i < g + ex && j >= g && j < g + ey && k >= g && k < g + ez;
        f(i, j, k) = interior ? tag(i - g, j - g, k - g, nx, ny, nz) : -1.0e30;
      });
  const LocalHalo<> halo(grid);
  halo.exchange<Location>(Kokkos::DefaultExecutionSpace(), f);
  Kokkos::fence();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
  for (int k = 0; k < ez + 2 * g; ++k)
    for (int j = 0; j < ey + 2 * g; ++j)
      for (int i = 0; i < ex + 2 * g; ++i)
        ASSERT_EQ(h(i, j, k), tag(i - g, j - g, k - g, nx, ny, nz)) << "at array index " << i << "," << j << "," << k;
}

} // namespace

TEST(LocalHalo, PeriodicGhostsOfCellFields) { check_location<Cell>(); }
TEST(LocalHalo, PeriodicGhostsOfFaceFieldsAlongEachAxis) {
  check_location<FaceX>();
  check_location<FaceY>();
  check_location<FaceZ>();
}

TEST(LocalHalo, WallAxesAreLeftToTheBoundaryConditions) {
  const RectilinearGrid<> grid({Axis::uniform(0, 1, 4), Axis::uniform(0, 1, 4), Axis::uniform(0, 1, 4)}, 1,
                               {false, false, false});
  auto f = make_field<Cell>(grid, "test::walls");
  Kokkos::deep_copy(f, 7.0);
  LocalHalo<>(grid).exchange<Cell>(Kokkos::DefaultExecutionSpace(), f);
  Kokkos::fence();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
  EXPECT_EQ(h(0, 0, 0), 7.0);
}
