// PLY reader: ascii, binary_little_endian and binary_big_endian (the writer is PlyWriter.cpp).
//
// The header is parsed into elements and properties first. Elements before "vertex" are skipped
// (by bytes in binary, by lines in ascii), the vertex element is read, and anything after it is
// ignored. Coordinates are read as double and shifted into the cloud's origin before they are
// stored as float, so absolute (UTM-sized) coordinates keep sub-millimetre precision.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/io/ByteCursor.h"
#include "core/io/PointCloudIO.h"
#include "core/io/TextNumber.h"
#include "core/util/Error.h"

namespace sw {
namespace {

// A header that has not ended by then is not a PLY header (real ones are a few hundred bytes).
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
constexpr std::size_t kMaxHeaderLine = 4 * 1024;
// Larger magnitudes (metres) cannot be real coordinates, and their difference from the origin
// could overflow a float.
constexpr double kMaxCoordinate = 1e18;

enum class PlyType : std::uint8_t {
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  F32,
  F64
};

std::optional<PlyType> plyTypeFromName(std::string_view s) {
  struct Alias {
    std::string_view name;
    PlyType type;
  };
  static constexpr Alias kAliases[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},     {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},   {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16}, {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},   {"uint32", PlyType::UInt32},
      {"int64", PlyType::Int64},   {"uint64", PlyType::UInt64}, {"float", PlyType::F32},
      {"float32", PlyType::F32},   {"double", PlyType::F64},    {"float64", PlyType::F64}};
  for (const Alias& a : kAliases)
    if (a.name == s) return a.type;
  return std::nullopt;
}

std::size_t sizeOf(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::F32:
      return 4;
    case PlyType::Int64:
    case PlyType::UInt64:
    case PlyType::F64:
      return 8;
  }
  return 8;
}

bool isIntegral(PlyType t) {
  return t != PlyType::F32 && t != PlyType::F64;
}

// What a vertex property means to us.
enum class Role : std::uint8_t { None, X, Y, Z, Intensity, Red, Green, Blue };
constexpr std::size_t kRoles = 8;

struct Property {
  std::string name;
  PlyType type = PlyType::F32;  // the item type, for a list
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
  Role role = Role::None;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  bool hasList() const {
    return std::any_of(properties.begin(), properties.end(),
                       [](const Property& p) { return p.is_list; });
  }
  // Bytes of one instance in binary, counting every list as empty.
  std::size_t minBinarySize() const {
    std::size_t n = 0;
    for (const Property& p : properties)
      n += sizeOf(p.is_list ? p.count_type : p.type);
    return n;
  }
};

struct Header {
  std::optional<PlyEncoding> encoding;
  std::vector<Element> elements;
  std::optional<Eigen::Vector3d> origin;  // from "comment origin X Y Z"
  std::size_t data_offset = 0;            // first byte after the end_header line
  std::uint64_t data_line = 1;            // its line number, for ascii messages
};

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Splits a line at whitespace without allocating.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}
  bool next(std::string_view& token) {
    std::size_t i = 0;
    while (i < rest_.size() && isSpace(rest_[i]))
      ++i;
    if (i == rest_.size()) return false;
    std::size_t j = i;
    while (j < rest_.size() && !isSpace(rest_[j]))
      ++j;
    token = rest_.substr(i, j - i);
    rest_.remove_prefix(j);
    return true;
  }

 private:
  std::string_view rest_;
};

std::optional<std::uint64_t> parseUnsigned(std::string_view s) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

Role roleFromName(std::string_view n) {
  if (n == "x") return Role::X;
  if (n == "y") return Role::Y;
  if (n == "z") return Role::Z;
  if (n == "intensity" || n == "scalar_intensity" || n == "i") return Role::Intensity;
  if (n == "red" || n == "r") return Role::Red;
  if (n == "green" || n == "g") return Role::Green;
  if (n == "blue" || n == "b") return Role::Blue;
  return Role::None;
}

