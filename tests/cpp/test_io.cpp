// Tests of libpam/io: OBJ/PLY/OFF round trips of the Figure 4 fixtures,
// parsing of the formats' variants, error reporting, and the glTF export read
// back through tinygltf.
#include "io/gltf_export.h"
#include "io/mesh_files.h"
#include "mesh/build_mesh.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"

#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace pam;

// A fresh folder under the system temp dir, removed with its contents.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("pamesh-io-") + (info ? info->name() : "test") + "-" +
                       std::to_string(rd()) + std::to_string(rd());
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = fs::temp_directory_path() / name;
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  ASSERT_TRUE(out.good()) << path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The message of the IoError `f` throws ("" and a test failure if none).
std::string io_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected IoError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected IoError, nothing was thrown";
  return "";
}

// The violation of the NotPamError `f` throws.
Violation not_pam(const std::function<void()>& f, bool* mesh_level = nullptr) {
  try {
    f();
  } catch (const NotPamError& e) {
    if (mesh_level) *mesh_level = e.mesh_level;
    return e.violation;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected NotPamError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected NotPamError, nothing was thrown";
  return {};
}

// A seed that reproduces `m`'s labelling: its first rib edge. (A spine seed
// does not pin down an octahedron: either end of a spine could be the pole.)
LabelOptions seed_of(const Mesh& m) {
  EH e(0);
  for (const EH x : m.poly().edges())
    if (m.is_rib(x)) {
      e = x;
      break;
    }
  const HH h = m.poly().halfedge_handle(e, 0);
  LabelOptions o;
  o.seed_a = m.poly().from_vertex_handle(h).idx();
  o.seed_b = m.poly().to_vertex_handle(h).idx();
  o.seed_kind = m.kind(e);
  return o;
}

struct Faces {
  std::vector<std::uint32_t> sizes, indices;
  bool operator==(const Faces&) const = default;
};
Faces faces_of(const Mesh& m) {
  Faces f;
  face_arrays(m, f.sizes, f.indices);
  return f;
}

// ---- round trips ------------------------------------------------------------

struct FixtureCase {
  const char* name;
  std::function<Mesh()> make;
  bool needs_seed;  // pure-quad / pure-triangle: the labelling needs a seed
};
const FixtureCase kFixtures[] = {
    {"capsule", [] { return make_capsule(4, 8); }, false},
    {"torus", [] { return make_torus(8, 6); }, true},
    {"torus_axis_ribs", [] { return make_torus(7, 5, 2.0, 0.5, false); }, true},
    {"octahedron", [] { return make_octahedron(1.5, 1); }, true},
    {"junction", [] { return make_junction(); }, false},
};

class IoRoundTrip : public ::testing::TestWithParam<std::tuple<int, const char*>> {};

TEST_P(IoRoundTrip, ReproducesFacesPositionsAndLabels) {
  const FixtureCase& fc = kFixtures[std::get<0>(GetParam())];
  const std::string ext = std::get<1>(GetParam());
  const Mesh original = fc.make();
  ASSERT_FALSE(validate(original)) << fc.name << " fixture is not a valid PAM";
  TempDir dir;
  const std::string path = dir.file(std::string(fc.name) + ext);
  save_mesh(original, path);
  EXPECT_FALSE(fs::exists(path + ".partial")) << "the temporary file must be renamed away";

  // The arrays read back are exactly what was saved: same face order, same
  // first corner, and bit-identical coordinates (shortest round-trip
  // decimal form, so stricter than any relative tolerance).
  const PolygonArrays read = read_polygons(path);
  const Faces saved = faces_of(original);
  EXPECT_EQ(read.sizes, saved.sizes);
  EXPECT_EQ(read.indices, saved.indices);
  const std::vector<double> positions = flat_positions(original);
  ASSERT_EQ(read.positions.size(), positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(read.positions[i]),
              std::bit_cast<std::uint64_t>(positions[i]))
        << "coordinate " << i << ": " << read.positions[i] << " vs " << positions[i];

  // Reloading recomputes the same labels and structure.
  const LabelOptions options = fc.needs_seed ? seed_of(original) : LabelOptions{};
  const Mesh reloaded = load_mesh(path, options);
  EXPECT_FALSE(validate(reloaded));
  EXPECT_EQ(faces_of(reloaded), saved);
  EXPECT_EQ(flat_positions(reloaded), positions);
  ASSERT_EQ(reloaded.n_edges(), original.n_edges());
  for (const EH e : original.poly().edges()) {
    const HH h = original.poly().halfedge_handle(e, 0);
    const HH r = reloaded.poly().find_halfedge(original.poly().from_vertex_handle(h),
                                               original.poly().to_vertex_handle(h));
    ASSERT_TRUE(r.is_valid()) << "edge " << e.idx() << " is missing after reload";
    EXPECT_EQ(reloaded.kind(r), original.kind(e)) << "edge " << e.idx();
  }
  const Structure& a = original.structure();
  const Structure& b = reloaded.structure();
  EXPECT_EQ(a.poles, b.poles);
  EXPECT_EQ(a.face_region, b.face_region);
  EXPECT_EQ(a.rib_loop_count, b.rib_loop_count);
  EXPECT_EQ(a.coregion_count, b.coregion_count);
  EXPECT_EQ(a.skeleton.arcs, b.skeleton.arcs);
}

INSTANTIATE_TEST_SUITE_P(
    IoFixtures, IoRoundTrip,
    ::testing::Combine(::testing::Range(0, static_cast<int>(std::size(kFixtures))),
                       ::testing::Values(".obj", ".ply", ".off")),
    [](const auto& info) {
      return std::string(kFixtures[std::get<0>(info.param)].name) + "_" +
             (std::get<1>(info.param) + 1);
    });

TEST(IoFiles, ExtensionIsCaseInsensitive) {
  TempDir dir;
  const Mesh m = make_capsule(2, 5);
  for (const char* name : {"a.OBJ", "b.Ply", "c.OFF"}) {
    save_mesh(m, dir.file(name));
    EXPECT_EQ(read_polygons(dir.file(name)).sizes, faces_of(m).sizes) << name;
  }
}

TEST(IoFiles, SaveReplacesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.file("m.off");
  write_file(path, "stale contents that are not an OFF file");
  const Mesh m = make_capsule(3, 6);
  save_mesh(m, path);
  EXPECT_EQ(read_polygons(path).positions, flat_positions(m));
}

TEST(IoFiles, WritesCompactLosslessNumbers) {
  // Values that need all 17 digits, and ones that need few.
  const double tricky[] = {0.1, 1.0 / 3.0, -2.5e-300, 1e300, 4.0, 0.30000000000000004};
  TempDir dir;
  // A tetrahedron-free way to write arbitrary numbers: move a capsule's
  // vertices, save and compare.
  Mesh m = make_capsule(1, 3);
  std::size_t k = 0;
  for (const VH v : m.poly().vertices()) {
    m.set_point(v, OpenMesh::Vec3d(tricky[k % 6], tricky[(k + 1) % 6], tricky[(k + 2) % 6]));
    ++k;
  }
  save_mesh(m, dir.file("t.obj"));
  EXPECT_EQ(read_polygons(dir.file("t.obj")).positions, flat_positions(m));
  const std::string text = read_file(dir.file("t.obj"));
  EXPECT_NE(text.find(" 0.1 "), std::string::npos) << "0.1 should print as 0.1:\n" << text;
  EXPECT_NE(text.find("0.30000000000000004"), std::string::npos);
}

// ---- parsing ----------------------------------------------------------------

TEST(IoParse, ObjCornerFormsNegativeIndicesAndIgnoredStatements) {
  TempDir dir;
  write_file(dir.file("m.obj"),
             "# comment\n"
             "mtllib m.mtl\n"
             "o thing\n"
             "v 0 0 0\n"
             "v 1.5 0 0 0.2 0.3 0.4\n"  // trailing vertex colour
             "v 0 +2 0 1\n"             // w coordinate
             "vt 0 0\nvn 0 0 1\n"
             "g group\ns 1\nusemtl x\n"
             "v 0 0 -3e0\n"
             "f 1/1/1 2/1/1 3/1/1\n"
             "f 1//1 3//1 4//1   # trailing comment\n"
             "f -4 -1 \\\n -3\n"  // continued line, relative indices
             "l 1 2\n"
             "f 2/1 4/1 3/1\r\n");
  const PolygonArrays a = read_polygons(dir.file("m.obj"));
  EXPECT_EQ(a.positions, (std::vector<double>{0, 0, 0, 1.5, 0, 0, 0, 2, 0, 0, 0, -3}));
  EXPECT_EQ(a.sizes, (std::vector<std::uint32_t>{3, 3, 3, 3}));
  EXPECT_EQ(a.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2}));
}

