// tests/fuzz — one reader (PAMESH_FUZZ_FORMAT: obj, ply or off) on arbitrary
// bytes. The input is written to a file of that extension and read through
// read_polygons, as a user's file would be. Whatever the bytes, the reader
// must return arrays or throw IoError (naming the file): nothing else, no
// out-of-bounds access, no huge allocation (libFuzzer's malloc limit). When
// the file reads, the arrays are checked for consistency, fan-triangulated
// (as pam_triangles_read does) and built into a PAM; a PAM that builds is
// validated, saved in the same format and read back bit-identical.
#include "convert/triangle_topology.h"
#include "io/mesh_files.h"
#include "mesh/build_mesh.h"
#include "mesh/validate.h"

#include "fuzz_support.h"

#include <fstream>
#include <stdexcept>

using fuzz::fuzz_fail;

namespace {

const std::string& input_path() {
  static const std::string p = fuzz::scratch_dir() + "/input." PAMESH_FUZZ_FORMAT;
  return p;
}

void check_consistent(const pam::PolygonArrays& a) {
  if (a.positions.size() % 3 != 0) fuzz_fail("positions are not whole vertices");
  std::size_t total = 0;
  for (const std::uint32_t k : a.sizes) {
    if (k < 3) fuzz_fail("the reader returned a face of " + std::to_string(k) + " corners");
    total += k;
  }
  if (total != a.indices.size()) fuzz_fail("face sizes do not add up to the indices");
  for (const std::uint32_t i : a.indices)
    if (i >= a.positions.size() / 3) fuzz_fail("the reader returned an index out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  pam::PolygonArrays a;
  try {
    a = pam::read_polygons(input_path());
  } catch (const pam::IoError& e) {
    if (std::string(e.what()).find(input_path()) == std::string::npos)
      fuzz_fail("message without the path");
    return 0;
  }
  check_consistent(a);
  if (!a.sizes.empty()) {
    const pam::TriangleMesh t = pam::fan_triangulation(a);
    std::size_t expected = 0;
    for (const std::uint32_t k : a.sizes) expected += k - 2;
    if (std::size_t(t.triangles.rows()) != expected) fuzz_fail("fan triangulation lost triangles");
  }
  pam::Mesh m;
  try {
    m = pam::build_pam(a.positions, a.sizes, a.indices);
  } catch (const pam::NotPamError&) {
    return 0;
  } catch (const pam::AmbiguousLabellingError&) {
    return 0;
  } catch (const pam::NonFiniteError&) {
    return 0;
  }
  if (pam::validate(m)) fuzz_fail("build_pam returned a mesh that does not validate");
  pam::save_mesh(m, input_path());
  const pam::PolygonArrays back = pam::read_polygons(input_path());
  std::vector<std::uint32_t> sizes, indices;
  pam::face_arrays(m, sizes, indices);
  const std::vector<double> positions = pam::flat_positions(m);
  if (back.sizes != sizes || back.indices != indices || back.positions.size() != positions.size() ||
      std::memcmp(back.positions.data(), positions.data(), positions.size() * sizeof(double)) != 0)
    fuzz_fail("save then read is not bit-identical");
  return 0;
}