class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Header parse() {
    if (text_.substr(0, 3) != "ply" || (text_.size() > 3 && text_[3] != '\n' && text_[3] != '\r'))
      throw InputError(name_, InputLocation::atByte(0), "does not start with \"ply\"");
    Header h;
    std::size_t pos = 0;
    std::uint64_t line_no = 0;
    while (true) {
      if (pos >= kMaxHeaderBytes)
        fail(line_no, "header is longer than " + std::to_string(kMaxHeaderBytes) +
                          " bytes without end_header");
      if (pos >= text_.size()) fail(line_no, "missing end_header (the file ends in the header)");
      const std::size_t nl = text_.find('\n', pos);
      const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
      ++line_no;
      if (end - pos > kMaxHeaderLine)
        fail(line_no, "header line is longer than " + std::to_string(kMaxHeaderLine) + " bytes");
      const std::string_view line = text_.substr(pos, end - pos);
      pos = nl == std::string_view::npos ? text_.size() : nl + 1;
      if (line_no == 1) continue;  // "ply", checked above
      if (headerLine(h, line, line_no)) {
        h.data_offset = pos;
        h.data_line = line_no + 1;
        break;
      }
    }
    if (!h.encoding) fail(line_no, "missing format line before end_header");
    if (std::none_of(h.elements.begin(), h.elements.end(),
                     [](const Element& e) { return e.name == "vertex"; }))
      fail(line_no, "no vertex element in the header");
    return h;
  }

 private:
  [[noreturn]] void fail(std::uint64_t line, const std::string& problem) const {
    throw InputError(name_, InputLocation::atLine(line), problem);
  }

  PlyType type(std::string_view s, std::uint64_t line_no) const {
    const auto t = plyTypeFromName(s);
    if (!t) fail(line_no, "unknown property type " + quotedToken(s));
    return *t;
  }

  // Returns true on end_header.
  bool headerLine(Header& h, std::string_view line, std::uint64_t line_no) {
    Tokens tok(line);
    std::string_view kw;
    if (!tok.next(kw)) return false;  // tolerate blank header lines
    if (kw == "end_header") return true;
    if (kw == "comment" || kw == "obj_info") {
      if (kw == "comment") originComment(h, tok);
      return false;
    }
    if (kw == "format") {
      std::string_view fmt, version;
      if (!tok.next(fmt) || !tok.next(version))
        fail(line_no, "format line needs a format and a version");
      if (h.encoding) fail(line_no, "second format line");
      if (fmt == "ascii")
        h.encoding = PlyEncoding::Ascii;
      else if (fmt == "binary_little_endian")
        h.encoding = PlyEncoding::BinaryLittleEndian;
      else if (fmt == "binary_big_endian")
        h.encoding = PlyEncoding::BinaryBigEndian;
      else
        fail(line_no, "unknown format " + quotedToken(fmt) +
                          " (expected ascii, binary_little_endian or binary_big_endian)");
      return false;
    }
    if (!h.encoding) fail(line_no, "missing format line (it must follow \"ply\")");
    if (kw == "element") {
      std::string_view el_name, count;
      if (!tok.next(el_name) || !tok.next(count))
        fail(line_no, "element line needs a name and a count");
      const auto n = parseUnsigned(count);
      if (!n)
        fail(line_no, "element count " + quotedToken(count) + " is not a non-negative integer");
      if (el_name == "vertex" && std::any_of(h.elements.begin(), h.elements.end(),
                                             [](const Element& e) { return e.name == "vertex"; }))
        fail(line_no, "second vertex element");
      h.elements.push_back({std::string(el_name), *n, {}});
      return false;
    }
    if (kw == "property") {
      if (h.elements.empty()) fail(line_no, "property before any element");
      Property p;
      std::string_view t, prop_name;
      if (!tok.next(t)) fail(line_no, "property line needs a type and a name");
      if (t == "list") {
        std::string_view count_t, item_t;
        if (!tok.next(count_t) || !tok.next(item_t))
          fail(line_no, "list property needs a count type and an item type");
        p.is_list = true;
        p.count_type = type(count_t, line_no);
        if (!isIntegral(p.count_type)) fail(line_no, "list count type must be an integer type");
        p.type = type(item_t, line_no);
      } else {
        p.type = type(t, line_no);
      }
      if (!tok.next(prop_name)) fail(line_no, "property line needs a name");
      p.name = std::string(prop_name);
      h.elements.back().properties.push_back(std::move(p));
      return false;
    }
    fail(line_no, "unknown header keyword " + quotedToken(kw));
  }

  // "comment origin X Y Z" is what writePly writes for a cloud with a non-zero origin. Other
  // comments, or one without three finite numbers, are just comments.
  static void originComment(Header& h, Tokens tok) {
    std::string_view w;
    if (!tok.next(w) || w != "origin") return;
    Eigen::Vector3d o;
    for (int k = 0; k < 3; ++k) {
      std::optional<double> v;
      if (!tok.next(w) || !(v = parseDouble(w)) || !std::isfinite(*v) ||
          std::abs(*v) > kMaxCoordinate)
        return;
      o[k] = *v;
    }
    if (!tok.next(w)) h.origin = o;
  }

  std::string_view text_;
  const std::string& name_;
};

