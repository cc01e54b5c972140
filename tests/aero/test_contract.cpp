#include <crosswind/aero.hpp>

#include <gtest/gtest.h>

#include <cstring>

namespace aero = crosswind::aero;
using crosswind::AeroLoads;
using crosswind::BodyKinematics;

namespace {
struct MissingName {
  AeroLoads evaluate(const BodyKinematics&) const { return {}; }
};
struct WrongReturn {
  static constexpr const char* name = "wrong_return";
  double evaluate(const BodyKinematics&) const { return 0.0; }
};
struct NonConstEvaluate {
  static constexpr const char* name = "non_const";
  AeroLoads evaluate(const BodyKinematics&) { return {}; }
};
struct NameNotAString {
  static constexpr int name = 3;
  AeroLoads evaluate(const BodyKinematics&) const { return {}; }
};
} // namespace

TEST(AeroContract, EveryMemberMeetsIt) {
  static_assert(aero::is_aero_provider_v<aero::QuasiSteady>);
  static_assert(aero::is_aero_provider_v<aero::QuasiSteadyFixedAttitude>);
  static_assert(aero::is_aero_provider_v<aero::StripTheory>);
  static_assert(aero::is_aero_provider_v<aero::Replay>);
  EXPECT_TRUE(aero::check_valid_aero_provider<aero::QuasiSteady>());
  EXPECT_TRUE(aero::check_valid_aero_provider<aero::QuasiSteadyFixedAttitude>());
  EXPECT_TRUE(aero::check_valid_aero_provider<aero::StripTheory>());
  EXPECT_TRUE(aero::check_valid_aero_provider<aero::Replay>());
}

TEST(AeroContract, RejectsTypesMissingAMember) {
  static_assert(!aero::is_aero_provider_v<MissingName>);
  static_assert(!aero::is_aero_provider_v<WrongReturn>);
  static_assert(!aero::is_aero_provider_v<NonConstEvaluate>);
  static_assert(!aero::is_aero_provider_v<NameNotAString>);
  static_assert(!aero::is_aero_provider_v<int>);
  SUCCEED();
}

TEST(AeroContract, NamesAreTheCaseFileValues) {
  EXPECT_STREQ(aero::QuasiSteady::name, "quasi_steady");
  EXPECT_STREQ(aero::QuasiSteadyFixedAttitude::name, "quasi_steady_fixed_attitude");
  EXPECT_STREQ(aero::StripTheory::name, "strip_theory");
  EXPECT_STREQ(aero::Replay::name, "replay");
}
