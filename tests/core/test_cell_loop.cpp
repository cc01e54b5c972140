// The launch helpers of core/detail/cell_loop.hpp: which cells each one visits.
#include <crosswind/core/detail/cell_loop.hpp>

#include <array>

#include <gtest/gtest.h>

namespace {

using Exec = Kokkos::DefaultExecutionSpace;
using Counts = Kokkos::View<int***, Kokkos::LayoutLeft, Exec::memory_space>;

// How many times f visited each cell of an extent^3 array, on the host.
template <class Launch>
Kokkos::View<int***, Kokkos::LayoutLeft, Kokkos::HostSpace> visits(const std::array<int, 3>& extent, Launch&& launch) {
  Counts counts("crosswind::test::visits", extent[0], extent[1], extent[2]);
  launch(counts);
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), counts);
  return host;
}

// The launches in free functions: CUDA allows no device lambda in a private member function
// (GoogleTest's TestBody) nor inside another lambda.
void count_box(const Counts& c, const crosswind::detail::CellBox& box) {
  crosswind::detail::for_each_cell("crosswind::test::box", Exec(), box,
                                   KOKKOS_LAMBDA(const int i, const int j, const int k) { c(i, j, k) += 1; });
}

void count_colour(const Counts& c, const crosswind::detail::CellBox& box, int parity) {
  crosswind::detail::for_each_colour_cell("crosswind::test::colour", Exec(), box, parity,
                                          KOKKOS_LAMBDA(const int i, const int j, const int k) { c(i, j, k) += 1; });
}

double sum_of_indices(const crosswind::detail::CellBox& box) {
  return crosswind::detail::sum_cells(
      "crosswind::test::sum", Exec(), box,
      KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) { acc += i + 100.0 * j + 10000.0 * k; });
}

} // namespace

TEST(CellLoop, ForEachCellVisitsTheBoxOnce) {
  const crosswind::detail::CellBox box{{1, 2, 0}, {6, 5, 3}};
  const auto v = visits({7, 6, 4}, [&](const Counts& c) { count_box(c, box); });
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 7; ++i) {
        const bool inside = i >= 1 && i < 6 && j >= 2 && j < 5 && k < 3;
        EXPECT_EQ(v(i, j, k), inside ? 1 : 0) << i << " " << j << " " << k;
      }
}

TEST(CellLoop, ForEachColourCellVisitsOneColourOnce) {
  // Odd and even extents along i, and boxes starting at odd and even indices: the last
  // cell of a line belongs to either colour.
  for (const int hi_i : {6, 7})
    for (const int lo_i : {0, 1})
      for (const int parity : {0, 1}) {
        const crosswind::detail::CellBox box{{lo_i, 1, 1}, {hi_i, 4, 5}};
        const auto v = visits({8, 5, 6}, [&](const Counts& c) { count_colour(c, box, parity); });
        for (int k = 0; k < 6; ++k)
          for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 8; ++i) {
              const bool inside = i >= lo_i && i < hi_i && j >= 1 && j < 4 && k >= 1 && k < 5;
              const bool colour = ((i + j + k + parity) & 1) == 0;
              EXPECT_EQ(v(i, j, k), inside && colour ? 1 : 0)
                  << "cell " << i << " " << j << " " << k << ", box i " << lo_i << ".." << hi_i << ", parity " << parity;
            }
      }
}

TEST(CellLoop, SumCellsAddsEveryCellOnce) {
  const crosswind::detail::CellBox box{{0, 0, 0}, {13, 7, 5}};
  const double s = sum_of_indices(box);
  double expected = 0.0;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 13; ++i) expected += i + 100.0 * j + 10000.0 * k;
  EXPECT_EQ(s, expected);  // integers below 2^53: exact in any order
}
