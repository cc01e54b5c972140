// Must not compile: a convection scheme without face_value(const FaceStencil<double>&).
// The checker's static_assert has to name the missing member.
#include <crosswind/flow/convection/convection_contract.hpp>

struct SchemeWithoutFaceValue {
  static constexpr int stencil_half_width = 1;
  static constexpr const char* name = "without_face_value";
};

void check() { (void)crosswind::flow::convection::check_valid_convection_scheme<SchemeWithoutFaceValue>(); }