TEST(IoParse, OffVariants) {
  TempDir dir;
  // Counts on the header line, comments, blank lines, colours after the
  // coordinates and after the faces, CRLF line ends.
  write_file(dir.file("m.off"),
             "COFF 4 2 0\r\n"
             "# vertices\r\n"
             "\r\n"
             "0 0 0 255 0 0 255\r\n"
             "1 0 0 255 0 0 255\r\n"
             "1 1 0 255 0 0 255\r\n"
             "0 1 0.25 255 0 0 255\r\n"
             "4 0 1 2 3 0.5 0.5 0.5\r\n"
             "3 0 2 1\r\n");
  const PolygonArrays a = read_polygons(dir.file("m.off"));
  EXPECT_EQ(a.positions, (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.25}));
  EXPECT_EQ(a.sizes, (std::vector<std::uint32_t>{4, 3}));
  EXPECT_EQ(a.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 0, 2, 1}));

  write_file(dir.file("n.off"), "OFF\n# counts follow\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(read_polygons(dir.file("n.off")).indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(IoParse, PlyAsciiWithExtraPropertiesAndElements) {
  TempDir dir;
  write_file(dir.file("m.ply"),
             "ply\n"
             "format ascii 1.0\n"
             "comment made by hand\n"
             "element vertex 4\n"
             "property float32 nx\n"
             "property double x\n"
             "property double y\n"
             "property double z\n"
             "property uchar red\n"
             "element face 2\n"
             "property uchar flags\n"
             "property list uint8 int32 vertex_index\n"
             "element edge 1\n"
             "property int vertex1\n"
             "property int vertex2\n"
             "end_header\n"
             "9 0 0 0 1\n"
             "9 1 0 0.125 2\n"
             "9 1 1 0 3\n"
             "9 0 1 0 4\n"
             "7 4 0 1 2 3\n"
             "7 3 0 2 1\n"
             "0 1\n");
  const PolygonArrays a = read_polygons(dir.file("m.ply"));
  EXPECT_EQ(a.positions, (std::vector<double>{0, 0, 0, 1, 0, 0.125, 1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(a.sizes, (std::vector<std::uint32_t>{4, 3}));
  EXPECT_EQ(a.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 0, 2, 1}));
}

// Appends `v` as `T` in the given byte order.
template <class T>
void put(std::string& s, double v, bool big_endian) {
  const T x = static_cast<T>(v);
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof x);
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof b);
  s.append(b, sizeof b);
}

