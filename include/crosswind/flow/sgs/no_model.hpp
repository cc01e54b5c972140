#pragma once
/// \file no_model.hpp
/// \brief No SGS model: ν_t = 0 (direct simulation, or implicit LES through the scheme).

#include <crosswind/flow/sgs/sgs_contract.hpp>

namespace crosswind::flow::sgs {

struct NoModel {
  static constexpr const char* name = "none";
  static constexpr bool needs_wall_distance = false;

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar nu_t(const CellState<Scalar>&) const {
    return Scalar(0);
  }
};

} // namespace crosswind::flow::sgs
