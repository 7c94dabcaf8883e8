// cli/files.cpp — inputs and outputs of the commands (see files.h).
#include "files.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

namespace pamesh::cli {

namespace {

// Whether `path` names something other than a regular file or a folder
// (a device, a FIFO, /dev/stdout): written in place, never replaced.
bool is_special(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  return !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
         !std::filesystem::is_directory(st);
}

// A text file written beside its target and renamed over it once complete
// (the library's writers do the same), so a failure mid-way leaves any
// previous file intact and never a truncated one. A special file (a
// device, a FIFO) is written directly: renaming over it would replace it.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path)
      : path_(std::move(path)), partial_(is_special(path_) ? path_ : path_ + ".partial") {
    file_ = std::fopen(partial_.c_str(), "w");
    if (!file_)
      std::fprintf(stderr, "pamesh: cannot write '%s': %s\n", path_.c_str(), std::strerror(errno));
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (file_) std::fclose(file_);
    if (!committed_ && partial_ != path_) std::remove(partial_.c_str());
  }
  std::FILE* get() const { return file_; }
  // Closes and renames; prints and returns false on any write error.
  bool commit() {
    const bool ok = !std::ferror(file_);
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (!ok || closed != 0 ||
        (partial_ != path_ && std::rename(partial_.c_str(), path_.c_str()) != 0)) {
      std::fprintf(stderr, "pamesh: cannot write '%s': %s\n", path_.c_str(), std::strerror(errno));
      return false;
    }
    committed_ = true;
    return true;
  }

