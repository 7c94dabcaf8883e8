// libpam/io — OBJ, PLY and OFF reading and writing with exact double
// precision.
//
// Why not OpenMesh's IO: the OpenMesh 9.0 readers parse coordinates into
// Vec3f and its writers cast points to float (even for a Vec3d mesh, whatever
// the precision argument), so a save/load round trip through it moves every
// vertex by up to 1e-7 relative; its importer also repairs non-manifold input
// by duplicating vertices and drops faces with repeated vertices, so the file
// a user gave is not the mesh that would be validated. These three formats are
// small, so we parse them here: every face is kept as written, in file order,
// and check_polygons (mesh/build_mesh.h) reports what is wrong with input ids.
// Doubles are written in the shortest form that parses back to the same bits
// (std::to_chars), so a round trip is exact.
#include "io/mesh_files.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace pam {
namespace {

namespace fs = std::filesystem;

enum class Format { Obj, Ply, Off };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The format named by the path's extension (case-insensitive). `verb` is
// "read" or "write", for the message.
Format format_of(const std::string& path, const char* verb) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".obj") return Format::Obj;
  if (ext == ".ply") return Format::Ply;
  if (ext == ".off") return Format::Off;
  throw IoError(std::string("cannot ") + verb + " '" + path + "': unsupported extension '" + ext +
                "' (expected .obj, .ply or .off)");
}

[[noreturn]] void fail_read(const std::string& path, const std::string& reason) {
  throw IoError("cannot read '" + path + "': " + reason);
}
[[noreturn]] void fail_line(const std::string& path, std::size_t line, const std::string& reason) {
  throw IoError("cannot read '" + path + "' (line " + std::to_string(line) + "): " + reason);
}

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  // status() reports a missing file as an error too; anything else (a name
  // too long, a component that is not a folder, no permission to search) is
  // the system's reason, not "no such file".
  if (ec && ec != std::errc::no_such_file_or_directory) fail_read(path, ec.message());
  if (ec || !fs::exists(st)) fail_read(path, "no such file");
  if (fs::is_directory(st)) fail_read(path, "is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_read(path, errno ? std::strerror(errno) : "cannot open the file");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    in.seekg(0, std::ios::beg);
    in.read(data.data(), size);
  }
  if (in.bad() || (size > 0 && in.gcount() != size)) fail_read(path, "read error");
  return data;
}

// ---- small text utilities ---------------------------------------------------

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a string_view on blanks (not on newlines unless `newlines`).
class Tokens {
 public:
  explicit Tokens(std::string_view s, bool newlines = false) : s_(s), newlines_(newlines) {}
  bool next(std::string_view& tok) {
    while (p_ < s_.size() && blank(s_[p_])) ++p_;
    if (p_ >= s_.size()) return false;
    const std::size_t b = p_;
    while (p_ < s_.size() && !blank(s_[p_])) ++p_;
    tok = s_.substr(b, p_ - b);
    return true;
  }
  std::size_t position() const { return p_; }

 private:
  bool blank(char c) const { return is_space(c) || (newlines_ && c == '\n'); }
  std::string_view s_;
  bool newlines_;
  std::size_t p_ = 0;
};

// Iterates the lines of a text, counting them from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

std::string_view strip_comment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

bool is_blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return is_space(c); });
}

