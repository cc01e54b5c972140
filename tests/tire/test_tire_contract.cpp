// Every member of the tire family meets the contract of tire_contract.hpp: the checker
// accepts it, lifted wheels give no force, right tires mirror left ones exactly, and the
// sign conventions hold in the linear range.
#include <crosswind/vehicle/tire.hpp>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tire_test_support.hpp"

namespace tire = crosswind::vehicle::tire;

namespace {

// Types that miss one member each: the trait must say no (compile-fail tests of the
// static_assert messages live with the packaging tests).
struct NoEvaluate {
  static constexpr const char* name = "none";
};
struct WrongReturn {
  static constexpr const char* name = "wrong";
  double evaluate(double, double, tire::Side) const noexcept { return 0; }
};
struct Throwing {
  static constexpr const char* name = "throwing";
  tire::TireForces evaluate(double, double, tire::Side) const { return {}; }
};
struct NonConst {
  static constexpr const char* name = "nonconst";
  tire::TireForces evaluate(double, double, tire::Side) noexcept { return {}; }
};
struct NoName {
  tire::TireForces evaluate(double, double, tire::Side) const noexcept { return {}; }
};
struct MemberName {
  const char* name = "member";
  tire::TireForces evaluate(double, double, tire::Side) const noexcept { return {}; }
};
struct Minimal {
  static constexpr const char* name = "minimal";
  tire::TireForces evaluate(double, double, tire::Side) const noexcept { return {}; }
};

static_assert(tire::is_tire_model_v<tire::Linear>);
static_assert(tire::is_tire_model_v<tire::MagicFormula>);
static_assert(tire::is_tire_model_v<tire::Table>);
static_assert(tire::is_tire_model_v<Minimal>);
static_assert(!tire::is_tire_model_v<int>);
static_assert(!tire::is_tire_model_v<NoEvaluate>);
static_assert(!tire::is_tire_model_v<WrongReturn>);
static_assert(!tire::is_tire_model_v<Throwing>);
static_assert(!tire::is_tire_model_v<NonConst>);
static_assert(!tire::is_tire_model_v<NoName>);
static_assert(!tire::is_tire_model_v<MemberName>);

template <class T>
T make_model();
template <>
tire::Linear make_model<tire::Linear>() { return tire::Linear{}; }
template <>
tire::MagicFormula make_model<tire::MagicFormula>() { return tire::MagicFormula{}; }
template <>
tire::Table make_model<tire::Table>() { return tire::Table::from_csv(crosswind::test::shipped_table_csv()); }

template <class T>
std::string expected_name();
template <>
std::string expected_name<tire::Linear>() { return "linear"; }
template <>
std::string expected_name<tire::MagicFormula>() { return "magic_formula"; }
template <>
std::string expected_name<tire::Table>() { return "table"; }

template <class T>
class TireContract : public ::testing::Test {
protected:
  TireContract() : model(make_model<T>()) {}
  T model;
};

using Members = ::testing::Types<tire::Linear, tire::MagicFormula, tire::Table>;
TYPED_TEST_SUITE(TireContract, Members);

constexpr double loads[] = {1000.0, 8000.0, 17500.0, 35000.0, 52000.0};
constexpr double slips[] = {-0.4, -0.1, -0.02, -0.0031, 0.0, 0.0017, 0.01, 0.05, 0.2, 0.45};

} // namespace

TYPED_TEST(TireContract, CheckerAcceptsItAndNameIsStable) {
  tire::check_valid_tire_model<TypeParam>();
  constexpr const char* n = TypeParam::name; // usable in constant expressions
  EXPECT_EQ(std::string(n), expected_name<TypeParam>());
}

TYPED_TEST(TireContract, LiftedWheelGivesNoForce) {
  for (double Fz : {0.0, -0.0, -1.0, -25000.0})
    for (double a : slips)
      for (auto side : {tire::Side::left, tire::Side::right}) {
        const tire::TireForces f = this->model.evaluate(Fz, a, side);
        EXPECT_EQ(f.Fy, 0.0) << "Fz " << Fz << " alpha " << a;
        EXPECT_EQ(f.Mz, 0.0) << "Fz " << Fz << " alpha " << a;
      }
}