TEST(IoParse, PlyBinaryBothByteOrders) {
  const double coords[4][3] = {{0.1, 0, 0}, {1, 1.0 / 3.0, 0}, {0, 1, -7.25}, {0, 0, 1}};
  const std::uint32_t tris[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  for (const bool big : {false, true}) {
    std::string s = std::string("ply\nformat ") +
                    (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\n"
                    "element vertex 4\n"
                    "property double x\nproperty double y\nproperty double z\n"
                    "property float confidence\n"
                    "element face 4\n"
                    "property list uchar uint vertex_indices\n"
                    "property short extra\n"
                    "end_header\n";
    for (const auto& c : coords) {
      for (const double x : c) put<double>(s, x, big);
      put<float>(s, 0.5, big);
    }
    for (const auto& t : tris) {
      put<std::uint8_t>(s, 3, big);
      for (const std::uint32_t i : t) put<std::uint32_t>(s, i, big);
      put<std::int16_t>(s, -12, big);
    }
    TempDir dir;
    write_file(dir.file("m.ply"), s);
    const PolygonArrays a = read_polygons(dir.file("m.ply"));
    std::vector<double> expected_pos;
    for (const auto& c : coords) expected_pos.insert(expected_pos.end(), c, c + 3);
    std::vector<std::uint32_t> expected_idx;
    for (const auto& t : tris) expected_idx.insert(expected_idx.end(), t, t + 3);
    EXPECT_EQ(a.positions, expected_pos) << (big ? "big" : "little") << " endian";
    EXPECT_EQ(a.indices, expected_idx);
    EXPECT_EQ(a.sizes, (std::vector<std::uint32_t>(4, 3)));
    // A tetrahedron is a valid closed mesh, but not a PAM: labelling fails,
    // not parsing.
    EXPECT_FALSE(check_polygons(a.positions, a.sizes, a.indices));

    // Cut the body short: the reader must say so, not read past the end.
    write_file(dir.file("cut.ply"), s.substr(0, s.size() - 5));
    const std::string msg = io_error([&] { read_polygons(dir.file("cut.ply")); });
    EXPECT_NE(msg.find("ends inside element 'face' 3"), std::string::npos) << msg;
  }
}

// ---- errors -----------------------------------------------------------------

TEST(IoErrors, MissingFileNamesThePath) {
  TempDir dir;
  const std::string path = dir.file("nope.obj");
  const std::string msg = io_error([&] { read_polygons(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
  EXPECT_NE(io_error([&] { load_mesh(path); }).find(path), std::string::npos);
}

TEST(IoErrors, DirectoryIsNotAFile) {
  TempDir dir;
  fs::create_directory(dir.path() / "folder.obj");
  const std::string msg = io_error([&] { read_polygons(dir.file("folder.obj")); });
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  const std::string wmsg = io_error([&] { save_mesh(make_capsule(2, 4), dir.file("folder.obj")); });
  EXPECT_NE(wmsg.find("is a directory"), std::string::npos) << wmsg;
}

TEST(IoErrors, UnknownExtension) {
  TempDir dir;
  const std::string path = dir.file("mesh.stl");
  write_file(path, "solid x\nendsolid x\n");
  const std::string msg = io_error([&] { read_polygons(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find(".stl"), std::string::npos) << msg;
  const std::string out = dir.file("out.xyz");
  const std::string wmsg = io_error([&] { save_mesh(make_capsule(2, 4), out); });
  EXPECT_NE(wmsg.find(".xyz"), std::string::npos) << wmsg;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(io_error([&] { read_polygons(dir.file("no_extension")); }).find("extension"),
            std::string::npos);
}

TEST(IoErrors, UnwritableLocation) {
  TempDir dir;
  const std::string path = dir.file("missing/sub/m.obj");
  const std::string msg = io_error([&] { save_mesh(make_capsule(2, 4), path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(dir.path() / "missing"));
}

TEST(IoErrors, MalformedFilesNameTheLine) {
  TempDir dir;
  write_file(dir.file("a.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  std::string msg = io_error([&] { read_polygons(dir.file("a.obj")); });
  EXPECT_NE(msg.find("line 4"), std::string::npos) << msg;
  write_file(dir.file("b.obj"), "v 0 zero 0\n");
  msg = io_error([&] { read_polygons(dir.file("b.obj")); });
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
  write_file(dir.file("c.obj"), "v 0 0 0\nf 0 1 1\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("c.obj")); }).find("bad vertex index"),
            std::string::npos);

  write_file(dir.file("d.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n");
  msg = io_error([&] { read_polygons(dir.file("d.off")); });
  EXPECT_NE(msg.find("promises 4 vertices"), std::string::npos) << msg;
  write_file(dir.file("e.off"), "OFF BINARY\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("e.off")); }).find("binary OFF"),
            std::string::npos);
  write_file(dir.file("f.off"), "PLY\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("f.off")); }).find("expected 'OFF'"),
            std::string::npos);
  write_file(dir.file("g.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("g.off")); }).find("bad vertex index"),
            std::string::npos);

  write_file(dir.file("h.ply"),
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
             "end_header\n0 0\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("h.ply")); }).find("x, y or z"),
            std::string::npos);
  write_file(dir.file("i.ply"), "ply\nformat ascii 1.0\nelement vertex 1\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("i.ply")); }).find("end_header"),
            std::string::npos);
  write_file(dir.file("j.ply"), "not a ply\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("j.ply")); }).find("not a PLY"),
            std::string::npos);
}

TEST(IoErrors, HeaderCountsBeyondTheFileFailCleanly) {
  // Counts are untrusted: a header promising billions of elements must end in
  // an IoError, not in an attempt to allocate for them.
  TempDir dir;
  write_file(dir.file("a.off"), "OFF\n4000000000 4000000000 0\n0 0 0\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("a.off")); }).find("promises"),
            std::string::npos);
  write_file(dir.file("b.ply"),
             "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
             "property double x\nproperty double y\nproperty double z\nend_header\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("b.ply")); }).find("ends inside"),
            std::string::npos);
  write_file(dir.file("c.ply"),
             "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty double x\n"
             "property double y\nproperty double z\nend_header\n");
  EXPECT_NE(io_error([&] { read_polygons(dir.file("c.ply")); }).find("too many vertices"),
            std::string::npos);
}

TEST(IoErrors, PentagonIsReportedAsFaceDegree) {
  // A pentagonal pyramid: closed and manifold, but face 0 has five corners.
  std::string obj;
  for (int i = 0; i < 5; ++i)
    obj += "v " + std::to_string(std::cos(2 * M_PI * i / 5)) + " " +
           std::to_string(std::sin(2 * M_PI * i / 5)) + " 0\n";
  obj += "v 0 0 1\nf 5 4 3 2 1\n";
  for (int i = 0; i < 5; ++i)
    obj += "f " + std::to_string(i + 1) + " " + std::to_string((i + 1) % 5 + 1) + " 6\n";
  TempDir dir;
  write_file(dir.file("pyramid.obj"), obj);
  const PolygonArrays a = read_polygons(dir.file("pyramid.obj"));
  EXPECT_EQ(a.sizes, (std::vector<std::uint32_t>{5, 3, 3, 3, 3, 3}));
  const Violation v = not_pam([&] { load_mesh(dir.file("pyramid.obj")); });
  EXPECT_EQ(v.rule, Rule::FaceDegree) << v.message;
  EXPECT_EQ(v.element, Element::Face);
  EXPECT_EQ(v.ids[0], 0);
}

TEST(IoErrors, OpenMeshIsReportedAsOpenBoundary) {
  // A cube without its top face.
  TempDir dir;
  write_file(dir.file("box.off"),
             "OFF\n8 5 0\n"
             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
             "4 0 3 2 1\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  bool mesh_level = false;
  const Violation v = not_pam([&] { load_mesh(dir.file("box.off")); }, &mesh_level);
  EXPECT_EQ(v.rule, Rule::OpenBoundary) << v.message;
  EXPECT_TRUE(mesh_level);
}

TEST(IoErrors, NonManifoldInputReachesValidationUnchanged) {
  // Two tetrahedra sharing vertex 0 (a pinched vertex), and a face that
  // repeats a vertex: a half-edge importer would split the vertex or drop the
  // face; read_polygons keeps the file as written so validation can name it.
  TempDir dir;
  write_file(dir.file("bowtie.obj"),
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
             "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"
             "f 1 6 5\nf 1 5 7\nf 5 6 7\nf 6 1 7\n");
  const PolygonArrays a = read_polygons(dir.file("bowtie.obj"));
  EXPECT_EQ(a.positions.size(), 7u * 3);
  EXPECT_EQ(a.sizes.size(), 8u);
  bool mesh_level = false;
  Violation v = not_pam([&] { load_mesh(dir.file("bowtie.obj")); }, &mesh_level);
  EXPECT_EQ(v.rule, Rule::NonManifoldVertex) << v.message;
  EXPECT_EQ(v.ids[0], 0);
  EXPECT_TRUE(mesh_level);

  write_file(dir.file("repeat.obj"),
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\nf 1 1 2\n");
  EXPECT_EQ(read_polygons(dir.file("repeat.obj")).sizes.size(), 5u);
  v = not_pam([&] { load_mesh(dir.file("repeat.obj")); });
  EXPECT_EQ(v.rule, Rule::DegenerateFace) << v.message;
  EXPECT_EQ(v.ids[0], 4);
}

// ---- glTF -------------------------------------------------------------------

struct GltfData {
  tinygltf::Model model;
  std::vector<float> position, normal, color;
  std::vector<std::uint32_t> index;
};

// Copies a float VEC3 / uint32 SCALAR accessor out of the model.
template <class T>
std::vector<T> accessor_data(const tinygltf::Model& m, int accessor, int components) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const tinygltf::Buffer& b = m.buffers.at(static_cast<std::size_t>(v.buffer));
  const std::size_t bytes = a.count * components * sizeof(T);
  EXPECT_TRUE(v.byteStride == 0 || v.byteStride == components * sizeof(T));
  EXPECT_LE(a.byteOffset + bytes, v.byteLength);
  EXPECT_LE(v.byteOffset + v.byteLength, b.data.size());
  std::vector<T> out(a.count * components);
  std::memcpy(out.data(), b.data.data() + v.byteOffset + a.byteOffset, bytes);
  return out;
}

GltfData load_gltf(const std::string& path, bool binary) {
  GltfData d;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&d.model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&d.model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  if (!ok) return d;
  EXPECT_EQ(d.model.meshes.size(), 1u);
  EXPECT_EQ(d.model.nodes.size(), 1u);
  if (d.model.meshes.size() != 1 || d.model.meshes[0].primitives.size() != 1) {
    ADD_FAILURE() << "expected one mesh with one primitive";
    return d;
  }
  const tinygltf::Primitive& p = d.model.meshes[0].primitives[0];
  EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
  const auto& attrs = p.attributes;
  if (!attrs.count("POSITION") || !attrs.count("NORMAL")) {
    ADD_FAILURE() << "POSITION or NORMAL missing";
    return d;
  }
  for (const auto& [name, acc] : attrs) {
    const tinygltf::Accessor& a = d.model.accessors[static_cast<std::size_t>(acc)];
    EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT) << name;
    EXPECT_EQ(a.type, TINYGLTF_TYPE_VEC3) << name;
  }
  const tinygltf::Accessor& ia = d.model.accessors.at(static_cast<std::size_t>(p.indices));
  EXPECT_EQ(ia.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  EXPECT_EQ(ia.type, TINYGLTF_TYPE_SCALAR);
  d.position = accessor_data<float>(d.model, attrs.at("POSITION"), 3);
  d.normal = accessor_data<float>(d.model, attrs.at("NORMAL"), 3);
  if (attrs.count("COLOR_0")) d.color = accessor_data<float>(d.model, attrs.at("COLOR_0"), 3);
  d.index = accessor_data<std::uint32_t>(d.model, p.indices, 1);
  return d;
}

// Checks the geometry of an export of `m`: one vertex per mesh vertex at its
// position, the triangle count, bounds, unit normals, winding, the
// shorter-diagonal split of every quad, and that the triangles close up
// (every edge in exactly two triangles: one piece, no open edge). With
// `in_face_order` the triangles are checked face by face (winding, split).
void check_geometry(const Mesh& m, const GltfData& d, bool in_face_order = true) {
  const PolyMesh& poly = m.poly();
  std::size_t expected_triangles = 0;
  for (const FH f : poly.faces()) expected_triangles += poly.valence(f) - 2;
  const std::size_t n = d.position.size() / 3;
  ASSERT_EQ(n, poly.n_vertices()) << "one vertex set: glTF vertex i is mesh vertex i";
  for (const VH v : poly.vertices())
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(d.position[3 * std::size_t(v.idx()) + std::size_t(k)], float(poly.point(v)[k]));
  ASSERT_EQ(d.index.size(), 3 * expected_triangles);
  for (const std::uint32_t i : d.index) ASSERT_LT(i, n);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_uses;
  for (std::size_t t = 0; t < d.index.size(); t += 3)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t a = d.index[t + k], b = d.index[t + (k + 1) % 3];
      ++edge_uses[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, uses] : edge_uses)
    ASSERT_EQ(uses, 2) << "edge " << edge.first << "-" << edge.second;

  const tinygltf::Primitive& p = d.model.meshes[0].primitives[0];
  const tinygltf::Accessor& pa = d.model.accessors[p.attributes.at("POSITION")];
  ASSERT_EQ(pa.minValues.size(), 3u);
  ASSERT_EQ(pa.maxValues.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      lo = std::min(lo, d.position[3 * i + k]);
      hi = std::max(hi, d.position[3 * i + k]);
    }
    EXPECT_EQ(pa.minValues[k], lo) << "axis " << k;
    EXPECT_EQ(pa.maxValues[k], hi) << "axis " << k;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double len = std::hypot(d.normal[3 * i], d.normal[3 * i + 1], d.normal[3 * i + 2]);
    EXPECT_NEAR(len, 1.0, 1e-5) << "normal " << i;
  }

  auto pos = [&](std::uint32_t i) {
    return OpenMesh::Vec3d(d.position[3 * i], d.position[3 * i + 1], d.position[3 * i + 2]);
  };
  if (!in_face_order) return;
  // Triangles come in face order: one per triangle, two per quad.
  std::size_t t = 0;
  for (const FH f : poly.faces()) {
    std::vector<OpenMesh::Vec3d> c;
    for (const VH v : poly.fv_range(f)) c.push_back(poly.point(v));
    OpenMesh::Vec3d face_normal(0, 0, 0);
    for (std::size_t i = 0; i < c.size(); ++i)
      face_normal += OpenMesh::cross(c[i], c[(i + 1) % c.size()]);
    const std::size_t k = c.size() - 2;
    for (std::size_t j = 0; j < k; ++j) {
      const std::uint32_t* tri = &d.index[3 * (t + j)];
      const OpenMesh::Vec3d tn =
          OpenMesh::cross(pos(tri[1]) - pos(tri[0]), pos(tri[2]) - pos(tri[0]));
      EXPECT_GT(OpenMesh::dot(tn, face_normal), 0) << "face " << f.idx() << " winding";
    }
    if (c.size() == 4) {
      // The two triangles share the diagonal they were split along.
      std::vector<std::uint32_t> a(d.index.begin() + 3 * t, d.index.begin() + 3 * t + 3);
      std::vector<std::uint32_t> b(d.index.begin() + 3 * t + 3, d.index.begin() + 3 * t + 6);
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      std::vector<std::uint32_t> shared;
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(shared));
      ASSERT_EQ(shared.size(), 2u) << "face " << f.idx();
      const double diagonal = (pos(shared[0]) - pos(shared[1])).norm();
      const double shorter = std::min((c[0] - c[2]).norm(), (c[1] - c[3]).norm());
      EXPECT_NEAR(diagonal, shorter, 1e-5 * (1 + shorter)) << "face " << f.idx();
    }
    t += k;
  }
}

TEST(IoGltf, BinaryExportOfEveryFixture) {
  TempDir dir;
  for (const FixtureCase& fc : kFixtures) {
    SCOPED_TRACE(fc.name);
    const Mesh m = fc.make();
    const std::string path = dir.file(std::string(fc.name) + ".glb");
    export_gltf(m, path);
    EXPECT_EQ(read_file(path).substr(0, 4), "glTF");
    const GltfData d = load_gltf(path, true);
    ASSERT_FALSE(d.position.empty());
    check_geometry(m, d);

    // COLOR_0: every vertex the colour of its skeleton node, one distinct
    // colour per node.
    ASSERT_EQ(d.color.size(), d.position.size());
    const Skeleton& skeleton = m.structure().skeleton;
    std::map<std::uint32_t, std::array<float, 3>> node_color;
    std::set<std::array<float, 3>> distinct;
    for (std::size_t i = 0; i < d.color.size() / 3; ++i) {
      const std::array<float, 3> c{d.color[3 * i], d.color[3 * i + 1], d.color[3 * i + 2]};
      const auto [it, inserted] = node_color.try_emplace(skeleton.vertex_node[i], c);
      EXPECT_EQ(it->second, c) << "vertex " << i << " differs from its node's colour";
      distinct.insert(c);
    }
    EXPECT_EQ(distinct.size(), skeleton.node_kind.size());

    ASSERT_EQ(d.model.materials.size(), 1u);
    EXPECT_FALSE(d.model.materials[0].doubleSided);
    EXPECT_EQ(d.model.materials[0].pbrMetallicRoughness.metallicFactor, 0.0);
    EXPECT_EQ(d.model.meshes[0].primitives[0].material, 0);
    EXPECT_EQ(d.model.asset.version, "2.0");
  }
}

TEST(IoGltf, QuadsSplitAlongTheShorterDiagonal) {
  // The fixtures' quads are nearly isosceles trapezoids, whose diagonals are
  // equal; twisting the capsule about its axis makes one diagonal of every
  // quad clearly shorter.
  Mesh m = make_capsule(5, 7);
  for (const VH v : m.poly().vertices()) {
    const OpenMesh::Vec3d p = m.point(v);
    const double a = 0.35 * p[2], c = std::cos(a), s = std::sin(a);
    m.set_point(v, OpenMesh::Vec3d(c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]));
  }
  std::size_t skewed = 0;
  for (const FH f : m.poly().faces()) {
    std::vector<OpenMesh::Vec3d> c;
    for (const VH v : m.poly().fv_range(f)) c.push_back(m.point(v));
    if (c.size() == 4 && std::abs((c[0] - c[2]).norm() - (c[1] - c[3]).norm()) > 0.05) ++skewed;
  }
  ASSERT_GT(skewed, 0u) << "the twist should make the diagonals differ";
  TempDir dir;
  export_gltf(m, dir.file("twisted.glb"));
  const GltfData d = load_gltf(dir.file("twisted.glb"), true);
  ASSERT_FALSE(d.position.empty());
  check_geometry(m, d);
}

TEST(IoGltf, TextExportEmbedsTheBuffer) {
  TempDir dir;
  const Mesh m = make_junction();
  const std::string path = dir.file("junction.gltf");
  export_gltf(m, path);
  const std::string text = read_file(path);
  EXPECT_NE(text.find("\"asset\""), std::string::npos);
  EXPECT_NE(text.find("data:application/octet-stream;base64,"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.file("junction.bin")));
  const GltfData d = load_gltf(path, false);
  ASSERT_FALSE(d.position.empty());
  check_geometry(m, d);
  EXPECT_EQ(d.color.size(), d.position.size());
}

TEST(IoGltf, RegionMaterialsShareOneVertexSet) {
  TempDir dir;
  const Mesh m = make_junction();
  GltfOptions o;
  o.region_materials = true;
  export_gltf(m, dir.file("regions.glb"), o);
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, dir.file("regions.glb"))) << err;
  const Structure& s = m.structure();
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& primitives = model.meshes[0].primitives;
  ASSERT_EQ(primitives.size(), s.region_kind.size());
  ASSERT_EQ(model.materials.size(), s.region_kind.size());
  // Every primitive reads the same accessors; its triangles are the faces of
  // its region; the union closes up.
  GltfData all;
  all.model = model;
  std::vector<std::size_t> faces_in(s.region_kind.size(), 0);
  for (const FH f : m.poly().faces())
    faces_in[s.face_region[std::size_t(f.idx())]] += m.poly().valence(f) - 2;
  std::set<std::array<float, 4>> colours;
  for (std::size_t r = 0; r < primitives.size(); ++r) {
    const tinygltf::Primitive& p = primitives[r];
    EXPECT_EQ(p.attributes, primitives[0].attributes) << "primitive " << r;
    const tinygltf::Material& mat = model.materials.at(std::size_t(p.material));
    EXPECT_EQ(mat.name, std::string(s.region_kind[r] == RegionKind::Polar ? "polar" : "annular") +
                            "_region" + std::to_string(r));
    const auto& c = mat.pbrMetallicRoughness.baseColorFactor;
    colours.insert({float(c[0]), float(c[1]), float(c[2]), float(c[3])});
    const auto idx = accessor_data<std::uint32_t>(model, p.indices, 1);
    EXPECT_EQ(idx.size(), 3 * faces_in[r]) << "primitive " << r;
    all.index.insert(all.index.end(), idx.begin(), idx.end());
  }
  EXPECT_EQ(colours.size(), s.region_kind.size()) << "one base colour per region";
  all.position = accessor_data<float>(model, primitives[0].attributes.at("POSITION"), 3);
  all.normal = accessor_data<float>(model, primitives[0].attributes.at("NORMAL"), 3);
  check_geometry(m, all, /*in_face_order=*/false);
}

TEST(IoGltf, SampleAnimationBendsOneJoint) {
  TempDir dir;
  const Mesh m = make_capsule(4, 8);
  // A two-joint chain along the capsule: joint 1 is the only leaf and its
  // parent is the root, so joint 1 itself bends.
  GltfSkin skin;
  skin.joint_position = {OpenMesh::Vec3d(0, 0, -0.5), OpenMesh::Vec3d(0, 0, 0.5)};
  skin.parent = {-1, 0};
  for (const VH v : m.poly().vertices()) {
    const bool upper = m.point(v)[2] > 0;
    skin.joints.push_back({upper ? 1u : 0u, 0, 0, 0});
    skin.weights.push_back({1, 0, 0, 0});
  }
  GltfOptions o;
  o.skin = &skin;
  o.sample_animation = true;
  export_gltf(m, dir.file("bend.glb"), o);
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, dir.file("bend.glb"))) << err;
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::Animation& a = model.animations[0];
  EXPECT_EQ(a.name, "bend_joint1");
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].target_node, 2);  // joint 1 is node 1 + 1
  EXPECT_EQ(a.channels[0].target_path, "rotation");
  const tinygltf::AnimationSampler& s = a.samplers.at(std::size_t(a.channels[0].sampler));
  EXPECT_EQ(s.interpolation, "LINEAR");
  EXPECT_EQ(accessor_data<float>(model, s.input, 1), (std::vector<float>{0, 1, 2}));
  const std::vector<float> q = accessor_data<float>(model, s.output, 4);
  ASSERT_EQ(q.size(), 12u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(
        std::hypot(std::hypot(q[4 * k], q[4 * k + 1]), std::hypot(q[4 * k + 2], q[4 * k + 3])), 1.0,
        1e-6);
  EXPECT_EQ(q[3], 1.f);
  EXPECT_EQ(q[11], 1.f);
  EXPECT_NEAR(2 * std::acos(q[7]) * 180 / M_PI, 40.0, 1e-3) << "the middle key bends by 40 degrees";
  EXPECT_NEAR(q[6], 0.f, 1e-7) << "the axis is across the bone (z), not along it";

  // Without the option, or without a skin, no animation.
  o.sample_animation = false;
  export_gltf(m, dir.file("still.glb"), o);
  tinygltf::Model still;  // a fresh model: the loader does not clear one
  ASSERT_TRUE(loader.LoadBinaryFromFile(&still, &err, &warn, dir.file("still.glb"))) << err;
  EXPECT_TRUE(still.animations.empty());
}

TEST(IoGltf, WithoutColoursVerticesAreShared) {
  TempDir dir;
  const Mesh m = make_capsule(4, 8);
  GltfOptions o;
  o.region_colors = false;
  export_gltf(m, dir.file("c.glb"), o);
  const GltfData d = load_gltf(dir.file("c.glb"), true);
  EXPECT_TRUE(d.color.empty());
  EXPECT_EQ(d.position.size() / 3, m.n_vertices());
  check_geometry(m, d);
}

TEST(IoGltf, EncodingOptionOverridesTheExtension) {
  TempDir dir;
  const Mesh m = make_capsule(3, 6);
  GltfOptions o;
  o.binary = 1;
  export_gltf(m, dir.file("binary.gltf"), o);
  EXPECT_EQ(read_file(dir.file("binary.gltf")).substr(0, 4), "glTF");
  EXPECT_FALSE(load_gltf(dir.file("binary.gltf"), true).position.empty());
  o.binary = 0;
  export_gltf(m, dir.file("text.dat"), o);
  EXPECT_FALSE(load_gltf(dir.file("text.dat"), false).position.empty());
}

TEST(IoGltf, Errors) {
  TempDir dir;
  const Mesh m = make_capsule(3, 6);
  std::string msg = io_error([&] { export_gltf(m, dir.file("mesh.obj")); });
  EXPECT_NE(msg.find("extension"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(dir.file("mesh.obj")));
  const std::string missing = dir.file("missing/m.glb");
  msg = io_error([&] { export_gltf(m, missing); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  fs::create_directory(dir.path() / "d.glb");
  msg = io_error([&] { export_gltf(m, dir.file("d.glb")); });
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  EXPECT_NE(io_error([&] { export_gltf(Mesh(), dir.file("empty.glb")); }).find("no faces"),
            std::string::npos);
}

// ---- real meshes --------------------------------------------------------------

// Counts 'v ' and 'f ' statements, independently of the reader.
std::pair<std::size_t, std::size_t> count_obj(const std::string& text) {
  std::size_t v = 0, f = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("f ", 0) == 0) ++f;
  }
  return {v, f};
}

TEST(IoSharedData, RealMeshesReadWithTheirCounts) {
#ifndef PAMESH_SHARED_DATA
  GTEST_SKIP() << "PAMESH_SHARED_DATA is not defined by the build";
#else
  const fs::path data = PAMESH_SHARED_DATA;
  if (!fs::is_directory(data))
    GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  struct Case {
    const char* file;
    std::size_t vertices, faces;  // from the folder's MANIFEST.md
  };
  const Case cases[] = {{"spot_triangulated.obj", 2930, 5856},
                        {"bunny_6966_libigl.off", 3485, 6966},
                        {"knight_decimated.off", 502, 1000}};
  std::size_t read_any = 0;
  for (const Case& c : cases) {
    const fs::path path = data / c.file;
    if (!fs::exists(path)) continue;
    SCOPED_TRACE(c.file);
    ++read_any;
    const PolygonArrays a = read_polygons(path.string());
    EXPECT_EQ(a.positions.size(), 3 * c.vertices);
    EXPECT_EQ(a.sizes.size(), c.faces);
    EXPECT_EQ(a.indices.size(), 3 * c.faces);
    EXPECT_TRUE(std::all_of(a.sizes.begin(), a.sizes.end(), [](auto s) { return s == 3; }));
    if (path.extension() == ".obj") {
      const auto [v, f] = count_obj(read_file(path.string()));
      EXPECT_EQ(a.positions.size(), 3 * v);
      EXPECT_EQ(a.sizes.size(), f);
    }
    // The manifest says closed, manifold and one component.
    const Violation v = check_polygons(a.positions, a.sizes, a.indices);
    EXPECT_FALSE(v) << v.message;
    // Triangle meshes are not PAMs: labelling must refuse them, not crash.
    EXPECT_ANY_THROW(load_mesh(path.string()));
  }
  if (read_any == 0) GTEST_SKIP() << "none of the expected meshes is in " << data.string();
#endif
}

}  // namespace