// A whole token as a double ("+1.5", "-2e3", "nan" and "inf" included: the
// builder reports non-finite coordinates with their vertex id).
bool parse_double(std::string_view tok, double& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

bool parse_int(std::string_view tok, long long& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

std::string quoted(std::string_view s) {
  return "'" + std::string(s.substr(0, 40)) + (s.size() > 40 ? "...'" : "'");
}

constexpr std::uint64_t kMaxIndex = std::numeric_limits<std::uint32_t>::max();

// ---- OBJ --------------------------------------------------------------------

// Vertices ('v', the first three coordinates; a w or colour is ignored) and
// faces ('f', the vertex part of each "v/vt/vn" corner; negative indices count
// back from the latest vertex). Other statements (vt, vn, o, g, s, usemtl,
// lines, points) carry nothing a PAM keeps and are skipped. A trailing
// backslash continues a statement on the next line.
PolygonArrays parse_obj(const std::string& path, std::string_view text) {
  PolygonArrays out;
  Lines lines(text);
  std::string_view raw;
  std::string joined;
  while (lines.next(raw)) {
    std::string_view line = strip_comment(raw);
    while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
    const std::size_t line_no = lines.number();
    if (!line.empty() && line.back() == '\\') {
      joined.assign(line.substr(0, line.size() - 1));
      std::string_view more;
      while (lines.next(more)) {
        more = strip_comment(more);
        while (!more.empty() && is_space(more.back())) more.remove_suffix(1);
        joined += ' ';
        if (!more.empty() && more.back() == '\\') {
          joined.append(more.substr(0, more.size() - 1));
          continue;
        }
        joined.append(more);
        break;
      }
      line = joined;
    }
    Tokens toks(line);
    std::string_view key;
    if (!toks.next(key)) continue;
    if (key == "v") {
      std::string_view t;
      for (int k = 0; k < 3; ++k) {
        double x = 0;
        if (!toks.next(t)) fail_line(path, line_no, "a vertex needs three coordinates");
        if (!parse_double(t, x)) fail_line(path, line_no, "bad coordinate " + quoted(t));
        out.positions.push_back(x);
      }
      if (out.positions.size() / 3 > kMaxIndex) fail_line(path, line_no, "too many vertices");
    } else if (key == "f" || key == "fo") {
      const std::size_t n_vertices = out.positions.size() / 3;
      std::uint32_t size = 0;
      std::string_view t;
      while (toks.next(t)) {
        const std::string_view index_part = t.substr(0, t.find('/'));
        long long i = 0;
        if (!parse_int(index_part, i) || i == 0)
          fail_line(path, line_no, "bad vertex index " + quoted(t));
        const long long resolved = i > 0 ? i - 1 : static_cast<long long>(n_vertices) + i;
        if (resolved < 0 || resolved >= static_cast<long long>(n_vertices))
          fail_line(path, line_no,
                    "face refers to vertex " + std::to_string(i) + " but " +
                        std::to_string(n_vertices) + " vertices precede it");
        out.indices.push_back(static_cast<std::uint32_t>(resolved));
        ++size;
      }
      // A one- or two-corner face is no polygon: refuse it here, where the
      // line is known, rather than hand it to code that fans faces into
      // size - 2 triangles.
      if (size < 3)
        fail_line(path, line_no, "a face with " + std::to_string(size) + " corners (fewer than 3)");
      out.sizes.push_back(size);
    }
  }
  return out;
}

// ---- OFF --------------------------------------------------------------------

// "[ST][C][N]OFF", then "nv nf ne" (on the same line or the next), nv vertex
// lines (x y z, then optional normal/colour/texture values) and nf face lines
// ("k i0 .. ik-1", then an optional colour). '#' starts a comment. Binary OFF
// and other dimensions (4OFF, nOFF) are rejected.
PolygonArrays parse_off(const std::string& path, std::string_view text) {
  PolygonArrays out;
  Lines lines(text);
  std::string_view raw;
  // The next line with content, comment removed; false at the end of file.
  auto next_content = [&](std::string_view& line) {
    while (lines.next(raw)) {
      line = strip_comment(raw);
      if (!is_blank(line)) return true;
    }
    return false;
  };

  std::string_view line;
  if (!next_content(line)) fail_read(path, "empty file (expected an OFF header)");
  Tokens header(line);
  std::string_view key;
  header.next(key);
  if (key.size() < 3 || key.substr(key.size() - 3) != "OFF")
    fail_line(path, lines.number(), "expected 'OFF', found " + quoted(key));
  std::string_view prefix = key.substr(0, key.size() - 3);
  if (prefix.starts_with("ST")) prefix.remove_prefix(2);
  if (prefix.starts_with("C")) prefix.remove_prefix(1);
  if (prefix.starts_with("N")) prefix.remove_prefix(1);
  if (!prefix.empty())
    fail_line(path, lines.number(),
              "unsupported OFF variant " + quoted(key) + " (only 3D vertices are read)");

  std::vector<long long> counts;
  std::string_view t;
  auto read_counts = [&](Tokens& toks) {
    while (counts.size() < 3 && toks.next(t)) {
      if (t == "BINARY") fail_line(path, lines.number(), "binary OFF is not supported");
      long long c = 0;
      if (!parse_int(t, c) || c < 0) fail_line(path, lines.number(), "bad count " + quoted(t));
      counts.push_back(c);
    }
  };
  read_counts(header);
  while (counts.size() < 2) {
    if (!next_content(line)) fail_read(path, "the file ends before the vertex and face counts");
    Tokens toks(line);
    read_counts(toks);
  }
  const long long nv = counts[0], nf = counts[1];
  if (static_cast<unsigned long long>(nv) > kMaxIndex) fail_read(path, "too many vertices");
  // Counts come from the file: never reserve more than its size could hold.
  out.positions.reserve(3 * static_cast<std::size_t>(std::min<long long>(nv, text.size() / 2)));
  for (long long v = 0; v < nv; ++v) {
    if (!next_content(line))
      fail_read(path, "the header promises " + std::to_string(nv) + " vertices, the file has " +
                          std::to_string(v));
    Tokens toks(line);
    for (int k = 0; k < 3; ++k) {
      double x = 0;
      if (!toks.next(t)) fail_line(path, lines.number(), "a vertex needs three coordinates");
      if (!parse_double(t, x)) fail_line(path, lines.number(), "bad coordinate " + quoted(t));
      out.positions.push_back(x);
    }
  }
  out.sizes.reserve(static_cast<std::size_t>(std::min<long long>(nf, text.size() / 2)));
  for (long long f = 0; f < nf; ++f) {
    if (!next_content(line))
      fail_read(path, "the header promises " + std::to_string(nf) + " faces, the file has " +
                          std::to_string(f));
    Tokens toks(line);
    long long k = 0;
    if (!toks.next(t) || !parse_int(t, k) || k < 0)
      fail_line(path, lines.number(), "bad face size " + quoted(t));
    if (k < 3)
      fail_line(path, lines.number(),
                "a face with " + std::to_string(k) + " corners (fewer than 3)");
    for (long long c = 0; c < k; ++c) {
      long long i = 0;
      if (!toks.next(t)) fail_line(path, lines.number(), "a face has fewer indices than its size");
      if (!parse_int(t, i) || i < 0 || i >= nv)
        fail_line(path, lines.number(),
                  "bad vertex index " + quoted(t) + " (" + std::to_string(nv) + " vertices)");
      out.indices.push_back(static_cast<std::uint32_t>(i));
    }
    out.sizes.push_back(static_cast<std::uint32_t>(k));
  }
  return out;
}

// ---- PLY --------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool ply_type(std::string_view name, PlyType& t) {
  static constexpr std::pair<std::string_view, PlyType> kNames[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, type] : kNames)
    if (n == name) {
      t = type;
      return true;
    }
  return false;
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;  // lists only
  PlyType type = PlyType::Float32;
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// Reads the values of a PLY body, ASCII or binary, as doubles (every PLY type
// converts to double exactly).
class PlyBody {
 public:
  enum class Encoding { Ascii, Little, Big };
  PlyBody(const std::string& path, std::string_view body, Encoding enc)
      : path_(path), body_(body), enc_(enc), tokens_(body, true) {}

  double read(PlyType t, const PlyElement& e, std::uint64_t item) {
    if (enc_ == Encoding::Ascii) {
      std::string_view tok;
      double x = 0;
      if (!tokens_.next(tok)) truncated(e, item);
      if (!parse_double(tok, x))
        fail_read(path_, "bad value " + quoted(tok) + " in element '" + e.name + "' " +
                             std::to_string(item));
      return x;
    }
    const std::size_t n = ply_size(t);
    if (pos_ + n > body_.size()) truncated(e, item);
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if ((enc_ == Encoding::Big) != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
    switch (t) {
      case PlyType::Int8: return static_cast<std::int8_t>(b[0]);
      case PlyType::UInt8: return b[0];
      case PlyType::Int16: return load<std::int16_t>(b);
      case PlyType::UInt16: return load<std::uint16_t>(b);
      case PlyType::Int32: return load<std::int32_t>(b);
      case PlyType::UInt32: return load<std::uint32_t>(b);
      case PlyType::Float32: return load<float>(b);
      case PlyType::Float64: return load<double>(b);
    }
    return 0;
  }

  // Bytes (binary) or characters (ASCII) left: bounds reservations by what
  // the file can actually hold.
  std::size_t remaining() const {
    return body_.size() - (enc_ == Encoding::Ascii ? tokens_.position() : pos_);
  }

 private:
  template <class T>
  static double load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }
  [[noreturn]] void truncated(const PlyElement& e, std::uint64_t item) {
    fail_read(path_, "the file ends inside element '" + e.name + "' " + std::to_string(item) +
                         " of " + std::to_string(e.count));
  }
  const std::string& path_;
  std::string_view body_;
  Encoding enc_;
  Tokens tokens_;
  std::size_t pos_ = 0;
};

// Element "vertex" (scalar properties x, y, z) and element "face" (the list
// property vertex_indices or vertex_index); other elements and properties are
// read past and dropped.
PolygonArrays parse_ply(const std::string& path, std::string_view text) {
  Lines lines(text);
  std::string_view line;
  if (!lines.next(line) || strip_comment(line).substr(0, 3) != "ply" ||
      !is_blank(line.substr(3)))
    fail_read(path, "not a PLY file (the first line must be 'ply')");

  std::vector<PlyElement> elements;
  PlyBody::Encoding enc = PlyBody::Encoding::Ascii;
  bool have_format = false, ended = false;
  std::size_t body_offset = 0;
  while (lines.next(line)) {
    Tokens toks(line);
    std::string_view key, a, b, c, d;
    if (!toks.next(key)) continue;
    const std::size_t ln = lines.number();
    if (key == "end_header") {
      ended = true;
      body_offset = static_cast<std::size_t>(line.data() - text.data()) + line.size() + 1;
      break;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (!toks.next(a)) fail_line(path, ln, "incomplete format line");
      if (a == "ascii") enc = PlyBody::Encoding::Ascii;
      else if (a == "binary_little_endian") enc = PlyBody::Encoding::Little;
      else if (a == "binary_big_endian") enc = PlyBody::Encoding::Big;
      else fail_line(path, ln, "unknown format " + quoted(a));
      have_format = true;
    } else if (key == "element") {
      long long count = 0;
      if (!toks.next(a) || !toks.next(b) || !parse_int(b, count) || count < 0)
        fail_line(path, ln, "bad element line");
      elements.push_back({std::string(a), static_cast<std::uint64_t>(count), {}});
    } else if (key == "property") {
      if (elements.empty()) fail_line(path, ln, "a property before any element");
      PlyProperty p;
      if (!toks.next(a)) fail_line(path, ln, "incomplete property line");
      if (a == "list") {
        p.is_list = true;
        if (!toks.next(b) || !toks.next(c) || !toks.next(d))
          fail_line(path, ln, "incomplete list property");
        if (!ply_type(b, p.count_type) || !ply_type(c, p.type))
          fail_line(path, ln, "unknown property type");
        p.name = d;
      } else {
        if (!toks.next(b)) fail_line(path, ln, "incomplete property line");
        if (!ply_type(a, p.type)) fail_line(path, ln, "unknown property type " + quoted(a));
        p.name = b;
      }
      elements.back().properties.push_back(std::move(p));
    } else {
      fail_line(path, ln, "unknown header line " + quoted(key));
    }
  }
  if (!have_format) fail_read(path, "the PLY header has no format line");
  if (!ended) fail_read(path, "the PLY header has no end_header");

  PolygonArrays out;
  PlyBody body(path, text.substr(std::min(body_offset, text.size())), enc);
  bool have_vertices = false;
  std::uint64_t n_vertices = 0;
  for (const PlyElement& e : elements) {
    int xyz[3] = {-1, -1, -1};
    int face_list = -1;
    const bool is_vertex = e.name == "vertex" && !have_vertices;
    const bool is_face = e.name == "face";
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const PlyProperty& p = e.properties[i];
      if (is_vertex && !p.is_list) {
        if (p.name == "x") xyz[0] = static_cast<int>(i);
        if (p.name == "y") xyz[1] = static_cast<int>(i);
        if (p.name == "z") xyz[2] = static_cast<int>(i);
      }
      if (is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        face_list = static_cast<int>(i);
    }
    if (is_vertex) {
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
        fail_read(path, "element 'vertex' lacks a scalar x, y or z property");
      if (e.count > kMaxIndex) fail_read(path, "too many vertices");
      have_vertices = true;
      n_vertices = e.count;
      // The count comes from the file: reserve no more than its body can hold.
      out.positions.reserve(
          3 * static_cast<std::size_t>(std::min<std::uint64_t>(e.count, body.remaining())));
    }
    if (is_face && face_list < 0)
      fail_read(path, "element 'face' lacks a vertex_indices list");
    if (is_face && !have_vertices) fail_read(path, "element 'face' comes before element 'vertex'");
    // An element without properties holds no bytes, whatever its count: do
    // not walk a count of 10^16 items that read nothing (a tiny file would
    // hang the reader; found by fuzzing).
    if (e.properties.empty()) continue;
    for (std::uint64_t item = 0; item < e.count; ++item) {
      double point[3] = {0, 0, 0};
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const PlyProperty& p = e.properties[i];
        if (!p.is_list) {
          const double x = body.read(p.type, e, item);
          for (int k = 0; k < 3; ++k)
            if (xyz[k] == static_cast<int>(i)) point[k] = x;
          continue;
        }
        const double count = body.read(p.count_type, e, item);
        // Range and integrality are checked on the double: converting a
        // float count such as 1e30 to an integer first is undefined.
        if (!(count >= 0 && count <= static_cast<double>(kMaxIndex)) || count != std::floor(count))
          fail_read(path, "bad list length in element '" + e.name + "' " + std::to_string(item));
        const auto n = static_cast<std::uint64_t>(count);
        const bool keep = is_face && static_cast<int>(i) == face_list;
        if (keep && n < 3)
          fail_read(path, "face " + std::to_string(item) + " has " + std::to_string(n) +
                              " corners (fewer than 3)");
        for (std::uint64_t c = 0; c < n; ++c) {
          const double v = body.read(p.type, e, item);
          if (!keep) continue;
          if (!(v >= 0) || v >= static_cast<double>(n_vertices) ||
              v != static_cast<double>(static_cast<std::uint64_t>(v)))
            fail_read(path, "face " + std::to_string(item) + " has a bad vertex index (" +
                                std::to_string(v) + "; " + std::to_string(n_vertices) +
                                " vertices)");
          out.indices.push_back(static_cast<std::uint32_t>(v));
        }
        if (keep) out.sizes.push_back(static_cast<std::uint32_t>(n));
      }
      if (is_vertex) out.positions.insert(out.positions.end(), point, point + 3);
    }
  }
  return out;
}

