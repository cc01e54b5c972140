#pragma once
// Helpers of the aero tests: a band whose plateau holds the whole body (and the shared helpers).

#include <test_support.hpp>

#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::aero::test {

using crosswind::test::contains;
using crosswind::test::error_of;
using crosswind::test::TempFile;

/// The paper's wind over 1 km from X = 0: a body near X = 500 m is wholly in the plateau.
inline wind::CrosswindBand plateau_band() {
  wind::CrosswindBandParams b;
  b.x_start = 0.0;
  b.width = 1000.0;
  return wind::CrosswindBand(b);
}

} // namespace crosswind::aero::test
