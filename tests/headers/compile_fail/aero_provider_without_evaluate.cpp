// Must not compile: an aero-force provider without evaluate(const BodyKinematics&).
// The checker's static_assert has to name the missing member.
#include <crosswind/aero/aero_contract.hpp>

struct ProviderWithoutEvaluate {
  static constexpr const char* name = "without_evaluate";
};

void check() { (void)crosswind::aero::check_valid_aero_provider<ProviderWithoutEvaluate>(); }
