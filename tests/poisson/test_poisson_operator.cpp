// Unit tests of the Poisson room: boundary validation, symmetry and null space of L, the
// projection identity D(u - G phi) = D u - L phi, the multigrid hierarchy.

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <test_support.hpp>

#include "poisson_fixtures.hpp"

using namespace crosswind;
using namespace crosswind::test::poisson;
using poisson::BoundaryKind;
using poisson::PoissonBoundary;

namespace {

Grid stretched_grid(bool px, bool py, bool pz) {
  return Grid({grid::Axis::clustered(0, 2, 12, 0.8, 1.2, 4, 0.2), grid::Axis::clustered(0, 1, 10, 0.3, 0.5, 3, 0.1),
               grid::Axis::uniform(0, 0.5, 8)},
              2, {px, py, pz});
}

PoissonBoundary mixed_boundary() {
  PoissonBoundary b;
  b.lo = {BoundaryKind::periodic, BoundaryKind::neumann, BoundaryKind::dirichlet};
  b.hi = {BoundaryKind::periodic, BoundaryKind::dirichlet, BoundaryKind::neumann};
  return b;
}

} // namespace

TEST(PoissonBoundary, PeriodicFacesMustMatchTheGrid) {
  const Grid grid = stretched_grid(true, false, false);
  PoissonBoundary b = mixed_boundary();
  b.hi[0] = BoundaryKind::neumann;
  const std::string message = test::error_of([&] { poisson::PoissonOperator<> op(grid, b); });
  EXPECT_TRUE(test::contains(message, "x faces are only one periodic")) << message;
  b = mixed_boundary();
  b.lo[1] = b.hi[1] = BoundaryKind::periodic;
  EXPECT_TRUE(test::contains(test::error_of([&] { poisson::PoissonOperator<> op(grid, b); }), "y axis is not periodic"));
  EXPECT_FALSE(mixed_boundary().singular());
  EXPECT_TRUE(PoissonBoundary::for_grid(grid).singular());
}

TEST(PoissonOperator, IsSymmetricInTheVolumeWeightedInnerProduct) {
  const Grid grid = stretched_grid(true, false, false);
  const poisson::PoissonOperator<> op(grid, mixed_boundary());
  const auto a = sample(grid, noise), b = sample(grid, [](double x, double y, double z) { return noise(z, x, y); });
  const auto la = sample(grid, [](double, double, double) { return 0.0; });
  const auto lb = sample(grid, [](double, double, double) { return 0.0; });
  const Kokkos::DefaultExecutionSpace exec;
  op.apply(exec, a, la);
  op.apply(exec, b, lb);
  const double ab = op.dot(exec, a, lb), ba = op.dot(exec, la, b);
  EXPECT_NEAR(ab, ba, 1e-12 * std::abs(ab));
  EXPECT_LT(op.dot(exec, a, la), 0.0);  // -L is positive definite with a Dirichlet face
}

TEST(PoissonOperator, ConstantsSpanTheNullSpaceOnlyWithoutDirichletFaces) {
  const Grid grid = stretched_grid(true, false, true);
  const auto one = sample(grid, [](double, double, double) { return 1.0; });
  const auto out = sample(grid, noise);
  const Kokkos::DefaultExecutionSpace exec;
  const poisson::PoissonOperator<> neumann(grid, PoissonBoundary::for_grid(grid));
  EXPECT_TRUE(neumann.singular());
  neumann.apply(exec, one, out);
  EXPECT_LT(max_abs(grid, out), 1e-10);
  const poisson::PoissonOperator<> outlet(grid, PoissonBoundary::for_grid(grid, BoundaryKind::dirichlet));
  outlet.apply(exec, one, out);
  EXPECT_GT(max_abs(grid, out), 1.0);
}

// to(i, j, k) -= s * from(i, j, k) over the policy's cells. A free function: CUDA allows no
// device lambda in a private member function such as GoogleTest's TestBody.
template <class Policy, class Field>
void subtract(const Policy& cells, double s, const Field& from, const Field& to) {
  Kokkos::parallel_for(
      "crosswind::test::poisson::subtract", cells,
      KOKKOS_LAMBDA(const int i, const int j, const int k) { to(i, j, k) -= s * from(i, j, k); });
}