// Assigns roles to the vertex properties and checks that x, y and z are there.
struct VertexLayout {
  bool has_intensity = false;
  bool has_rgb = false;
};

VertexLayout assignRoles(Element& vertex, const std::string& name, std::uint64_t line) {
  std::array<bool, kRoles> seen{};
  for (Property& p : vertex.properties) {
    const Role r = roleFromName(p.name);
    if (r == Role::None || seen[static_cast<std::size_t>(r)]) continue;
    if (p.is_list) {
      if (r == Role::X || r == Role::Y || r == Role::Z)
        throw InputError(name, InputLocation::atLine(line),
                         "vertex property " + quotedToken(p.name) + " is a list, not a number");
      continue;
    }
    p.role = r;
    seen[static_cast<std::size_t>(r)] = true;
  }
  for (Role r : {Role::X, Role::Y, Role::Z})
    if (!seen[static_cast<std::size_t>(r)])
      throw InputError(name, InputLocation::atLine(line),
                       std::string("missing property \"") + "xyz"[static_cast<int>(r) - 1] +
                           "\" in element vertex");
  VertexLayout layout;
  layout.has_intensity = seen[static_cast<std::size_t>(Role::Intensity)];
  // Colour only as the usual uchar channels; anything else is left out rather than guessed at.
  bool rgb = true;
  for (Role r : {Role::Red, Role::Green, Role::Blue}) {
    const auto it = std::find_if(vertex.properties.begin(), vertex.properties.end(),
                                 [r](const Property& p) { return p.role == r; });
    rgb = rgb && it != vertex.properties.end() && it->type == PlyType::UInt8;
  }
  if (!rgb)
    for (Property& p : vertex.properties)
      if (p.role == Role::Red || p.role == Role::Green || p.role == Role::Blue) p.role = Role::None;
  layout.has_rgb = rgb;
  return layout;
}

// Collects vertices: shifts them from the file's frame into the cloud's origin.
class VertexSink {
 public:
  VertexSink(const CloudReadOptions& options, const Header& h, VertexLayout layout,
             const std::string& name)
      : builder_(options.origin ? PointCloudBuilder(*options.origin)
                 : h.origin     ? PointCloudBuilder(*h.origin)
                                : PointCloudBuilder()),
        file_origin_(h.origin.value_or(Eigen::Vector3d::Zero())),
        layout_(layout),
        name_(name) {}

  void reserve(std::size_t n) {
    builder_.reserve(n);
    if (layout_.has_intensity) intensity_.reserve(n);
    if (layout_.has_rgb) rgb_.reserve(n);
  }

  // values[] is indexed by Role. `where` locates the vertex for a message.
  void add(const std::array<double, kRoles>& v, std::uint64_t index, InputLocation where) {
    const Eigen::Vector3d p(v[1], v[2], v[3]);
    if (!p.allFinite())
      throw InputError(name_, where, "non-finite coordinate in vertex " + std::to_string(index));
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw InputError(name_, where, "coordinate out of range in vertex " + std::to_string(index));
    builder_.add(file_origin_ + p);
    if (layout_.has_intensity) {
      const double x = v[static_cast<std::size_t>(Role::Intensity)];
      // NaN would poison every min/max a display takes over intensities.
      if (!std::isfinite(static_cast<float>(x)))
        throw InputError(
            name_, where,
            "non-finite intensity (or too large for a float) in vertex " + std::to_string(index));
      intensity_.push_back(static_cast<float>(x));
    }
    if (layout_.has_rgb) {
      std::array<std::uint8_t, 3> c{};
      for (std::size_t k = 0; k < 3; ++k) {
        const double x = v[static_cast<std::size_t>(Role::Red) + k];
        if (!(x >= 0 && x <= 255 && x == std::floor(x)))
          throw InputError(
              name_, where,
              "colour value in vertex " + std::to_string(index) + " is not an integer 0..255");
        c[k] = static_cast<std::uint8_t>(x);
      }
      rgb_.push_back(c);
    }
  }

  PointCloud finish() && {
    PointCloud cloud = std::move(builder_).finish();
    cloud.intensity = std::move(intensity_);
    cloud.rgb = std::move(rgb_);
    return cloud;
  }

 private:
  PointCloudBuilder builder_;
  Eigen::Vector3d file_origin_;
  VertexLayout layout_;
  const std::string& name_;
  std::vector<float> intensity_;
  std::vector<std::array<std::uint8_t, 3>> rgb_;
};

