// Must not compile: a tire model without evaluate(...).
// The checker's static_assert has to name the missing member.
#include <crosswind/vehicle/tire/tire_contract.hpp>

struct TireModelWithoutEvaluate {
  static constexpr const char* name = "without_evaluate";
};

void check() { (void)crosswind::vehicle::tire::check_valid_tire_model<TireModelWithoutEvaluate>(); }
