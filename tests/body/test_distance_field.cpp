// The distance-field builder fills every cell of a Cell field, ghosts included, with the
// body's signed distance at the cell centres, on a stretched grid.
#include <cmath>

#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>

#include <crosswind/body/distance_field.hpp>
#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/body/sphere.hpp>
#include <crosswind/body/truck.hpp>
#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/staggered_fields.hpp>

#include "test_support.hpp"

namespace body = crosswind::body;
namespace grid = crosswind::grid;
using Mem = Kokkos::DefaultExecutionSpace::memory_space;

namespace {

TEST(DistanceField, FillsCellCentresGhostsIncluded) {
  const grid::RectilinearGrid<Mem> g({grid::Axis::clustered(-2.0, 2.0, 24, -0.5, 0.5, 3.0, 0.3),
                                      grid::Axis::uniform(-1.5, 1.5, 18), grid::Axis::uniform(-1.0, 2.0, 15)},
                                     2, {false, true, false});
  const body::Sphere s({0.2, -0.1, 0.3}, 0.8);
  auto d = grid::make_field<grid::Cell>(g, "test::distance");
  body::fill_signed_distance(g, s, d);
  Kokkos::fence();
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  const auto xc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.centres(0));
  const auto yc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.centres(1));
  const auto zc = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g.centres(2));
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>(h.extent(2)); ++k)
    for (int j = 0; j < static_cast<int>(h.extent(1)); ++j)
      for (int i = 0; i < static_cast<int>(h.extent(0)); ++i)
        worst = std::max(worst, std::abs(h(i, j, k) - s.distance(xc(i), yc(j), zc(k))));
  EXPECT_LT(worst, 1e-14);
  EXPECT_EQ(h.extent(0), 28u);
}

TEST(DistanceField, TruckInsideCellsSpanItsBoundingBox) {
  // 10 cm cells, the truck in its own frame.
  const grid::RectilinearGrid<Mem> g(
      {grid::Axis::uniform(-13.0, 1.0, 140), grid::Axis::uniform(-1.5, 1.5, 30), grid::Axis::uniform(0.0, 4.2, 42)}, 1,
      {false, false, false});
  body::RigidPlacement place;  // the truck's own frame
  const auto truck = body::make_rigid_transform(body::Truck(), place);
  auto d = grid::make_field<grid::Cell>(g, "test::truck_distance");
  body::fill_signed_distance(Kokkos::DefaultExecutionSpace(), g, truck, d);
  Kokkos::fence();
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  const double h0[3] = {-13.0, -1.5, 0.0};
  for (int k = 1; k <= 42; ++k)
    for (int j = 1; j <= 30; ++j)
      for (int i = 1; i <= 140; ++i)
        if (h(i, j, k) <= 0.0) {
          const double c[3] = {h0[0] + 0.1 * (i - 0.5), h0[1] + 0.1 * (j - 0.5), h0[2] + 0.1 * (k - 0.5)};
          for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
        }
  // The inside cell centres lie in the truck's box and reach within one cell of each face.
  const double box_lo[3] = {-12.0, -1.245, 0.5}, box_hi[3] = {0.0, 1.245, 3.8};
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(lo[a], box_lo[a]);
    EXPECT_LE(lo[a], box_lo[a] + 0.1);
    EXPECT_LE(hi[a], box_hi[a]);
    EXPECT_GE(hi[a], box_hi[a] - 0.1);
  }
}

TEST(DistanceField, WrongFieldIsAnError) {
  const auto a = grid::Axis::uniform(0.0, 1.0, 8);
  const grid::RectilinearGrid<Mem> g({a, a, a}, 1, {false, false, false});
  auto u = grid::make_field<grid::FaceX>(g, "test::u");
  const auto message =
      crosswind::test::error_of([&] { body::fill_signed_distance(g, body::Sphere({0.5, 0.5, 0.5}, 0.2), u); });
  EXPECT_TRUE(crosswind::test::contains(message, "test::u")) << message;
}

} // namespace
