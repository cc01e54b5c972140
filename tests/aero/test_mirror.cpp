// Mirror symmetry of every provider: a wind blowing the other way, seen by a vehicle whose
// lateral kinematics are mirrored (Y, ψ, V, r → −), gives exactly the opposite loads.
#include <crosswind/aero.hpp>

#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "aero_test_support.hpp"

namespace aero = crosswind::aero;
using crosswind::AeroLoads;
using crosswind::BodyKinematics;
using crosswind::aero::test::TempFile;
using crosswind::wind::CrosswindBand;
using crosswind::wind::CrosswindBandParams;

namespace {

CrosswindBand band(double direction) {
  CrosswindBandParams b;
  b.x_start = 100.0;
  b.rise_length = 3.0;
  b.direction = direction;
  return CrosswindBand(b);
}

aero::QuasiSteadyParams params() {
  aero::QuasiSteadyParams p;
  p.x_moment_ref = -1.3;
  return p;
}

// One factory per member: make(direction) builds the provider for that wind direction.
template <class P>
struct Factory;

template <>
struct Factory<aero::QuasiSteady> {
  static aero::QuasiSteady make(double d) { return {params(), band(d)}; }
};
template <>
struct Factory<aero::QuasiSteadyFixedAttitude> {
  static aero::QuasiSteadyFixedAttitude make(double d) { return {params(), band(d), 30.0, 25.1}; }
};
template <>
struct Factory<aero::StripTheory> {
  static aero::StripTheory make(double d) { return {params(), band(d), aero::StripParams{}}; }
};
struct TabulatedStrip : aero::StripTheory {
  using aero::StripTheory::StripTheory;
};
template <>
struct Factory<TabulatedStrip> {
  static TabulatedStrip make(double d) {
    aero::StripParams s;
    s.distribution_file = CROSSWIND_TEST_DATA_DIR "/aero/strip_load_distribution_example.csv";
    return {params(), band(d), s};
  }
};
template <>
struct Factory<aero::Replay> {
  // The replayed series has no wind to mirror; its mirror is the series with Fw, Mw negated.
  static aero::Replay make(double d) {
    const TempFile file(d > 0 ? "plus" : "minus",
                        fmt::format("t,Fw,Mw\n0,{},{}\n1,{},{}\n3,{},{}\n", d * 0.0, d * 0.0, d * 1234.5,
                                    d * -321.25, d * 17.125, d * 99.5));
    return aero::Replay(file.path());
  }
};

template <class P>
class AeroMirror : public ::testing::Test {};

using Providers =
    ::testing::Types<aero::QuasiSteady, aero::QuasiSteadyFixedAttitude, aero::StripTheory, TabulatedStrip, aero::Replay>;
TYPED_TEST_SUITE(AeroMirror, Providers);

TYPED_TEST(AeroMirror, OppositeWindAndMirroredMotionGiveOppositeLoads) {
  const auto plus = Factory<TypeParam>::make(1.0);
  const auto minus = Factory<TypeParam>::make(-1.0);
  int loaded = 0;
  for (double t = 0.0; t < 5.0; t += 0.0625) {
    BodyKinematics k;
    k.t = t;
    k.X = 80.0 + 25.0 * t; // through the entry ramp, the plateau and the exit
    k.Y = 0.3 * t;
    k.psi = 0.02 * t;
    k.U = 25.1 - 0.1 * t;
    k.V = 0.4 * t;
    k.r = 0.01 * (t - 2.0);
    BodyKinematics m = k;
    m.Y = -k.Y;
    m.psi = -k.psi;
    m.V = -k.V;
    m.r = -k.r;
    const AeroLoads a = plus.evaluate(k);
    const AeroLoads b = minus.evaluate(m);
    EXPECT_EQ(a.Fw, -b.Fw) << t;
    EXPECT_EQ(a.Mw, -b.Mw) << t;
    EXPECT_EQ(a.beta, -b.beta) << t;
    EXPECT_EQ(a.Vcw, -b.Vcw) << t;
    EXPECT_EQ(a.VR, b.VR) << t;
    if (a.Fw != 0.0 && a.Mw != 0.0) ++loaded;
  }
  EXPECT_GT(loaded, 10); // the check saw real loads, not only zeros
}

} // namespace