TEST(PoissonOperator, ResidualIsRhsMinusL) {
  const Grid grid = stretched_grid(true, false, false);
  const poisson::PoissonOperator<> op(grid, mixed_boundary());
  const auto phi = sample(grid, noise), rhs = sample(grid, [](double x, double, double) { return x; });
  const auto lphi = sample(grid, noise), r = sample(grid, noise), expected = sample(grid, noise);
  const Kokkos::DefaultExecutionSpace exec;
  op.apply(exec, phi, lphi);
  op.residual(exec, rhs, phi, r);
  Kokkos::deep_copy(expected, rhs);
  subtract(op.interior(exec), 1.0, lphi, expected);
  EXPECT_LT(rms_difference(grid, r, expected, false), 1e-12 * max_abs(grid, lphi));
}

TEST(PoissonProjection, DivergenceOfTheCorrectionIsTheOperator) {
  // D(u - s G phi) = D u - s L phi to round-off, for every kind of boundary face.
  for (const bool periodic_x : {true, false}) {
    const Grid grid = stretched_grid(periodic_x, false, false);
    PoissonBoundary b = mixed_boundary();
    if (!periodic_x) b.lo[0] = BoundaryKind::dirichlet, b.hi[0] = BoundaryKind::neumann;
    const poisson::Projection<> projection(grid, b);
    auto u = grid::make_field<grid::FaceX>(grid, "test::u"), v = grid::make_field<grid::FaceY>(grid, "test::v"),
         w = grid::make_field<grid::FaceZ>(grid, "test::w");
    for (auto* f : {&u, &v, &w}) {
      auto h = Kokkos::create_mirror_view(*f);
      for (std::size_t k = 0; k < h.extent(2); ++k)
        for (std::size_t j = 0; j < h.extent(1); ++j)
          for (std::size_t i = 0; i < h.extent(0); ++i) h(i, j, k) = noise(0.1 * i, 0.2 * j + (f == &v), 0.3 * k + (f == &w));
      Kokkos::deep_copy(*f, h);
    }
    grid::LocalHalo<>(grid).exchange<grid::FaceX>(Kokkos::DefaultExecutionSpace(), u);
    const auto phi = sample(grid, noise);
    const auto div0 = sample(grid, noise), div1 = sample(grid, noise), lphi = sample(grid, noise);
    const Kokkos::DefaultExecutionSpace exec;
    const double s = 0.7;
    projection.divergence(exec, u, v, w, div0);
    projection.correct(exec, phi, s, u, v, w);
    projection.divergence(exec, u, v, w, div1);
    projection.op().apply(exec, phi, lphi);
    subtract(projection.op().interior(exec), s, lphi, div0);
    EXPECT_LT(rms_difference(grid, div1, div0, false), 1e-12 * max_abs(grid, lphi)) << "periodic x: " << periodic_x;
  }
}

TEST(PoissonMultigrid, SemiCoarsensTheFineAxesFirst) {
  // dz = dx / 8: z alone is halved while its cells are more than 1.5 times finer than those
  // of x and y, then all three, z collapsing to one cell, then x and y.
  const Grid grid({grid::Axis::uniform(0, 8, 16), grid::Axis::uniform(0, 8, 16), grid::Axis::uniform(0, 1, 16)}, 1,
                  {true, true, false});
  const poisson::MultigridPreconditioner<> mg(grid, PoissonBoundary::for_grid(grid));
  const std::vector<std::array<int, 3>> expected{{16, 16, 16}, {16, 16, 8}, {16, 16, 4}, {16, 16, 2},
                                                 {8, 8, 1},    {4, 4, 1},   {2, 2, 1}};
  ASSERT_EQ(mg.levels(), static_cast<int>(expected.size()));
  for (int l = 0; l < mg.levels(); ++l) EXPECT_EQ(mg.level_cells(l), expected[static_cast<std::size_t>(l)]) << "level " << l;
  // An isotropic grid is halved along all axes at once.
  const Grid cube({grid::Axis::uniform(0, 1, 8), grid::Axis::uniform(0, 1, 8), grid::Axis::uniform(0, 1, 8)}, 1,
                  {false, false, false});
  const poisson::MultigridPreconditioner<> mg_cube(cube, PoissonBoundary{});
  ASSERT_EQ(mg_cube.levels(), 3);
  EXPECT_EQ(mg_cube.level_cells(1), (std::array<int, 3>{4, 4, 4}));
}