// ---- writing ----------------------------------------------------------------

void append_number(std::string& s, double x) {
  char buf[32];
  // Shortest representation that parses back to the same double.
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, r.ptr);
}
void append_number(std::string& s, std::uint64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, r.ptr);
}

void append_vertex_line(std::string& s, const double* p, const char* prefix) {
  s += prefix;
  for (int k = 0; k < 3; ++k) {
    if (k) s += ' ';
    append_number(s, p[k]);
  }
  s += '\n';
}

// The file text of a polygon mesh; `edge_count` is the count OFF's header
// carries.
std::string encode(const std::vector<double>& positions, const std::vector<std::uint32_t>& sizes,
                   const std::vector<std::uint32_t>& indices, std::size_t edge_count, Format format) {
  const std::size_t nv = positions.size() / 3, nf = sizes.size();
  std::string s;
  s.reserve(nv * 60 + indices.size() * 8 + 256);
  switch (format) {
    case Format::Obj: {
      s += "# pamesh: ";
      append_number(s, std::uint64_t{nv});
      s += " vertices, ";
      append_number(s, std::uint64_t{nf});
      s += " faces\n";
      for (std::size_t v = 0; v < nv; ++v) append_vertex_line(s, &positions[3 * v], "v ");
      std::size_t at = 0;
      for (const std::uint32_t n : sizes) {
        s += 'f';
        for (std::uint32_t c = 0; c < n; ++c) {
          s += ' ';
          append_number(s, std::uint64_t{indices[at++]} + 1);
        }
        s += '\n';
      }
      break;
    }
    case Format::Off: {
      s += "OFF\n";
      append_number(s, std::uint64_t{nv});
      s += ' ';
      append_number(s, std::uint64_t{nf});
      s += ' ';
      append_number(s, std::uint64_t{edge_count});
      s += '\n';
      for (std::size_t v = 0; v < nv; ++v) append_vertex_line(s, &positions[3 * v], "");
      std::size_t at = 0;
      for (const std::uint32_t n : sizes) {
        append_number(s, std::uint64_t{n});
        for (std::uint32_t c = 0; c < n; ++c) {
          s += ' ';
          append_number(s, std::uint64_t{indices[at++]});
        }
        s += '\n';
      }
      break;
    }
    case Format::Ply: {
      // "int" indices are what most PLY readers expect; "uint" only when the
      // ids would not fit.
      const bool wide = nv > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
      const std::uint32_t max_size = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
      s += "ply\nformat ascii 1.0\ncomment pamesh\nelement vertex ";
      append_number(s, std::uint64_t{nv});
      s += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
      append_number(s, std::uint64_t{nf});
      s += max_size > 255 ? "\nproperty list uint " : "\nproperty list uchar ";
      s += wide ? "uint vertex_indices\nend_header\n" : "int vertex_indices\nend_header\n";
      for (std::size_t v = 0; v < nv; ++v) append_vertex_line(s, &positions[3 * v], "");
      std::size_t at = 0;
      for (const std::uint32_t n : sizes) {
        append_number(s, std::uint64_t{n});
        for (std::uint32_t c = 0; c < n; ++c) {
          s += ' ';
          append_number(s, std::uint64_t{indices[at++]});
        }
        s += '\n';
      }
      break;
    }
  }
  return s;
}

