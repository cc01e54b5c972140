// The lid-driven cavity at Re = 100 on 32², the set-up and tolerance (0.02 of the lid
// speed) of the 128² cases (cavity_fixture.hpp), in the default suite: a regression check
// of the walls, the moving lid and the steady state (measured 0.002 in u, 0.008 in v).

#include "cavity_fixture.hpp"

using crosswind::test::cavity::check_cavity;

TEST(LidDrivenCavityCoarse, Re100Against32Ghia) { check_cavity(100, 32, 40.0); }
