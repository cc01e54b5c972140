// Every convection scheme meets the contract; face values of each member on small stencils.
#include <crosswind/flow/convection.hpp>

#include <crosswind/grid/staggered_fields.hpp>

#include <gtest/gtest.h>
#include <test_support.hpp>

using namespace crosswind::flow::convection;

namespace {

using Paper = Blended<Central2, Upwind1>;
using PaperZoned = Zoned<KawamuraKuwahara3, Paper>;

static_assert(check_valid_convection_scheme<Central2>());
static_assert(check_valid_convection_scheme<Upwind1>());
static_assert(check_valid_convection_scheme<Paper>());
static_assert(check_valid_convection_scheme<KawamuraKuwahara3>());
static_assert(check_valid_convection_scheme<PaperZoned>());
static_assert(is_convection_scheme_v<Central2> && is_convection_scheme_v<Upwind1> && is_convection_scheme_v<Paper> &&
              is_convection_scheme_v<KawamuraKuwahara3> && is_convection_scheme_v<PaperZoned>);
static_assert(Central2::stencil_half_width == 1 && Upwind1::stencil_half_width == 1);
static_assert(KawamuraKuwahara3::stencil_half_width == 2);
static_assert(Paper::stencil_half_width == 1 && PaperZoned::stencil_half_width == 2);

struct NotAScheme {
  static constexpr int stencil_half_width = 1;
};
struct ZeroWidth {
  static constexpr int stencil_half_width = 0;
  static constexpr const char* name = "zero";
  double face_value(const FaceStencil<double>&) const { return 0; }
};
static_assert(!is_convection_scheme_v<NotAScheme>);
static_assert(!is_convection_scheme_v<ZeroWidth>);
static_assert(!is_convection_scheme_v<int>);

FaceStencil<double> stencil(double a, std::array<double, 4> q, std::array<double, 4> x, double xf) {
  FaceStencil<double> s{};
  s.t = (xf - x[1]) / (x[2] - x[1]);
  s.a = a;
  for (int m = 0; m < 4; ++m) {
    s.q[m] = q[m];
    s.x[m] = x[m];
  }
  s.xf = xf;
  return s;
}

} // namespace

TEST(ConvectionContract, NamesAreTheCaseFileValues) {
  EXPECT_STREQ(Central2::name, "central2");
  EXPECT_STREQ(Upwind1::name, "upwind1");
  EXPECT_STREQ(Paper::name, "blended");
  EXPECT_STREQ(KawamuraKuwahara3::name, "kawamura_kuwahara3");
  EXPECT_STREQ(PaperZoned::name, "zoned");
}

TEST(ConvectionContract, Central2InterpolatesLinearlyOnAStretchedStencil) {
  const auto s = stencil(1.0, {0, 2.0, 5.0, 0}, {0, 1.0, 1.5, 0}, 1.1);
  EXPECT_NEAR(Central2{}.face_value(s), 2.0 + 3.0 * 0.2, 1e-15);
}

TEST(ConvectionContract, Upwind1TakesTheUpstreamPoint) {
  EXPECT_EQ(Upwind1{}.face_value(stencil(+1.0, {0, 2.0, 5.0, 0}, {0, 1, 2, 3}, 1.5)), 2.0);
  EXPECT_EQ(Upwind1{}.face_value(stencil(-1.0, {0, 2.0, 5.0, 0}, {0, 1, 2, 3}, 1.5)), 5.0);
}

TEST(ConvectionContract, BlendedMixesWithTheRuntimeShare) {
  const auto s = stencil(1.0, {0, 2.0, 5.0, 0}, {0, 1, 2, 3}, 1.5);
  EXPECT_NEAR(Paper{}.face_value(s), 0.95 * 3.5 + 0.05 * 2.0, 1e-15);
  EXPECT_NEAR(Paper(0.5).face_value(s), 0.5 * 3.5 + 0.5 * 2.0, 1e-15);
}

TEST(ConvectionContract, KawamuraKuwaharaOnAUniformStencilIsTheClassicalFormula) {
  const std::array<double, 4> q = {0.3, -1.2, 2.5, 0.7}, x = {-1.5, -0.5, 0.5, 1.5};
  const double plus = (-2 * q[0] + 8 * q[1] - q[2] + q[3]) / 6;
  const double minus = (q[0] - q[1] + 8 * q[2] - 2 * q[3]) / 6;
  EXPECT_NEAR(KawamuraKuwahara3{}.face_value(stencil(+1.0, q, x, 0.0)), plus, 1e-14);
  EXPECT_NEAR(KawamuraKuwahara3{}.face_value(stencil(-1.0, q, x, 0.0)), minus, 1e-14);
  // Scaled and shifted grid: same weights.
  const std::array<double, 4> x2 = {10 - 0.3, 10 - 0.1, 10 + 0.1, 10 + 0.3};
  EXPECT_NEAR(KawamuraKuwahara3{}.face_value(stencil(+2.0, q, x2, 10.0)), plus, 1e-12);
}

TEST(ConvectionContract, KawamuraKuwaharaIsExactForLinearDataOnAStretchedStencil) {
  // For linear data p is the line, p'' and the third divided difference vanish.
  const std::array<double, 4> x = {0.0, 0.7, 1.1, 1.9};
  auto lin = [](double t) { return 3.0 - 2.0 * t; };
  const double xf = 0.9;
  EXPECT_NEAR(KawamuraKuwahara3{}.face_value(stencil(1.0, {lin(x[0]), lin(x[1]), lin(x[2]), lin(x[3])}, x, xf)),
              lin(xf), 1e-13);
}

TEST(ConvectionContract, ZonedSwitchesOnTheFacePosition) {
  Box box;
  box.lo[0] = 0.0;
  box.hi[0] = 1.0;
  box.lo[1] = box.lo[2] = -1.0;
  box.hi[1] = box.hi[2] = 1.0;
  const Zoned<Upwind1, Central2> z(box);
  auto s = stencil(1.0, {0, 2.0, 5.0, 0}, {0, 1, 2, 3}, 1.5);
  s.position[0] = 0.5;
  s.position[1] = s.position[2] = 0.0;
  EXPECT_EQ(z.face_value(s), 2.0);
  s.position[0] = 1.5;
  EXPECT_EQ(z.face_value(s), 3.5);
}

TEST(ConvectionContract, KernelRefusesAGridWithTooFewGhosts) {
  using namespace crosswind::grid;
  const RectilinearGrid<> grid({Axis::uniform(0, 1, 4), Axis::uniform(0, 1, 4), Axis::uniform(0, 1, 4)}, 1,
                               {true, true, true});
  auto u = make_field<FaceX>(grid, "test::u");
  auto v = make_field<FaceY>(grid, "test::v");
  auto w = make_field<FaceZ>(grid, "test::w");
  const std::string msg = crosswind::test::error_of(
      [&] { crosswind::flow::convective_term(grid, KawamuraKuwahara3{}, u, v, w, u, v, w); });
  EXPECT_TRUE(crosswind::test::contains(msg, "kawamura_kuwahara3")) << msg;
  EXPECT_TRUE(crosswind::test::contains(msg, "2 ghost layers")) << msg;
}
