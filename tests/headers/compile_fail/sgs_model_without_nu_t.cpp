// Must not compile: an SGS model without nu_t(const CellState<double>&).
// The checker's static_assert has to name the missing member.
#include <crosswind/flow/sgs/sgs_contract.hpp>

struct ModelWithoutNuT {
  static constexpr const char* name = "without_nu_t";
  static constexpr bool needs_wall_distance = false;
};

void check() { (void)crosswind::flow::sgs::check_valid_sgs_model<ModelWithoutNuT>(); }
