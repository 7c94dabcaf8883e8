// libpam/mesh — rule names and violation records.
#include "mesh/violation.h"

namespace pam {

const char* rule_name(Rule rule) {
  switch (rule) {
    case Rule::None: return "PAM_RULE_NONE";
    case Rule::FaceDegree: return "PAM_RULE_FACE_DEGREE";
    case Rule::DegenerateFace: return "PAM_RULE_DEGENERATE_FACE";
    case Rule::OpenBoundary: return "PAM_RULE_OPEN_BOUNDARY";
    case Rule::NonManifoldEdge: return "PAM_RULE_NON_MANIFOLD_EDGE";
    case Rule::NonManifoldVertex: return "PAM_RULE_NON_MANIFOLD_VERTEX";
    case Rule::QuadNotInRing: return "PAM_RULE_QUAD_NOT_IN_RING";
    case Rule::TriangleNotInFan: return "PAM_RULE_TRIANGLE_NOT_IN_FAN";
    case Rule::QuadTriangleSpine: return "PAM_RULE_QUAD_TRIANGLE_SPINE";
    case Rule::RibAtPole: return "PAM_RULE_RIB_AT_POLE";
    case Rule::NotAlternating: return "PAM_RULE_NOT_ALTERNATING";
    case Rule::NonFinitePosition: return "PAM_RULE_NON_FINITE_POSITION";
    case Rule::IsolatedVertex: return "PAM_RULE_ISOLATED_VERTEX";
    case Rule::Empty: return "PAM_RULE_EMPTY";
    case Rule::UnlabelledEdge: return "PAM_RULE_UNLABELLED_EDGE";
  }
  return "PAM_RULE_UNKNOWN";
}

Violation make_violation(Rule rule, Element element, std::int64_t id0, std::int64_t id1,
                         std::string message) {
  Violation v;
  v.rule = rule;
  v.element = element;
  v.ids[0] = id0;
  v.ids[1] = id1;
  v.message = std::move(message);
  return v;
}

}  // namespace pam
