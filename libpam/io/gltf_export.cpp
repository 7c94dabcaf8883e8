// libpam/io — glTF 2.0 export: one mesh, one node, one vertex set (POSITION,
// NORMAL, COLOR_0 by skeleton node and, with a skin, JOINTS_0/WEIGHTS_0)
// shared by one triangle primitive, or one per region with its own material,
// written by tinygltf (the Debian shared library: only declarations are
// compiled here).
#include "io/gltf_export.h"

#include "io/mesh_files.h"
#include "io/render_buffer.h"

#include <pam.h>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#include <tiny_gltf.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pam {
namespace {

constexpr int kArrayBuffer = 34962;         // GL ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL ELEMENT_ARRAY_BUFFER

bool ends_with_ci(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  return true;
}

template <class T>
void append_bytes(std::vector<unsigned char>& buf, const std::vector<T>& v) {
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  buf.insert(buf.end(), p, p + v.size() * sizeof(T));
}

// Adds a tightly packed buffer view over `bytes` at the end of buffer 0 and an
// accessor over it; returns the accessor index.
int add_accessor(tinygltf::Model& model, const std::vector<unsigned char>& bytes, int target,
                 int component_type, int type, std::size_t count) {
  tinygltf::Buffer& buffer = model.buffers[0];
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.data.size();
  view.byteLength = bytes.size();
  view.target = target;
  buffer.data.insert(buffer.data.end(), bytes.begin(), bytes.end());
  model.bufferViews.push_back(view);

  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model.bufferViews.size() - 1);
  accessor.byteOffset = 0;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

// What a joint of the skin is, for its node name: the kind of its skeleton
// node and the node's id (Mesh::skeleton numbering), the root marked, e.g.
// "root_loop12", "junction3", "pole40". Without node ids: "joint<i>".
std::string joint_name(const Mesh& mesh, const GltfSkin& skin, std::size_t j) {
  if (skin.joint_node.size() != skin.joint_position.size()) return "joint" + std::to_string(j);
  const std::uint32_t node = skin.joint_node[j];
  const Skeleton& skeleton = mesh.structure().skeleton;
  const char* kind = "node";
  if (node < skeleton.node_kind.size()) {
    switch (skeleton.node_kind[node]) {
      case NodeKind::Pole: kind = "pole"; break;
      case NodeKind::Loop: kind = "loop"; break;
      case NodeKind::Junction: kind = "junction"; break;
    }
  }
  return std::string(skin.parent[j] < 0 ? "root_" : "") + kind + std::to_string(node);
}

// The sample animation: joint b (node 1 + b), the parent of the first leaf
// (or that leaf when its parent is the root), turns by 40° about an axis
// across its bone and back, keys at 0, 1 and 2 s.
void add_bend_animation(tinygltf::Model& model, const GltfSkin& skin, const Mesh& mesh) {
  const std::size_t nj = skin.parent.size();
  std::vector<bool> has_child(nj, false);
  for (std::size_t j = 0; j < nj; ++j)
    if (skin.parent[j] >= 0) has_child[std::size_t(skin.parent[j])] = true;
  std::size_t leaf = 0;
  while (leaf < nj && (has_child[leaf] || skin.parent[leaf] < 0)) ++leaf;
  if (leaf == nj) return;  // a single joint: nothing to bend
  const std::size_t parent = std::size_t(skin.parent[leaf]);
  const std::size_t b = skin.parent[parent] >= 0 ? parent : leaf;
  const OpenMesh::Vec3d bone = b == leaf ? skin.joint_position[leaf] - skin.joint_position[parent]
                                         : skin.joint_position[leaf] - skin.joint_position[b];
  OpenMesh::Vec3d axis = OpenMesh::cross(bone, OpenMesh::Vec3d(0, 0, 1));
  if (axis.norm() < 1e-9 * (1 + bone.norm()))
    axis = OpenMesh::cross(bone, OpenMesh::Vec3d(0, 1, 0));
  axis = axis.norm() > 0 ? axis / axis.norm() : OpenMesh::Vec3d(1, 0, 0);
  const double half = 0.5 * 40.0 * M_PI / 180.0;
  const std::vector<float> times{0.f, 1.f, 2.f};
  const std::vector<float> rotations{0.f,
                                     0.f,
                                     0.f,
                                     1.f,  // glTF quaternions are x, y, z, w
                                     float(axis[0] * std::sin(half)),
                                     float(axis[1] * std::sin(half)),
                                     float(axis[2] * std::sin(half)),
                                     float(std::cos(half)),
                                     0.f,
                                     0.f,
                                     0.f,
                                     1.f};
  std::vector<unsigned char> bytes;
  append_bytes(bytes, times);
  tinygltf::AnimationSampler sampler;
  sampler.input = add_accessor(model, bytes, /*target=*/0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                               TINYGLTF_TYPE_SCALAR, times.size());
  model.accessors[std::size_t(sampler.input)].minValues = {0.0};
  model.accessors[std::size_t(sampler.input)].maxValues = {2.0};
  bytes.clear();
  append_bytes(bytes, rotations);
  sampler.output = add_accessor(model, bytes, /*target=*/0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_VEC4, times.size());
  sampler.interpolation = "LINEAR";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = int(1 + b);
  channel.target_path = "rotation";
  tinygltf::Animation animation;
  animation.name = "bend_" + joint_name(mesh, skin, b);
  animation.samplers.push_back(sampler);
  animation.channels.push_back(channel);
  model.animations.push_back(animation);
}

}  // namespace