// ---- binary ----------------------------------------------------------------------------------

double readScalar(ByteCursor& c, PlyType t, std::endian order) {
  constexpr const char* what = "element data";
  switch (t) {
    case PlyType::Int8:
      return c.read<std::int8_t>(what, order);
    case PlyType::UInt8:
      return c.read<std::uint8_t>(what, order);
    case PlyType::Int16:
      return c.read<std::int16_t>(what, order);
    case PlyType::UInt16:
      return c.read<std::uint16_t>(what, order);
    case PlyType::Int32:
      return c.read<std::int32_t>(what, order);
    case PlyType::UInt32:
      return c.read<std::uint32_t>(what, order);
    case PlyType::Int64:
      return static_cast<double>(c.read<std::int64_t>(what, order));
    case PlyType::UInt64:
      return static_cast<double>(c.read<std::uint64_t>(what, order));
    case PlyType::F32:
      return static_cast<double>(c.read<float>(what, order));
    case PlyType::F64:
      return c.read<double>(what, order);
  }
  return 0;
}

// Reads a list length and skips its items; false when the file ends inside the list.
bool skipList(ByteCursor& c, const Property& p, std::endian order) {
  if (c.remaining() < sizeOf(p.count_type)) return false;
  const double n = readScalar(c, p.count_type, order);
  if (n < 0)
    c.fail(c.offset() - sizeOf(p.count_type), "negative list length in " + quotedToken(p.name));
  // Compared as double first: a uint64 count near 2^64 does not convert back to an integer.
  if (n > static_cast<double>(c.remaining() / sizeOf(p.type))) return false;
  c.skip(static_cast<std::size_t>(n) * sizeOf(p.type), "list items");
  return true;
}

void skipBinaryElement(ByteCursor& c, const Element& e, std::endian order) {
  const std::size_t size = e.minBinarySize();
  if (size == 0) return;  // an element without properties takes no bytes
  const auto truncated = [&](std::uint64_t done) {
    c.fail("file ends inside element " + quotedToken(e.name) + " (after " + std::to_string(done) +
           " of " + std::to_string(e.count) + " declared)");
  };
  if (!e.hasList()) {
    if (e.count > c.remaining() / size) truncated(c.remaining() / size);
    c.skip(static_cast<std::size_t>(e.count) * size, "element data");
    return;
  }
  // Every instance takes at least one byte, so this loop ends with the file.
  for (std::uint64_t i = 0; i < e.count; ++i) {
    for (const Property& p : e.properties) {
      if (p.is_list ? !skipList(c, p, order) : c.remaining() < sizeOf(p.type)) truncated(i);
      if (!p.is_list) c.skip(sizeOf(p.type), "element data");
    }
  }
}

void readBinaryVertices(ByteCursor& c, const Element& v, std::endian order, VertexSink& sink) {
  const std::size_t min_size = v.minBinarySize();
  const bool fixed = !v.hasList();
  // Checked before reserving, so a lying count cannot make us allocate.
  if (v.count > c.remaining() / min_size) {
    const std::uint64_t fit = c.remaining() / min_size;
    c.fail(c.offset() + fit * min_size,
           (fixed ? "file ends after " : "the data can hold at most ") + std::to_string(fit) +
               " of " + std::to_string(v.count) + " declared vertices (" +
               std::to_string(min_size) + " bytes per vertex" + (fixed ? "" : " or more") + ", " +
               std::to_string(c.remaining()) + " bytes of vertex data left)");
  }
  sink.reserve(static_cast<std::size_t>(v.count));
  std::array<double, kRoles> values{};
  for (std::uint64_t i = 0; i < v.count; ++i) {
    const std::size_t start = c.offset();
    for (const Property& p : v.properties) {
      // Only lists can make a vertex longer than min_size, so only then can the data run out.
      if (p.is_list ? !skipList(c, p, order) : c.remaining() < sizeOf(p.type))
        c.fail("file ends inside vertex " + std::to_string(i) + " of " + std::to_string(v.count) +
               " declared vertices");
      if (!p.is_list) values[static_cast<std::size_t>(p.role)] = readScalar(c, p.type, order);
    }
    sink.add(values, i, InputLocation::atByte(start));
  }
}

// ---- ascii -----------------------------------------------------------------------------------

