// cli/common.cpp — error printing and strict number parsing (see common.h).
#include "common.h"

#include <cctype>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace pamesh::cli {

namespace {

const char* element_name(pam_element e) {
  switch (e) {
    case PAM_ELEMENT_VERTEX: return "vertex";
    case PAM_ELEMENT_EDGE: return "edge";
    case PAM_ELEMENT_FACE: return "face";
    default: return "element";
  }
}

}  // namespace

void print_error(const std::string& context, pam_status status) {
  std::fprintf(stderr, "pamesh: %s: %s [%s]\n", context.c_str(), pam_last_error_message(),
               pam_status_name(status));
}

void print_violation(const pam_violation& v) {
  std::printf("not a PAM: %s", pam_rule_name(v.rule));
  if (v.element != PAM_ELEMENT_NONE && v.ids[0] >= 0) {
    std::printf(" (%s %" PRId64, element_name(v.element), v.ids[0]);
    if (v.ids[1] >= 0) std::printf(", %" PRId64, v.ids[1]);
    std::printf(")");
  }
  std::printf(": %s\n", v.message);
}

bool parse_u32(std::string_view s, std::uint32_t& out) {
  if (s.empty() || s.size() > 20) return false;
  for (const char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  const std::string text(s);
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno || *end || v > UINT32_MAX) return false;
  out = std::uint32_t(v);
  return true;
}

bool parse_finite(std::string_view s, double& out) {
  const std::string text(s);
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno == ERANGE || *end || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::string format_number(double value) {
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace pamesh::cli
