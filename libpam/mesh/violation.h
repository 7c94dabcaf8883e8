// libpam/mesh — the rules of Definition 1 (§3) and the record of a violation.
#pragma once

#include <cstdint>
#include <string>

namespace pam {

// Numbers equal pam_rule in pam.h.
enum class Rule : int {
  None = 0,
  FaceDegree = 1,
  DegenerateFace = 2,
  OpenBoundary = 3,
  NonManifoldEdge = 4,
  NonManifoldVertex = 5,
  QuadNotInRing = 6,
  TriangleNotInFan = 7,
  QuadTriangleSpine = 8,
  RibAtPole = 9,
  NotAlternating = 10,
  NonFinitePosition = 11,
  IsolatedVertex = 12,
  Empty = 13,
  UnlabelledEdge = 14,
};
enum class Element : int { None = 0, Vertex = 1, Edge = 2, Face = 3 };

struct Violation {
  Rule rule = Rule::None;
  Element element = Element::None;
  std::int64_t ids[2] = {-1, -1};
  std::string message;
  explicit operator bool() const { return rule != Rule::None; }
};

const char* rule_name(Rule rule);

// Builds a violation with a formatted message.
Violation make_violation(Rule rule, Element element, std::int64_t id0, std::int64_t id1,
                         std::string message);

}  // namespace pam