// Hands out the data lines after the header, counting physical lines and skipping blank ones.
class LineReader {
 public:
  LineReader(std::string_view text, std::size_t start, std::uint64_t first_line)
      : text_(text), pos_(start), next_line_(first_line) {}

  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      const std::size_t nl = text_.find('\n', pos_);
      const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
      line = text_.substr(pos_, end - pos_);
      pos_ = nl == std::string_view::npos ? text_.size() : nl + 1;
      line_ = next_line_++;
      if (std::any_of(line.begin(), line.end(), [](char ch) { return !isSpace(ch); })) return true;
    }
    return false;
  }
  std::uint64_t line() const { return line_; }
  std::uint64_t nextLine() const { return next_line_; }
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_;
  std::uint64_t next_line_;
  std::uint64_t line_ = 0;
};

void readAsciiVertices(LineReader& lines, const Element& v, VertexSink& sink,
                       const std::string& name) {
  const auto fail = [&](std::uint64_t line, const std::string& problem) {
    throw InputError(name, InputLocation::atLine(line), problem);
  };
  // Each value needs at least a digit and a separator (the last line may lack its newline).
  const std::uint64_t max_fit = (lines.remaining() + 1) / (2 * v.properties.size());
  if (v.count > max_fit)
    fail(lines.nextLine(), "the header declares " + std::to_string(v.count) +
                               " vertices, but the remaining " + std::to_string(lines.remaining()) +
                               " bytes can hold at most " + std::to_string(max_fit));
  sink.reserve(static_cast<std::size_t>(v.count));
  std::array<double, kRoles> values{};
  std::string_view line, tok;
  for (std::uint64_t i = 0; i < v.count; ++i) {
    if (!lines.next(line))
      fail(lines.line(), "file ends after " + std::to_string(i) + " of " + std::to_string(v.count) +
                             " declared vertices");
    Tokens tokens(line);
    // `item` says whether the value is an item of the list property p rather than p itself.
    const auto number = [&](const Property& p, bool item) {
      const auto what = [&] { return (item ? "an item of list " : "") + quotedToken(p.name); };
      if (!tokens.next(tok))
        fail(lines.line(),
             "too few values for vertex " + std::to_string(i) + " (missing " + what() + ")");
      const auto x = parseDouble(tok);
      if (!x) fail(lines.line(), "non-numeric value " + quotedToken(tok) + " for " + what());
      return *x;
    };
    for (const Property& p : v.properties) {
      const double x = number(p, false);
      if (!p.is_list) {
        values[static_cast<std::size_t>(p.role)] = x;
        continue;
      }
      if (!(x >= 0 && x == std::floor(x)))
        fail(lines.line(), "list length " + quotedToken(tok) + " is not a non-negative integer");
      // Bounded by the tokens on this line: number() fails when they run out.
      for (double k = 0; k < x; ++k)
        number(p, true);
    }
    if (tokens.next(tok))
      fail(lines.line(), "more values than the header declares for a vertex (" + quotedToken(tok) +
                             " is one too many)");
    sink.add(values, i, InputLocation::atLine(lines.line()));
  }
}

}  // namespace

PointCloud parsePly(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Header h = HeaderParser(text, name).parse();
  const auto vertex_it = std::find_if(h.elements.begin(), h.elements.end(),
                                      [](const Element& e) { return e.name == "vertex"; });
  const VertexLayout layout = assignRoles(*vertex_it, name, h.data_line - 1);
  VertexSink sink(options, h, layout, name);

  if (*h.encoding == PlyEncoding::Ascii) {
    LineReader lines(text, h.data_offset, h.data_line);
    std::string_view line;
    for (auto it = h.elements.begin(); it != vertex_it; ++it) {
      if (it->properties.empty()) continue;
      for (std::uint64_t i = 0; i < it->count; ++i)
        if (!lines.next(line))
          throw InputError(name, InputLocation::atLine(lines.line()),
                           "file ends inside element " + quotedToken(it->name) + " (after " +
                               std::to_string(i) + " of " + std::to_string(it->count) +
                               " declared)");
    }
    readAsciiVertices(lines, *vertex_it, sink, name);
  } else {
    const std::endian order =
        *h.encoding == PlyEncoding::BinaryLittleEndian ? std::endian::little : std::endian::big;
    ByteCursor c(bytes, name);
    c.seek(h.data_offset, "the data");
    for (auto it = h.elements.begin(); it != vertex_it; ++it)
      skipBinaryElement(c, *it, order);
    readBinaryVertices(c, *vertex_it, order, sink);
  }
  return std::move(sink).finish();
}

}  // namespace sw