void export_gltf(const Mesh& mesh, const std::string& path, const GltfOptions& options) {
  bool binary = options.binary == 1;
  if (options.binary == -1) {
    if (ends_with_ci(path, ".glb"))
      binary = true;
    else if (ends_with_ci(path, ".gltf"))
      binary = false;
    else
      throw IoError("cannot write '" + path +
                    "': unsupported extension (expected .gltf or .glb, or choose the encoding)");
  } else if (options.binary != 0 && options.binary != 1) {
    throw IoError("cannot write '" + path + "': GltfOptions::binary must be -1, 0 or 1");
  }
  const PolyMesh& poly = mesh.poly();
  if (poly.n_faces() == 0) throw IoError("cannot write '" + path + "': the mesh has no faces");

  const GltfSkin* skin = options.skin;
  if (skin) {
    const std::size_t nj = skin->joint_position.size();
    if (nj == 0 || nj > 65535 || skin->parent.size() != nj ||
        skin->joints.size() != poly.n_vertices() || skin->weights.size() != poly.n_vertices() ||
        (!skin->joint_node.empty() && skin->joint_node.size() != nj))
      throw std::invalid_argument("glTF skin: joint and per-vertex arrays do not match the mesh");
    for (std::size_t j = 0; j < nj; ++j)
      if (skin->parent[j] >= std::int32_t(j))
        throw std::invalid_argument("glTF skin: a parent must come before its joint");
    for (const auto& js : skin->joints)
      for (const std::uint32_t k : js)
        if (k >= nj) throw std::invalid_argument("glTF skin: joint id out of range");
  }

  // One vertex set for the whole mesh (glTF vertex i is mesh vertex i), so a
  // viewer or DCC tool imports one connected, closed surface; normals are
  // smooth over the whole mesh. COLOR_0 gives every vertex the colour of its
  // skeleton node (rib loop or pole), so the loops show as colour bands and
  // each region as the blend between its two nodes. With region_materials
  // every region is also its own primitive and material over that vertex set.
  const Structure* structure =
      options.region_colors || options.region_materials ? &mesh.structure() : nullptr;
  const std::size_t groups = options.region_materials ? structure->region_kind.size() : 1;
  std::vector<std::vector<std::uint32_t>> triangles(groups);
  const std::size_t n = poly.n_vertices();
  // Smooth unit normals (the render buffer's), +z where the faces have no area.
  const std::vector<OpenMesh::Vec3d> vertex_normal = render_normals(mesh);
  std::vector<std::uint32_t> corners;
  std::vector<OpenMesh::Vec3d> p;
  for (const FH f : poly.faces()) {
    const std::size_t group =
        options.region_materials ? structure->face_region[static_cast<std::size_t>(f.idx())] : 0;
    std::vector<std::uint32_t>& out = triangles[group];
    corners.clear();
    p.clear();
    for (const VH v : poly.fv_range(f)) {
      corners.push_back(static_cast<std::uint32_t>(v.idx()));
      p.push_back(poly.point(v));
    }
    // Quads along the shorter diagonal (the render buffer's triangulation).
    append_face_triangles(corners, p, out);
  }

  std::vector<float> positions(3 * n), normals(3 * n);
  std::vector<double> lo(3, std::numeric_limits<double>::infinity());
  std::vector<double> hi(3, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const OpenMesh::Vec3d& q = poly.point(VH(static_cast<int>(i)));
    const OpenMesh::Vec3d& nn = vertex_normal[i];
    for (int k = 0; k < 3; ++k) {
      positions[3 * i + k] = static_cast<float>(q[k]);
      normals[3 * i + k] = static_cast<float>(nn[k]);
      // The bounds must be those of the stored floats.
      lo[k] = std::min(lo[k], static_cast<double>(positions[3 * i + k]));
      hi[k] = std::max(hi[k], static_cast<double>(positions[3 * i + k]));
    }
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "pamesh " + std::to_string(PAM_VERSION_MAJOR) + "." +
                          std::to_string(PAM_VERSION_MINOR) + "." +
                          std::to_string(PAM_VERSION_PATCH);
  model.buffers.emplace_back();
  model.buffers[0].data.reserve(4 * (positions.size() + normals.size()) + 24 * poly.n_faces());
  std::vector<unsigned char> bytes;
  auto pack = [&](const auto& v) -> const std::vector<unsigned char>& {
    bytes.clear();
    append_bytes(bytes, v);
    return bytes;
  };

  // The vertex attributes, written once and shared by every primitive.
  std::map<std::string, int> attributes;
  attributes["POSITION"] = add_accessor(model, pack(positions), kArrayBuffer,
                                        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  model.accessors[static_cast<std::size_t>(attributes["POSITION"])].minValues = lo;
  model.accessors[static_cast<std::size_t>(attributes["POSITION"])].maxValues = hi;
  attributes["NORMAL"] = add_accessor(model, pack(normals), kArrayBuffer,
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  if (options.region_colors) {
    const Skeleton& skeleton = structure->skeleton;
    std::vector<float> colors(3 * n);
    const std::vector<std::array<float, 3>> node_color = node_colors(skeleton);
    for (std::size_t v = 0; v < n; ++v) {
      const auto& c = node_color[skeleton.vertex_node[v]];
      std::copy(c.begin(), c.end(), colors.begin() + 3 * std::ptrdiff_t(v));
    }
    attributes["COLOR_0"] = add_accessor(model, pack(colors), kArrayBuffer,
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  }
  if (skin) {
    std::vector<std::uint16_t> joints(4 * n);
    std::vector<float> weights(4 * n);
    for (std::size_t v = 0; v < n; ++v) {
      float sum = 0;
      for (std::size_t k = 0; k < 4; ++k) {
        joints[4 * v + k] = std::uint16_t(skin->joints[v][k]);
        weights[4 * v + k] = float(skin->weights[v][k]);
        sum += weights[4 * v + k];
      }
      for (std::size_t k = 0; k < 4; ++k)
        weights[4 * v + k] = sum > 0 ? weights[4 * v + k] / sum : (k == 0 ? 1.f : 0.f);
    }
    attributes["JOINTS_0"] =
        add_accessor(model, pack(joints), kArrayBuffer, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                     TINYGLTF_TYPE_VEC4, n);
    attributes["WEIGHTS_0"] = add_accessor(model, pack(weights), kArrayBuffer,
                                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n);
  }

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "pam";
  for (std::size_t g = 0; g < groups; ++g) {
    if (triangles[g].empty()) continue;
    tinygltf::Material material;
    material.doubleSided = false;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.7;
    if (options.region_materials) {
      const RegionKind kind = structure->region_kind[g];
      material.name = std::string(kind == RegionKind::Polar ? "polar" : "annular") + "_region" +
                      std::to_string(g);
      const auto c = region_color(static_cast<std::uint32_t>(g), kind);
      material.pbrMetallicRoughness.baseColorFactor = {c[0], c[1], c[2], 1.0};
    } else {
      material.name = "pam";
    }
    model.materials.push_back(material);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes = attributes;
    primitive.material = static_cast<int>(model.materials.size() - 1);
    primitive.indices = add_accessor(model, pack(triangles[g]), kElementArrayBuffer,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                     triangles[g].size());
    gltf_mesh.primitives.push_back(primitive);
  }
  model.meshes.push_back(gltf_mesh);

  tinygltf::Node node;
  node.name = "pam";
  node.mesh = 0;
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  if (skin) {
    // Joint i is node 1 + i, placed relative to its parent; the inverse bind
    // matrix of a joint at rest position b is the translation by -b.
    const std::size_t nj = skin->joint_position.size();
    node.skin = 0;
    model.nodes.push_back(node);
    std::vector<float> inverse_bind(16 * nj, 0.f);
    tinygltf::Skin gltf_skin;
    gltf_skin.name = "pam_rig";
    for (std::size_t j = 0; j < nj; ++j) {
      tinygltf::Node joint;
      joint.name = joint_name(mesh, *skin, j);
      const std::int32_t par = skin->parent[j];
      const OpenMesh::Vec3d t =
          par >= 0 ? skin->joint_position[j] - skin->joint_position[std::size_t(par)]
                   : skin->joint_position[j];
      joint.translation = {t[0], t[1], t[2]};
      model.nodes.push_back(joint);
      if (par >= 0)
        model.nodes[1 + std::size_t(par)].children.push_back(int(1 + j));
      else
        scene.nodes.push_back(int(1 + j));
      gltf_skin.joints.push_back(int(1 + j));
      for (std::size_t d = 0; d < 4; ++d)
        inverse_bind[16 * j + 5 * d] = 1.f;  // column-major identity
      for (std::size_t k = 0; k < 3; ++k)
        inverse_bind[16 * j + 12 + k] = float(-skin->joint_position[j][int(k)]);
    }
    gltf_skin.inverseBindMatrices =
        add_accessor(model, pack(inverse_bind), /*target=*/0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                     TINYGLTF_TYPE_MAT4, nj);
    gltf_skin.skeleton = gltf_skin.joints.front();
    model.skins.push_back(gltf_skin);
    if (options.sample_animation) add_bend_animation(model, *skin, mesh);
  } else {
    model.nodes.push_back(node);
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // Written next to the target and renamed over it, so a failed export never
  // leaves a truncated file where a good one was. The buffer is embedded: a
  // data URI in .gltf, the BIN chunk in .glb.
  namespace fs = std::filesystem;
  const std::string partial = path + ".partial";
  tinygltf::TinyGLTF writer;
  std::error_code ec;
  bool ok = !fs::is_directory(path, ec) &&
            writer.WriteGltfSceneToFile(&model, partial, /*embedImages=*/true,
                                        /*embedBuffers=*/true, /*prettyPrint=*/!binary,
                                        /*writeBinary=*/binary);
  if (ok) {
    fs::rename(partial, path, ec);
    ok = !ec;
  }
  if (!ok) {
    fs::remove(partial, ec);
    const fs::path parent = fs::path(path).parent_path();
    const char* why = fs::is_directory(path, ec) ? "is a directory"
                      : !parent.empty() && !fs::is_directory(parent, ec)
                          ? "no such directory"
                          : "the file could not be written";
    throw IoError("cannot write '" + path + "': " + why);
  }
}

}  // namespace pam