// Writes next to the target and renames over it, so a failed write never
// leaves a truncated file where a good one was.
void write_file(const std::string& path, const std::string& data) {
  const std::string partial = path + ".partial";
  auto fail = [&](const std::string& reason) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw IoError("cannot write '" + path + "': " + reason);
  };
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail("is a directory");
  {
    errno = 0;
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) fail(errno ? std::strerror(errno) : "cannot create the file");
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.close();
    if (!out) fail(errno ? std::strerror(errno) : "write error");
  }
  fs::rename(partial, path, ec);
  if (ec) fail(ec.message());
}

}  // namespace

PolygonArrays read_polygons(const std::string& path) {
  const Format format = format_of(path, "read");
  const std::string data = read_whole_file(path);
  switch (format) {
    case Format::Obj: return parse_obj(path, data);
    case Format::Off: return parse_off(path, data);
    case Format::Ply: return parse_ply(path, data);
  }
  fail_read(path, "unsupported format");
}

Mesh load_mesh(const std::string& path, const LabelOptions& options) {
  const PolygonArrays arrays = read_polygons(path);
  return build_pam(arrays.positions, arrays.sizes, arrays.indices, options);
}

void save_mesh(const Mesh& mesh, const std::string& path) {
  const Format format = format_of(path, "write");
  std::vector<std::uint32_t> sizes, indices;
  face_arrays(mesh, sizes, indices);
  write_file(path, encode(flat_positions(mesh), sizes, indices, mesh.n_edges(), format));
}