 private:
  std::string path_, partial_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace

pam_status make_creature(TriangleArrays& t, std::uint32_t legs, std::uint32_t resolution) {
  std::size_t nv = 0, nt = 0;
  pam_status st =
      pam_example_create_creature(nullptr, 0, &nv, nullptr, 0, &nt, nullptr, legs, resolution);
  if (st != PAM_OK) return st;
  t.positions.resize(3 * nv);
  t.triangles.resize(3 * nt);
  // Capacities count vertices and triangles, like every array call.
  st = pam_example_create_creature(t.positions.data(), nv, &nv, t.triangles.data(), nt, &nt,
                                   nullptr, legs, resolution);
  if (st == PAM_OK && (3 * nv != t.positions.size() || 3 * nt != t.triangles.size())) {
    // The example is deterministic; a changed count would be a library bug.
    std::fprintf(stderr, "pamesh: the creature changed size between two identical calls\n");
    return PAM_ERR_INTERNAL;
  }
  return st;
}

MeshPtr load_pam(const std::string& command, const std::string& file) {
  pam_mesh* raw = nullptr;
  pam_violation violation;
  pam_violation_init(&violation);
  const pam_status st = pam_mesh_create_from_file(&raw, &violation, file.c_str(), nullptr);
  MeshPtr mesh(raw);
  if (st == PAM_ERR_NOT_PAM || st == PAM_ERR_INVALID_MESH) {
    std::printf("%s: %s is ", command.c_str(), file.c_str());
    print_violation(violation);
    return nullptr;
  }
  if (st != PAM_OK) {
    print_error(command + ": cannot read " + file, st);
    return nullptr;
  }
  return mesh;
}

bool read_triangle_mesh(const std::string& command, const std::string& path, TriangleArrays& t) {
  std::size_t nv = 0, nt = 0;
  pam_status st = pam_triangles_read(nullptr, 0, &nv, nullptr, 0, &nt, path.c_str());
  if (st == PAM_OK) {
    t.positions.resize(3 * nv);
    t.triangles.resize(3 * nt);
    st = pam_triangles_read(t.positions.data(), nv, &nv, t.triangles.data(), nt, &nt, path.c_str());
  }
  if (st != PAM_OK) {
    // The library's message names the file.
    std::fprintf(stderr, "pamesh: %s: the source mesh: %s\n", command.c_str(),
                 pam_last_error_message());
    return false;
  }
  return true;
}

bool read_positions(const pam_mesh* mesh, std::vector<double>& out) {
  return fetch(
      out, 3,
      [&](double* b, std::size_t cap, std::size_t* n) {
        return pam_mesh_get_positions(b, cap, n, mesh);
      },
      "positions");
}

bool check_writable(const std::string& command, const std::string& path) {
  namespace fs = std::filesystem;
  auto refuse = [&](const std::string& why) {
    std::fprintf(stderr, "pamesh: %s: cannot write '%s': %s (nothing was done)\n", command.c_str(),
                 path.c_str(), why.c_str());
    return false;
  };
  std::error_code ec;
  if (fs::is_directory(path, ec)) return refuse("it is a directory");
  if (is_special(path)) return true;  // a device or FIFO: written in place, nothing to probe
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? std::string(".") : parent.string();
  // Creating a file is the only test that sees everything: permissions,
  // ACLs, a read-only mount, a missing folder or a file where a folder
  // should be. The probe is exclusive (mkstemp), so nothing is clobbered.
  std::string probe = (fs::path(folder) / ".pamesh-write-check-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    const int err = errno;
    return refuse("the folder '" + folder + "': " + std::strerror(err));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

bool write_triangle_obj(const TriangleArrays& t, const std::string& path, const char* comment) {
  AtomicFile out(path);
  std::FILE* f = out.get();
  if (!f) return false;
  std::fprintf(f, "# %s: %zu vertices, %zu triangles\n", comment, t.vertex_count(),
               t.triangle_count());
  for (std::size_t v = 0; v < t.vertex_count(); ++v)
    std::fprintf(f, "v %.17g %.17g %.17g\n", t.positions[3 * v], t.positions[3 * v + 1],
                 t.positions[3 * v + 2]);
  for (std::size_t i = 0; i < t.triangle_count(); ++i)
    std::fprintf(f, "f %u %u %u\n", t.triangles[3 * i] + 1, t.triangles[3 * i + 1] + 1,
                 t.triangles[3 * i + 2] + 1);
  return out.commit();
}

bool write_skeleton_obj(const pam_mesh* mesh, const std::string& path) {
  std::vector<double> nodes;
  std::vector<std::uint8_t> kinds;
  std::vector<std::uint32_t> arcs;
  if (!fetch(
          nodes, 3,
          [&](double* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_nodes(b, nullptr, cap, n, mesh);
          },
          "skeleton nodes") ||
      !fetch(
          kinds, 1,
          [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_nodes(nullptr, b, cap, n, mesh);
          },
          "skeleton node kinds") ||
      !fetch(
          arcs, 2,
          [&](std::uint32_t* b, std::size_t cap, std::size_t* n) {
            return pam_skeleton_get_arcs(b, cap, n, mesh);
          },
          "skeleton arcs"))
    return false;
  AtomicFile out(path);
  std::FILE* f = out.get();
  if (!f) return false;
  std::size_t by_kind[3] = {0, 0, 0};
  for (const std::uint8_t k : kinds)
    if (k < 3) ++by_kind[k];
  std::fprintf(f,
               "# pamesh line skeleton: %zu nodes (%zu poles, %zu loops, %zu junctions) as v, "
               "%zu arcs as l\n",
               kinds.size(), by_kind[PAM_NODE_POLE], by_kind[PAM_NODE_LOOP],
               by_kind[PAM_NODE_JUNCTION], arcs.size() / 2);
  for (std::size_t i = 0; i < nodes.size() / 3; ++i)
    std::fprintf(f, "v %.17g %.17g %.17g\n", nodes[3 * i], nodes[3 * i + 1], nodes[3 * i + 2]);
  for (std::size_t i = 0; i < arcs.size() / 2; ++i)
    std::fprintf(f, "l %u %u\n", arcs[2 * i] + 1, arcs[2 * i + 1] + 1);
  return out.commit();
}

bool write_outputs(const pam_mesh* mesh, const std::string& output, const std::string& skeleton,
                   const std::string& gltf) {
  bool ok = true;
  pam_status st = pam_mesh_save(mesh, output.c_str());
  if (st != PAM_OK) {
    print_error("cannot write " + output, st);
    ok = false;
  }
  if (!skeleton.empty() && !write_skeleton_obj(mesh, skeleton)) ok = false;
  if (!gltf.empty() && (st = pam_mesh_export_gltf(mesh, gltf.c_str(), nullptr)) != PAM_OK) {
    print_error("cannot write " + gltf, st);
    ok = false;
  }
  return ok;
}

}  // namespace pamesh::cli
