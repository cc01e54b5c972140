#pragma once
/// \file flow_case_inflow.hpp
/// \brief The inflow of a flow case file (`[inflow] kind`): uniform per face, or the exact
/// Taylor–Green field, chosen at run time.
///
/// The one run-time switch of the case runner that sits inside a kernel: the boundary
/// kernels call `velocity` once per boundary point, a few thousand times per step against
/// the millions of interior-cell evaluations of the convection and SGS kernels, so the
/// branch costs nothing measurable there, and it saves compiling every solver type twice.

#include <Kokkos_Core.hpp>

#include <crosswind/flow/boundary/inflow_contract.hpp>
#include <crosswind/flow/boundary/uniform_inflow.hpp>
#include <crosswind/flow/taylor_green.hpp>

namespace crosswind::coupling {

/// The inflows a case file can name.
enum class InflowKind {
  uniform,       ///< boundary.<face>.velocity on each Dirichlet face
  taylor_green,  ///< the exact decaying Taylor–Green velocity (flow/taylor_green.hpp)
};

/// \brief Velocity of the Dirichlet faces of a case (inflow_contract.hpp).
struct FlowCaseInflow {
  InflowKind kind = InflowKind::uniform;
  flow::UniformInflow uniform{};  ///< used when kind is uniform
  flow::TaylorGreen taylor_green{};  ///< used when kind is taylor_green

  KOKKOS_INLINE_FUNCTION double velocity(int face, int c, double t, double x, double y, double z) const {
    if (kind == InflowKind::taylor_green) return taylor_green.velocity(face, c, t, x, y, z);
    return uniform.velocity(face, c, t, x, y, z);
  }
};

static_assert(flow::check_valid_inflow<FlowCaseInflow>());

} // namespace crosswind::coupling