void save_polygons(const PolygonArrays& mesh, const std::string& path) {
  const Format format = format_of(path, "write");
  if (mesh.positions.size() % 3 != 0)
    throw std::invalid_argument("save_polygons: " + std::to_string(mesh.positions.size()) +
                                " coordinates are not whole vertices");
  const std::size_t nv = mesh.positions.size() / 3;
  std::size_t total = 0;
  for (const std::uint32_t n : mesh.sizes) {
    if (n < 3) throw std::invalid_argument("save_polygons: a face with fewer than 3 corners");
    total += n;
  }
  if (total != mesh.indices.size())
    throw std::invalid_argument("save_polygons: face sizes add up to " + std::to_string(total) + ", but " +
                                std::to_string(mesh.indices.size()) + " indices were given");
  // OFF's header counts the distinct undirected edges.
  std::vector<std::uint64_t> edges;
  edges.reserve(total);
  std::size_t at = 0;
  for (const std::uint32_t n : mesh.sizes) {
    for (std::uint32_t c = 0; c < n; ++c) {
      const std::uint64_t a = mesh.indices[at + c], b = mesh.indices[at + (c + 1) % n];
      if (a >= nv || b >= nv)
        throw std::invalid_argument("save_polygons: vertex index " + std::to_string(std::max(a, b)) + " of " +
                                    std::to_string(nv) + " vertices");
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
    at += n;
  }
  std::sort(edges.begin(), edges.end());
  const std::size_t edge_count = std::size_t(std::unique(edges.begin(), edges.end()) - edges.begin());
  write_file(path, encode(mesh.positions, mesh.sizes, mesh.indices, edge_count, format));
}

}  // namespace pam
