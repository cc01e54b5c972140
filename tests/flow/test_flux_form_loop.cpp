// The host's flux-once launch (tiles that compute each face flux once and carry it to the
// next point) gives the same result to the bit as every point computing its six face
// fluxes (the device's launch), for each convection scheme and for the viscous term.
#include <cstdint>
#include <cstring>
#include <random>
#include <type_traits>

#include <crosswind/core/detail/flux_form_loop.hpp>
#include <crosswind/flow/convection.hpp>
#include <crosswind/flow/convective_term.hpp>
#include <crosswind/flow/diffusion.hpp>
#include <crosswind/grid/staggered_fields.hpp>

#include <gtest/gtest.h>

namespace {

namespace cv = crosswind::flow::convection;
using crosswind::grid::Axis;
using Grid = crosswind::grid::RectilinearGrid<>;
using Field = crosswind::grid::Field<double, Grid::memory_space>;

// Every point of each line, tile edges included: 300 points along x (two tiles of 151 and
// 150), 19 along y (tiles of 8, 8, 3 lines), 35 along z (16, 16, 3 planes), on stretched
// axes; two ghost layers for the four-point schemes.
Grid tiled_grid() {
  return Grid({Axis::clustered(0.0, 3.0, 300, 1.0, 1.6, 4.0, 0.3), Axis::clustered(-1.0, 1.0, 19, -0.2, 0.2, 3.0, 0.2),
               Axis::clustered(0.0, 2.0, 35, 0.0, 0.5, 2.5, 0.3)},
              2, {false, true, false});
}

// Random values in every entry, ghosts included: both launches read the same ghosts, and
// nothing smooth hides a point that took a wrong neighbour.
void randomise(const Field& f, std::mt19937& rng, double lo, double hi) {
  auto h = Kokkos::create_mirror(f);
  std::uniform_real_distribution<double> d(lo, hi);
  for (std::size_t k = 0; k < h.extent(2); ++k)
    for (std::size_t j = 0; j < h.extent(1); ++j)
      for (std::size_t i = 0; i < h.extent(0); ++i) h(i, j, k) = d(rng);
  Kokkos::deep_copy(f, h);
}

// Entries whose bits differ (ghosts included: neither launch may write them).
long differing(const Field& a, const Field& b) {
  auto ha = Kokkos::create_mirror(a);
  auto hb = Kokkos::create_mirror(b);
  Kokkos::deep_copy(ha, a);
  Kokkos::deep_copy(hb, b);
  long n = 0;
  for (std::size_t k = 0; k < ha.extent(2); ++k)
    for (std::size_t j = 0; j < ha.extent(1); ++j)
      for (std::size_t i = 0; i < ha.extent(0); ++i) {
        std::uint64_t x, y;
        std::memcpy(&x, &ha(i, j, k), sizeof x);
        std::memcpy(&y, &hb(i, j, k), sizeof y);
        n += x != y;
      }
  return n;
}

struct Set {
  Field u, v, w;
  explicit Set(const Grid& g, const char* name)
      : u(crosswind::grid::make_field<crosswind::grid::FaceX>(g, name)),
        v(crosswind::grid::make_field<crosswind::grid::FaceY>(g, name)),
        w(crosswind::grid::make_field<crosswind::grid::FaceZ>(g, name)) {}
};

// A velocity of random values in [-3, 3], ghosts included.
Set random_velocity(const Grid& g, std::mt19937& rng) {
  const Set vel(g, "test::vel");
  for (const Field* f : {&vel.u, &vel.v, &vel.w}) randomise(*f, rng, -3.0, 3.0);
  return vel;
}

// Runs the three kernels that make(component, out) builds (component a
// std::integral_constant) under both launches, on outputs that start equal, and counts the
// entries that differ.
template <class Make>
long flux_once_against_twice(const Grid& grid, const Make& make) {
  std::mt19937 rng(20261213);
  Set once(grid, "test::once"), twice(grid, "test::twice");
  for (const Field* f : {&once.u, &once.v, &once.w}) randomise(*f, rng, -5.0, 5.0);
  Kokkos::deep_copy(twice.u, once.u);
  Kokkos::deep_copy(twice.v, once.v);
  Kokkos::deep_copy(twice.w, once.w);
  const std::array<int, 3> n{grid.cells(0), grid.cells(1), grid.cells(2)};
  const Kokkos::DefaultExecutionSpace exec;
  using X = std::integral_constant<int, 0>;
  using Y = std::integral_constant<int, 1>;
  using Z = std::integral_constant<int, 2>;
  crosswind::detail::for_each_face_point_in_flux_form("test::flux_once", exec, n, make(X{}, once.u), make(Y{}, once.v),
                                                      make(Z{}, once.w));
  crosswind::detail::for_each_face_point("test::flux_twice", exec, n, make(X{}, twice.u), make(Y{}, twice.v),
                                         make(Z{}, twice.w));
  exec.fence();
  return differing(once.u, twice.u) + differing(once.v, twice.v) + differing(once.w, twice.w);
}

using Paper = cv::Blended<cv::Central2, cv::Upwind1>;
using Zoned = cv::Zoned<cv::KawamuraKuwahara3, Paper>;

template <class Scheme>
class FluxOnce : public ::testing::Test {};
using Schemes = ::testing::Types<cv::Central2, cv::Upwind1, Paper,
                                 cv::KawamuraKuwahara3, Zoned>;
TYPED_TEST_SUITE(FluxOnce, Schemes);

template <class Scheme>
Scheme scheme_under_test() {
  return Scheme{};
}
template <>
Paper scheme_under_test() {
  return Paper(0.3);
}
template <>
Zoned scheme_under_test() {
  cv::Box zone;  // across the middle of the box along x, y and z, so both schemes run
  zone.lo[0] = 0.9, zone.hi[0] = 2.1;
  zone.lo[1] = -0.5, zone.hi[1] = 0.3;
  zone.lo[2] = 0.4, zone.hi[2] = 1.5;
  return {zone, cv::KawamuraKuwahara3{}, Paper(0.05)};
}

TYPED_TEST(FluxOnce, ConvectiveTermIsTheSameToTheBit) {
  const Grid grid = tiled_grid();
  std::mt19937 rng(7);
  const Set vel = random_velocity(grid, rng);
  const TypeParam scheme = scheme_under_test<TypeParam>();
  EXPECT_EQ(flux_once_against_twice(grid,
                                    [&](auto c, const Field& out) {
                                      return crosswind::flow::detail::convective_term_kernel<decltype(c)::value>(
                                          grid, scheme, vel.u, vel.v, vel.w, out);
                                    }),
            0);
}

// The launch is not the convective term's own: the viscous term's kernels are in flux form
// too (they run computing each stress from both sides, as measured faster).
TEST(FluxOnceViscous, ViscousTermIsTheSameToTheBit) {
  const Grid grid = tiled_grid();
  std::mt19937 rng(11);
  const Set vel = random_velocity(grid, rng);
  const Field nu_t = crosswind::grid::make_field<crosswind::grid::Cell>(grid, "test::nu_t");
  randomise(nu_t, rng, 0.0, 0.2);
  EXPECT_EQ(flux_once_against_twice(grid,
                                    [&](auto c, const Field& out) {
                                      return crosswind::flow::detail::viscous_term_kernel<decltype(c)::value>(
                                          grid, 1.0e-2, nu_t, vel.u, vel.v, vel.w, out);
                                    }),
            0);
}

// The public convective_term takes the flux-once launch for the four-point schemes: its
// result is the per-point launch's too.
TEST(FluxOnceConvectiveTerm, PublicCallMatchesThePerPointLaunch) {
  const Grid grid = tiled_grid();
  std::mt19937 rng(13);
  const Set vel = random_velocity(grid, rng);
  const cv::KawamuraKuwahara3 scheme;
  const Set out(grid, "test::out"), ref(grid, "test::ref");
  for (const Field* f : {&out.u, &out.v, &out.w, &ref.u, &ref.v, &ref.w}) Kokkos::deep_copy(*f, 0.0);
  crosswind::flow::convective_term(grid, scheme, vel.u, vel.v, vel.w, out.u, out.v, out.w);
  const Kokkos::DefaultExecutionSpace exec;
  crosswind::detail::for_each_face_point(
      "test::per_point", exec, {grid.cells(0), grid.cells(1), grid.cells(2)},
      crosswind::flow::detail::convective_term_kernel<0>(grid, scheme, vel.u, vel.v, vel.w, ref.u),
      crosswind::flow::detail::convective_term_kernel<1>(grid, scheme, vel.u, vel.v, vel.w, ref.v),
      crosswind::flow::detail::convective_term_kernel<2>(grid, scheme, vel.u, vel.v, vel.w, ref.w));
  exec.fence();
  EXPECT_EQ(differing(out.u, ref.u) + differing(out.v, ref.v) + differing(out.w, ref.w), 0);
}

} // namespace