TYPED_TEST(TireContract, RightTireIsTheMirrorOfTheLeft) {
  // The mirror is implemented by flipping signs, which is exact in floating point: equality.
  for (double Fz : loads)
    for (double a : slips) {
      const tire::TireForces left = this->model.evaluate(Fz, -a, tire::Side::left);
      const tire::TireForces right = this->model.evaluate(Fz, a, tire::Side::right);
      EXPECT_EQ(right.Fy, -left.Fy) << "Fz " << Fz << " alpha " << a;
      EXPECT_EQ(right.Mz, -left.Mz) << "Fz " << Fz << " alpha " << a;
    }
}

TYPED_TEST(TireContract, AxleAtZeroSlipWithEqualLoadsHasNoNetForceOrTorque) {
  // Ply steer and conicity (the PAC shifts give |Fy| of some 600 N per tire at zero slip)
  // must cancel between the two sides; the sums must vanish to round-off of that size.
  for (double Fz : loads) {
    const tire::TireForces l = this->model.evaluate(Fz, 0.0, tire::Side::left);
    const tire::TireForces r = this->model.evaluate(Fz, 0.0, tire::Side::right);
    EXPECT_NEAR(l.Fy + r.Fy, 0.0, 1e-12 * (1.0 + std::abs(l.Fy))) << "Fz " << Fz;
    EXPECT_NEAR(l.Mz + r.Mz, 0.0, 1e-12 * (1.0 + std::abs(l.Mz))) << "Fz " << Fz;
  }
}

TYPED_TEST(TireContract, SignsInTheLinearRange) {
  // Axle-averaged slopes (left at +a minus left at -a) remove the zero-slip offsets. With
  // a = 0.005 rad the curvature of the Magic Formula changes the secant by < 1 %, and the
  // table is linear between its nodes at 0 and ±0.005: 1 % covers all three.
  const double a = 0.005;
  for (double Fz : {8000.0, 17500.0, 35000.0}) {
    const tire::TireForces p = this->model.evaluate(Fz, a, tire::Side::left);
    const tire::TireForces m = this->model.evaluate(Fz, -a, tire::Side::left);
    const double C = (p.Fy - m.Fy) / (2 * a);
    EXPECT_GT(C, 0.0) << "Fz " << Fz;
    EXPECT_NEAR(C, this->model.cornering_stiffness(Fz), 0.01 * C) << "Fz " << Fz;
    const double trail = -(p.Mz - m.Mz) / (p.Fy - m.Fy);
    EXPECT_GT(trail, 0.005) << "Fz " << Fz; // Mz ≈ −t_p·Fy with a trail of centimetres
    EXPECT_LT(trail, 0.08) << "Fz " << Fz;
    // A slip well inside the linear range, to the left: force to the left, torque clockwise.
    const tire::TireForces f = this->model.evaluate(Fz, 0.03, tire::Side::left);
    EXPECT_GT(f.Fy, 0.0);
    EXPECT_LT(f.Mz, 0.0);
  }
}

TYPED_TEST(TireContract, CopiesEvaluateTheSame) {
  const TypeParam copy = this->model;
  TypeParam assigned = make_model<TypeParam>();
  assigned = copy;
  for (double Fz : loads)
    for (double a : slips) {
      const auto x = this->model.evaluate(Fz, a, tire::Side::right);
      const auto y = assigned.evaluate(Fz, a, tire::Side::right);
      EXPECT_EQ(x.Fy, y.Fy);
      EXPECT_EQ(x.Mz, y.Mz);
    }
}

TYPED_TEST(TireContract, FiniteOverTheWholeOperatingRange) {
  // FZMIN..FZMAX of the data set, and slip up to 0.6 rad: no NaN, no overflow.
  for (double Fz = 1750.0; Fz <= 78750.0; Fz += 1250.0)
    for (double a = -0.6; a <= 0.6; a += 0.0125) {
      const auto f = this->model.evaluate(Fz, a, tire::Side::left);
      ASSERT_TRUE(std::isfinite(f.Fy) && std::isfinite(f.Mz)) << "Fz " << Fz << " alpha " << a;
    }
}
