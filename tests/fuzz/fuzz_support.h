// tests/fuzz — what the harnesses share: a front-to-back byte reader (so the
// seed generator can write inputs that mean something), a snapshot of a
// mesh as the C ABI shows it (positions bit for bit, faces, edges with their
// labels, journal counters) and a private scratch folder.
//
// A broken invariant calls fuzz_fail, which prints it and aborts: libFuzzer
// records the input as a crash.
#pragma once

#include "pam.h"

#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace fuzz {

[[noreturn]] inline void fuzz_fail(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
  std::abort();
}

// Reads little-endian integers from the front; past the end every read
// gives 0 and `done()` is true.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  bool done() const { return at_ >= n_; }
  std::uint8_t u8() { return at_ < n_ ? p_[at_++] : 0; }
  std::uint16_t u16() { return std::uint16_t(u8() | (u8() << 8)); }
  std::uint32_t u32() { return std::uint32_t(u16()) | (std::uint32_t(u16()) << 16); }
  // A value in [0, n) from the next 16 bits (n > 0).
  std::uint32_t below(std::uint32_t n) { return u16() % n; }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t at_ = 0;
};

// A mesh as a client sees it. Positions are compared as bits (NaN, -0).
struct State {
  std::vector<double> positions;
  std::vector<std::uint32_t> sizes, indices, edges;
  std::vector<std::uint8_t> kinds;
  pam_journal_info journal{};

  bool same_mesh(const State& o) const {
    return positions.size() == o.positions.size() &&
           (positions.empty() || std::memcmp(positions.data(), o.positions.data(),
                                             positions.size() * sizeof(double)) == 0) &&
           sizes == o.sizes && indices == o.indices && edges == o.edges && kinds == o.kinds;
  }
  bool same_journal(const State& o) const {
    return journal.undo_steps == o.journal.undo_steps &&
           journal.redo_steps == o.journal.redo_steps && journal.bytes == o.journal.bytes &&
           journal.budget_bytes == o.journal.budget_bytes &&
           journal.group_depth == o.journal.group_depth;
  }
};

inline void must(pam_status s, const char* what) {
  if (s != PAM_OK)
    fuzz_fail(std::string(what) + " failed: " + pam_status_name(s) + ": " +
              pam_last_error_message());
}

inline State state_of(const pam_mesh* m) {
  State st;
  size_t nv = 0, nf = 0, ni = 0, ne = 0;
  must(pam_mesh_get_positions(nullptr, 0, &nv, m), "pam_mesh_get_positions (query)");
  st.positions.resize(3 * nv);
  must(pam_mesh_get_positions(st.positions.data(), nv, &nv, m), "pam_mesh_get_positions");
  must(pam_mesh_get_faces(nullptr, 0, nullptr, 0, &nf, &ni, m), "pam_mesh_get_faces (query)");
  st.sizes.resize(nf);
  st.indices.resize(ni);
  must(pam_mesh_get_faces(st.sizes.data(), nf, st.indices.data(), ni, &nf, &ni, m),
       "pam_mesh_get_faces");
  must(pam_mesh_get_edges(nullptr, nullptr, 0, &ne, m), "pam_mesh_get_edges (query)");
  st.edges.resize(2 * ne);
  st.kinds.resize(ne);
  must(pam_mesh_get_edges(st.edges.data(), st.kinds.data(), ne, &ne, m), "pam_mesh_get_edges");
  st.journal.struct_size = sizeof st.journal;
  must(pam_journal_get_info(&st.journal, m), "pam_journal_get_info");
  return st;
}

// A folder of this process's own, made once, reused, and removed at exit.
// Its name lives in a plain array: the exit handler runs after the
// destructors of function-local statics made later than its registration.
inline const std::string& scratch_dir() {
  static char name[4096];
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    const std::string t = std::string(base && *base ? base : "/tmp") + "/pamesh-fuzz-XXXXXX";
    if (t.size() >= sizeof name) fuzz_fail("TMPDIR is too long");
    std::memcpy(name, t.c_str(), t.size() + 1);
    if (!mkdtemp(name)) fuzz_fail("cannot create a scratch folder");
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(name, ec);
    });
    return std::string(name);
  }();
  return dir;
}

}  // namespace fuzz