TEST(PoissonMultigrid, AutomaticSmootherSolvesLinesAlongTheStronglyCoupledAxes) {
  // The grid of the test above: dz = dx / 8, so z is coupled 64 times more strongly than x
  // and y, 16 and 4 times on the next two levels (z halved alone), as strongly on the
  // fourth; then z is one cell between two walls (no coupling) and x, y are alike.
  const Grid grid({grid::Axis::uniform(0, 8, 16), grid::Axis::uniform(0, 8, 16), grid::Axis::uniform(0, 1, 16)}, 1,
                  {true, true, false});
  const poisson::MultigridPreconditioner<> mg(grid, PoissonBoundary::for_grid(grid));
  ASSERT_EQ(mg.levels(), 7);
  for (int l = 0; l < mg.levels(); ++l) {
    const std::array<bool, 3> expected{false, false, l < 3};
    EXPECT_EQ(mg.level_line_axes(l), expected) << "level " << l;
  }
  // The rule itself: d is a line axis when its largest coupling exceeds the ratio times the
  // smallest of another axis that has coupling.
  using poisson::line_axes;
  EXPECT_EQ(line_axes({1, 1, 1}, {1, 1, 1}, 2.25), (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(line_axes({2.2, 1, 1}, {2.2, 1, 1}, 2.25), (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(line_axes({2.3, 1, 1}, {2.3, 1, 1}, 2.25), (std::array<bool, 3>{true, false, false}));
  // Stretched along x alone (widths from h to 4h, the x coupling down to 1/16): where the
  // x cells are long, y and z are the strongly coupled axes, and x nowhere is.
  EXPECT_EQ(line_axes({1, 1, 1}, {1.0 / 16, 1, 1}, 2.25), (std::array<bool, 3>{false, true, true}));
  // Clustered along x (widths from h/4 to h): x is the strong axis where its cells are short.
  EXPECT_EQ(line_axes({16, 1, 1}, {1, 1, 1}, 2.25), (std::array<bool, 3>{true, false, false}));
  // z without coupling is compared against nothing, and compares nothing.
  EXPECT_EQ(line_axes({1, 1, 0}, {1, 1, 0}, 2.25), (std::array<bool, 3>{false, false, false}));
  // Line and point smoothers ignore the rule.
  poisson::MultigridParams line, point;
  line.smoother = poisson::Smoother::line;
  point.smoother = poisson::Smoother::point;
  const poisson::MultigridPreconditioner<> all(grid, PoissonBoundary::for_grid(grid), line);
  const poisson::MultigridPreconditioner<> none(grid, PoissonBoundary::for_grid(grid), point);
  for (int l = 0; l < mg.levels(); ++l) {
    EXPECT_EQ(all.level_line_axes(l), (std::array<bool, 3>{true, true, true})) << "level " << l;
    EXPECT_EQ(none.level_line_axes(l), (std::array<bool, 3>{false, false, false})) << "level " << l;
  }
}

TEST(PoissonConjugateGradient, ZeroRhsGivesZeroAtOnce) {
  const Grid grid = stretched_grid(true, false, false);
  const poisson::ConjugateGradient<> cg(grid, mixed_boundary());
  const auto rhs = sample(grid, [](double, double, double) { return 0.0; }), phi = sample(grid, noise);
  const auto status = cg.solve(rhs, phi);
  EXPECT_TRUE(status.converged);
  EXPECT_EQ(status.iterations, 0);
  EXPECT_EQ(max_abs(grid, phi), 0.0);
}

// A quasi-2-D channel (one periodic layer of 2 cells along z, Neumann walls): z collapses to
// one cell with x and y, and coarsening stops while two axes keep 2 cells, so that no line
// is left coupled along itself alone (singular with Neumann ends). The PCG then converges
// in as many iterations as on the square box, and stays finite.
TEST(PoissonMultigrid, ThinAxesCollapseWithoutSingularLines) {
  const Grid grid({grid::Axis::uniform(0, 2, 32), grid::Axis::uniform(0, 1, 16), grid::Axis::uniform(0, 0.125, 2)}, 1,
                  {false, false, true});
  const auto boundary = PoissonBoundary::for_grid(grid);
  const poisson::MultigridPreconditioner<> mg(grid, boundary);
  const std::vector<std::array<int, 3>> expected{{32, 16, 2}, {16, 8, 1}, {8, 4, 1}, {4, 2, 1}, {2, 2, 1}};
  ASSERT_EQ(mg.levels(), static_cast<int>(expected.size()));
  for (int l = 0; l < mg.levels(); ++l) EXPECT_EQ(mg.level_cells(l), expected[static_cast<std::size_t>(l)]) << "level " << l;
  poisson::SolverParams params;
  params.relative_tolerance = 1e-10;
  poisson::ConjugateGradient<> cg(grid, boundary, params);
  const auto rhs = sample(grid, [](double x, double y, double) { return std::cos(3.1 * x) * std::sin(2.3 * y + 0.2); });
  auto phi = grid::make_field<grid::Cell>(grid, "test::phi");
  const auto st = cg.solve(Kokkos::DefaultExecutionSpace(), rhs, phi);
  EXPECT_TRUE(st.converged);
  EXPECT_TRUE(std::isfinite(st.relative_residual));
  EXPECT_LE(st.iterations, 8);
}

TEST(PoissonMultigrid, PointSweepIsTheRedBlackGaussSeidelSweep) {
  // The smoother's sweep (on the host one pass over memory, slab by slab; on a device two
  // half-sweeps) against a plain red-black Gauss-Seidel written here: colour c's cells
  // (i + j + k + c + g even, array indices) all updated from the same stencil, then the
  // other colour, periodic ghosts filled before each. The arithmetic per cell is the same,
  // so the two agree to the bit, on even and odd boxes, with one plane, and in reverse.
  struct Case {
    std::array<int, 3> n;
    std::array<bool, 3> periodic;
  };
  const std::vector<Case> cases{{{16, 12, 8}, {true, true, true}},  {{13, 9, 7}, {true, true, true}},
                                {{13, 9, 7}, {true, false, false}}, {{40, 20, 1}, {false, true, false}},
                                {{20, 10, 3}, {false, false, true}}, {{9, 11, 15}, {false, false, false}}};
  poisson::MultigridParams params;
  params.smoother = poisson::Smoother::point;
  for (const Case& c : cases) {
    const std::array<grid::Axis, 3> axes{grid::Axis::clustered(0, 2, c.n[0], 0.8, 1.2, 4, 0.2),
                                         grid::Axis::uniform(0, 1, c.n[1]), grid::Axis::uniform(0, 0.5, c.n[2])};
    const Grid grid(axes, 1, c.periodic);
    const grid::RectilinearGrid<Kokkos::HostSpace> host_grid(axes, 1, c.periodic);
    const PoissonBoundary boundary = PoissonBoundary::for_grid(grid, BoundaryKind::dirichlet);
    const poisson::MultigridPreconditioner<> mg(grid, boundary, params);
    const poisson::PoissonOperator<Kokkos::HostSpace> host_op(host_grid, boundary);
    const auto st = host_op.stencil();
    for (const bool reverse : {false, true}) {
      const Field b = sample(grid, [](double x, double y, double z) { return std::sin(3 * x + y) - z * z; });
      const Field x = sample(grid, [](double x, double y, double z) { return std::cos(x - 2 * y) + z; });
      // Copies of their own (a mirror "view" of a host field would be the field itself).
      auto bh = Kokkos::create_mirror(b);
      auto xh = Kokkos::create_mirror(x);
      Kokkos::deep_copy(bh, b);
      Kokkos::deep_copy(xh, x);
      const int sweeps = 2;
      mg.smooth(Kokkos::DefaultExecutionSpace(), 0, b, x, sweeps, reverse);
      const int g = st.g;
      for (int s = 0; s < sweeps; ++s)
        for (int h = 0; h < 2; ++h) {
          const int colour = reverse ? 1 - h : h;
          host_op.fill_ghosts(Kokkos::DefaultHostExecutionSpace(), xh);
          for (int k = g; k < g + c.n[2]; ++k)
            for (int j = g; j < g + c.n[1]; ++j)
              for (int i = g; i < g + c.n[0]; ++i)
                if ((i + j + k + colour + g) % 2 == 0)
                  xh(i, j, k) = (st.off_diagonal(xh, i, j, k) - bh(i, j, k)) / st.diagonal(i, j, k);
        }
      const auto result = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
      int differing = 0;
      for (int k = g; k < g + c.n[2]; ++k)
        for (int j = g; j < g + c.n[1]; ++j)
          for (int i = g; i < g + c.n[0]; ++i) differing += result(i, j, k) != xh(i, j, k) ? 1 : 0;
      EXPECT_EQ(differing, 0) << c.n[0] << "x" << c.n[1] << "x" << c.n[2] << " periodic " << c.periodic[0]
                              << c.periodic[1] << c.periodic[2] << (reverse ? " reverse" : "");
    }
  }
}
