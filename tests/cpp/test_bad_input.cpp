// Regression tests for reader defects found by fuzzing (issue 10): faces with
// fewer than three corners, PLY list counts of floating type far out of any
// integer range, and over-long paths. Each asserts the error a user gets: the
// exception type (which the C ABI maps to its status) and what the message
// names. The whole bad-input corpus (tests/bad_input) is checked through the
// C ABI by its own ctest.
#include "convert/triangle_topology.h"
#include "io/mesh_files.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace pam;

// A file in a fresh folder under the system temp dir, removed afterwards.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& bytes) {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("pamesh-bad-input-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
    path_ = (dir_ / name).string();
    std::ofstream(path_, std::ios::binary) << bytes;
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  fs::path dir_;
  std::string path_;
};

// The message of the IoError `read_polygons(path)` throws ("" and a test
// failure when it throws nothing or something else).
std::string read_error(const std::string& path) {
  try {
    read_polygons(path);
  } catch (const IoError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected IoError, got " << typeid(e).name() << ": " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected IoError for " << path << ", but it read";
  return "";
}

constexpr const char* kTetrahedronObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n";

// Defect 3: a one- or two-corner OBJ face used to reach the fan
// triangulation, whose `k - 2` on an unsigned k wrapped and asked for 48 GiB.
TEST(BadInput, ObjFaceWithOneOrTwoCornersIsAParseErrorNamingTheLine) {
  for (const char* face : {"f 1\n", "f 1 2\n", "f 4/1/1 2//3\n"}) {
    TempFile f("short.obj", std::string(kTetrahedronObj) + face);
    const std::string msg = read_error(f.path());
    EXPECT_NE(msg.find("(line 8)"), std::string::npos) << face << ": " << msg;
    EXPECT_NE(msg.find("fewer than 3"), std::string::npos) << face << ": " << msg;
  }
}

TEST(BadInput, OffAndPlyFacesWithFewerThanThreeCornersAreRefused) {
  TempFile off("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  std::string msg = read_error(off.path());
  EXPECT_NE(msg.find("(line 6)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fewer than 3"), std::string::npos) << msg;

  TempFile ply(
      "short.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n1 2\n");
  msg = read_error(ply.path());
  EXPECT_NE(msg.find("face 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fewer than 3"), std::string::npos) << msg;
}

// The fan triangulation itself refuses a short face instead of wrapping its
// triangle count (it is called on arrays from several places).
TEST(BadInput, FanTriangulationRefusesAShortFace) {
  PolygonArrays a;
  a.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  a.sizes = {3, 2};
  a.indices = {0, 1, 2, 0, 1};
  try {
    fan_triangulation(a);
    ADD_FAILURE() << "a two-corner face was triangulated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("face 1"), std::string::npos) << e.what();
  }
}

// Defect 4b: the list count is a float holding 1e30; converting it to an
// integer before checking its range is undefined behaviour (UBSan). The
// reader must check the range on the double and name the element.
TEST(BadInput, PlyFloatListCountOutOfRangeIsRefused) {
  for (const char* count : {"1e30", "-1e30", "4294967296", "2.5", "nan"}) {
    TempFile f(
        "count.ply",
        std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list float int vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n") +
            count + " 0 1 2\n");
    const std::string msg = read_error(f.path());
    EXPECT_NE(msg.find("bad list length in element 'face' 0"), std::string::npos)
        << count << ": " << msg;
  }
  // Binary: a double count of 1e30.
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list double int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  const double huge = 1e30;
  bin.append(reinterpret_cast<const char*>(&huge), sizeof huge);
  TempFile b("count.ply", bin);
  const std::string msg = read_error(b.path());
  EXPECT_NE(msg.find("bad list length in element 'face' 0"), std::string::npos) << msg;
}

// Found by fuzzing: an element without properties and a huge count holds no
// data; the reader used to walk its 10^16 empty items (before the fix this
// test does not finish).
TEST(BadInput, PlyElementWithoutPropertiesAndAHugeCountReadsAtOnce) {
  TempFile f("empty_element.ply",
             "ply\nformat ascii 1.0\nelement junk 32022222222222220\nelement vertex 3\n"
             "property float x\nproperty float y\nproperty float z\nelement face 1\n"
             "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const PolygonArrays a = read_polygons(f.path());
  EXPECT_EQ(a.positions.size(), 9u);
  EXPECT_EQ(a.sizes.size(), 1u);
}

// Defect 6c: a 5,000-character path used to be reported as "no such file";
// the system's reason (ENAMETOOLONG) is what the user must see, for reading
// and for writing.
TEST(BadInput, OverlongPathSaysNameTooLong) {
  const std::string path = std::string(5000, 'a') + ".obj";
  const std::string reason = std::strerror(ENAMETOOLONG);
  const std::string msg = read_error(path);
  EXPECT_NE(msg.find(reason), std::string::npos) << msg.substr(msg.size() - 80);
  EXPECT_EQ(msg.find("no such file"), std::string::npos) << msg.substr(msg.size() - 80);

  PolygonArrays tri;
  tri.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  tri.sizes = {3};
  tri.indices = {0, 1, 2};
  try {
    save_polygons(tri, path);
    ADD_FAILURE() << "wrote a file with a 5000-character name";
  } catch (const IoError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(reason), std::string::npos) << w.substr(w.size() - 80);
  }
  // A missing file with a normal name still says so.
  const std::string missing =
      read_error((fs::temp_directory_path() / "pamesh-surely-missing.obj").string());
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
}

}  // namespace
