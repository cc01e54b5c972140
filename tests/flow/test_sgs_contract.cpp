// Every SGS model meets the contract; pointwise values on given cell states.
#include <cmath>

#include <crosswind/flow/sgs.hpp>

#include <gtest/gtest.h>

using namespace crosswind::flow::sgs;

namespace {
static_assert(check_valid_sgs_model<NoModel>());
static_assert(check_valid_sgs_model<Smagorinsky<>>());
static_assert(check_valid_sgs_model<Smagorinsky<VanDriest>>());
static_assert(check_valid_sgs_model<Wale>());
static_assert(check_valid_wall_damping<NoDamping>() && check_valid_wall_damping<VanDriest>());
static_assert(!NoModel::needs_wall_distance && !Smagorinsky<>::needs_wall_distance && !Wale::needs_wall_distance);
static_assert(Smagorinsky<VanDriest>::needs_wall_distance);
struct NotAModel {
  static constexpr const char* name = "x";
};
static_assert(!is_sgs_model_v<NotAModel> && !is_sgs_model_v<double>);

CellState<double> shear(double S, double y = 1e30, double u = 0.0) {
  CellState<double> s{};
  s.grad[0][1] = S;
  s.velocity[0] = u;
  s.delta = 0.1;
  s.wall_distance = y;
  return s;
}
} // namespace

TEST(SgsContract, NoModelIsZero) { EXPECT_EQ(NoModel{}.nu_t(shear(3.0)), 0.0); }

TEST(SgsContract, SmagorinskyOfPureShear) {
  EXPECT_NEAR(Smagorinsky<>{}.nu_t(shear(3.0)), 0.15 * 0.15 * 0.01 * 3.0, 1e-16);
  EXPECT_NEAR(Smagorinsky<>{}.nu_t(shear(-3.0)), 0.15 * 0.15 * 0.01 * 3.0, 1e-16);
}

TEST(SgsContract, VanDriestUsesTheLogLawAwayFromTheSublayer) {
  VanDriest vd;
  const double nu = vd.params.nu, ut = 0.5, y = 0.01;  // y+ = 333
  const double U = ut * (std::log(y * ut / nu) / 0.41 + 5.2);
  EXPECT_NEAR(vd.friction_velocity(U, y), ut, 1e-6 * ut);
  EXPECT_NEAR(vd.factor(shear(1.0, y, U)), 1.0 - std::exp(-y * ut / nu / 26.0), 1e-6);
}

// The far-field shortcut returns 1 only where the full law of the wall rounds to 1 too:
// the factor equals 1 - exp(-y+/A+) with the iterated u_tau, bit for bit, on both sides
// of the shortcut's threshold (sublayer y+ = 40 A+ = 1040) and far beyond it.
TEST(SgsContract, VanDriestFarFieldShortcutIsExact) {
  VanDriest vd;
  const double nu = vd.params.nu;
  for (double U : {0.3, 3.0, 30.0, 60.0})
    for (double ys : {900.0, 1000.0, 1039.0, 1041.0, 1100.0, 5000.0, 1e5}) {
      const double y = ys * ys * nu / U;  // sublayer estimate sqrt(U y / nu) = ys
      const double full = 1.0 - std::exp(-y * vd.friction_velocity(U, y) / nu / vd.params.a_plus);
      EXPECT_EQ(vd.factor(shear(1.0, y, U)), full) << "U " << U << " sublayer y+ " << ys;
    }
}

TEST(SgsContract, WaleIsZeroForPureShearAndPositiveWithRotation) {
  EXPECT_EQ(Wale{}.nu_t(shear(3.0)), 0.0);
  CellState<double> s = shear(0.0);
  s.grad[0][0] = 1.0, s.grad[1][1] = -1.0, s.grad[0][1] = -2.0, s.grad[1][0] = 2.0;
  EXPECT_GT(Wale{}.nu_t(s), 0.0);
}
