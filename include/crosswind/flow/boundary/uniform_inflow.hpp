#pragma once
/// \file uniform_inflow.hpp
/// \brief The simplest inflow: one constant velocity per face (inflow_contract.hpp).

#include <array>

#include <Kokkos_Core.hpp>

#include <crosswind/flow/boundary/inflow_contract.hpp>

namespace crosswind::flow {

/// \brief A constant velocity on each Dirichlet face, the same at every point and time.
struct UniformInflow {
  double value[6][3] = {};  ///< value[face][component] [m/s]

  /// The same velocity on all six faces.
  static UniformInflow everywhere(const std::array<double, 3>& velocity) {
    UniformInflow in;
    for (auto& face : in.value)
      for (int c = 0; c < 3; ++c) face[c] = velocity[static_cast<std::size_t>(c)];
    return in;
  }

  KOKKOS_INLINE_FUNCTION double velocity(int face, int component, double, double, double, double) const {
    return value[face][component];
  }
};

static_assert(check_valid_inflow<UniformInflow>());

} // namespace crosswind::flow
