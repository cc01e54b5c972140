// The lid-driven cavity at 128², Re = 100 and 1000, against Ghia, Ghia & Shin (1982)
// (cavity_fixture.hpp). Label long: about 10 minutes each on the 2-core machine (the
// viscous limit holds Re = 100 at dt ≈ 4e-4, 40 000 steps to the steady state).

#include "cavity_fixture.hpp"

using crosswind::test::cavity::check_cavity;

TEST(LidDrivenCavity, Re100Against128Ghia) { check_cavity(100, 128, 40.0); }
TEST(LidDrivenCavity, Re1000Against128Ghia) { check_cavity(1000, 128, 120.0); }
