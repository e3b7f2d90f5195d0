#include "core/io/Tiff3D.h"

#include <tiffio.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "core/io/ByteCursor.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"

namespace sw {
namespace {

using nlohmann::json;

// Limits of what the reader accepts (docs/tiff3d.md, "Limits"). The writer refuses the same.
constexpr std::uint32_t kMaxSide = 16384;               // pixels, each side of a page
constexpr std::uint64_t kMaxDecodedBytes = 1ull << 30;  // all pages of one file together
constexpr tdir_t kMaxPages = 512;                       // 256 cameras
constexpr std::int64_t kMaxCameraIndex = 65535;
constexpr std::uint8_t kGrey = 128;                     // colour of cameras written without rgb
constexpr std::uint64_t kTargetStripBytes = 64 * 1024;  // writer

// ---------------------------------------------------------------------------------------------
// libtiff glue: messages and in-memory I/O

// libtiff's messages for one handle, collected through the per-handle handlers of libtiff 4.5
// so that they end up in our InputError instead of on stderr, and so that threads do not mix.
// Errors fail the read. Warnings (an unknown private tag, a damaged optional tag) do not, but
// they are quoted when something else fails, since they often say why.
struct TiffMessages {
  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  bool empty() const { return errors.empty(); }
  void clear() {
    errors.clear();
    warnings.clear();
  }
  std::string text() const {
    std::string out;
    for (const std::string& e : errors)
      out += (out.empty() ? "" : "; ") + e;
    for (const std::string& w : warnings)
      out += (out.empty() ? "" : "; ") + w;
    return out;
  }
};

void collect(std::vector<std::string>& list, const char* kind, const char* module, const char* fmt,
             va_list ap) {
  // The first few say what went wrong; a damaged file can produce thousands.
  if (list.size() >= 4) return;
  char text[400];
  std::vsnprintf(text, sizeof text, fmt, ap);
  std::string m = std::string("libtiff ") + kind;
  if (module != nullptr && *module != '\0') m += std::string(" in ") + module;
  list.push_back(m + ": " + text);
}

int collectError(TIFF*, void* user_data, const char* module, const char* fmt, va_list ap) {
  collect(static_cast<TiffMessages*>(user_data)->errors, "error", module, fmt, ap);
  return 1;  // handled: do not call the process-wide handler (stderr)
}

int collectWarning(TIFF*, void* user_data, const char* module, const char* fmt, va_list ap) {
  collect(static_cast<TiffMessages*>(user_data)->warnings, "warning", module, fmt, ap);
  return 1;
}

struct TiffCloser {
  void operator()(TIFF* t) const { TIFFClose(t); }
};
using TiffPtr = std::unique_ptr<TIFF, TiffCloser>;

struct OptionsFree {
  void operator()(TIFFOpenOptions* o) const { TIFFOpenOptionsFree(o); }
};

// A growable or read-only byte buffer behind TIFFClientOpen. Seeking past the end is allowed
// (libtiff then reads nothing, or the writer fills the gap).
struct MemoryFile {
  std::span<const std::byte> in;          // reading
  std::vector<std::byte>* out = nullptr;  // writing
  std::uint64_t pos = 0;

  std::uint64_t size() const { return out != nullptr ? out->size() : in.size(); }
};

MemoryFile& memoryFile(thandle_t h) {
  return *static_cast<MemoryFile*>(h);
}

tmsize_t memoryRead(thandle_t h, void* buf, tmsize_t n) {
  MemoryFile& f = memoryFile(h);
  const std::byte* data = f.out != nullptr ? f.out->data() : f.in.data();
  if (n <= 0 || f.pos >= f.size()) return 0;
  const std::uint64_t count =
      std::min<std::uint64_t>(static_cast<std::uint64_t>(n), f.size() - f.pos);
  std::memcpy(buf, data + f.pos, count);
  f.pos += count;
  return static_cast<tmsize_t>(count);
}

tmsize_t memoryWrite(thandle_t h, void* buf, tmsize_t n) {
  MemoryFile& f = memoryFile(h);
  if (f.out == nullptr || n < 0) return 0;
  const std::uint64_t count = static_cast<std::uint64_t>(n);
  if (f.pos + count > f.out->size()) f.out->resize(f.pos + count);
  std::memcpy(f.out->data() + f.pos, buf, count);
  f.pos += count;
  return n;
}

toff_t memorySeek(thandle_t h, toff_t off, int whence) {
  MemoryFile& f = memoryFile(h);
  if (whence == SEEK_SET) {
    f.pos = off;
    return f.pos;
  }
  // libtiff passes signed offsets for SEEK_CUR and SEEK_END through the unsigned toff_t.
  const auto delta = static_cast<std::int64_t>(off);
  const auto base = static_cast<std::int64_t>(whence == SEEK_CUR ? f.pos : f.size());
  if ((delta < 0 && -delta > base) ||
      (delta > 0 && delta > std::numeric_limits<std::int64_t>::max() - base))
    return static_cast<toff_t>(-1);
  f.pos = static_cast<std::uint64_t>(base + delta);
  return f.pos;
}

int memoryClose(thandle_t) {
  return 0;
}
toff_t memorySize(thandle_t h) {
  return memoryFile(h).size();
}
int memoryMap(thandle_t, void**, toff_t*) {
  return 0;
}
void memoryUnmap(thandle_t, void*, toff_t) {}

TiffPtr openMemory(MemoryFile& file, TiffMessages& messages, const std::string& name,
                   const char* mode) {
  const std::unique_ptr<TIFFOpenOptions, OptionsFree> opts(TIFFOpenOptionsAlloc());
  if (!opts) throw std::bad_alloc();
  TIFFOpenOptionsSetErrorHandlerExtR(opts.get(), &collectError, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(opts.get(), &collectWarning, &messages);
  TIFFOpenOptionsSetMaxSingleMemAlloc(opts.get(), static_cast<tmsize_t>(kMaxDecodedBytes));
  return TiffPtr(TIFFClientOpenExt(name.c_str(), mode, static_cast<thandle_t>(&file), &memoryRead,
                                   &memoryWrite, &memorySeek, &memoryClose, &memorySize, &memoryMap,
                                   &memoryUnmap, opts.get()));
}

// Bytes per value of a TIFF field type; 0 for types libtiff does not know.
std::uint64_t tagTypeSize(std::uint16_t type) {
  switch (type) {
    case TIFF_BYTE:
    case TIFF_ASCII:
    case TIFF_SBYTE:
    case TIFF_UNDEFINED:
      return 1;
    case TIFF_SHORT:
    case TIFF_SSHORT:
      return 2;
    case TIFF_LONG:
    case TIFF_SLONG:
    case TIFF_FLOAT:
    case TIFF_IFD:
      return 4;
    case TIFF_RATIONAL:
    case TIFF_SRATIONAL:
    case TIFF_DOUBLE:
    case TIFF_LONG8:
    case TIFF_SLONG8:
    case TIFF_IFD8:
      return 8;
    default:
      return 0;
  }
}

// How many decoded bytes one stored byte can at most become, per compression. Checking the
// declared image size against this keeps a small lying file from making us allocate gigabytes.
std::optional<std::uint64_t> maxExpansion(std::uint16_t compression) {
  switch (compression) {
    case COMPRESSION_NONE:
      return 1;
    case COMPRESSION_PACKBITS:
      return 64;  // a 2-byte run codes 128 bytes
    case COMPRESSION_ADOBE_DEFLATE:
    case COMPRESSION_DEFLATE:
      return 1100;  // deflate cannot exceed about 1032:1
    case COMPRESSION_LZW:
      return 4096;  // 12-bit codes of at most 4096 bytes each
    case COMPRESSION_ZSTD:
    case COMPRESSION_LZMA:
      return 65536;
    default:
      return std::nullopt;
  }
}

// ---------------------------------------------------------------------------------------------
// Reading

struct PageInfo {
  tdir_t index = 0;
  std::uint32_t width = 0, height = 0;
  std::uint16_t samples = 0, bits = 0, format = 0, planar = 0, orientation = 0, compression = 0;
  std::uint16_t photometric = 0xffff;  // 0xffff: tag absent
  bool tiled = false;
  std::optional<std::string> description;
};

// Where a message points: "page 3 (camera 1 depth)". Pages are directory indices from 0.
struct PageRef {
  tdir_t index = 0;
  const char* role = "";
  std::optional<std::int64_t> camera;

  std::string label() const {
    std::string s = "page " + std::to_string(index) + " (";
    if (camera) s += "camera " + std::to_string(*camera) + " ";
    return s + role + ")";
  }
};

std::string describeSamples(const PageInfo& p) {
  std::string kind;
  switch (p.format) {
    case SAMPLEFORMAT_UINT:
      kind = "unsigned integer";
      break;
    case SAMPLEFORMAT_INT:
      kind = "signed integer";
      break;
    case SAMPLEFORMAT_IEEEFP:
      kind = "float";
      break;
    default:
      kind = "SampleFormat " + std::to_string(p.format);
  }
  return std::to_string(p.samples) + (p.samples == 1 ? " sample" : " samples") + " of " +
         std::to_string(p.bits) + "-bit " + kind;
}

bool looksLikeColour(const PageInfo& p) {
  return p.samples == 3 && p.bits == 8 && p.format == SAMPLEFORMAT_UINT;
}
bool looksLikeDepth(const PageInfo& p) {
  return p.samples == 1 && p.bits == 32 && p.format == SAMPLEFORMAT_IEEEFP;
}

// A description that is a JSON object, or nothing (absent, free text, another JSON value).
std::optional<json> jsonObject(const std::optional<std::string>& description) {
  if (!description) return std::nullopt;
  json j = json::parse(*description, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

std::optional<std::int64_t> integerValue(const json& v) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      return std::nullopt;
    return static_cast<std::int64_t>(u);
  }
  if (v.is_number_integer()) return v.get<std::int64_t>();
  return std::nullopt;
}

class Parser {
 public:
  Parser(std::span<const std::byte> bytes, std::string name) : name_(std::move(name)) {
    file_.in = bytes;
  }

  Parser(const Parser&) = delete;  // libtiff holds pointers to file_ and messages_
  Parser& operator=(const Parser&) = delete;

  Tiff3DFrame parse() {
    checkMagic();
    tif_ = openMemory(file_, messages_, name_, "rm");  // m: no mmap, we already hold the bytes
    if (!tif_ || !messages_.empty()) failFile("cannot read the first page");

    const tdir_t pages = TIFFNumberOfDirectories(tif_.get());
    if (!messages_.empty()) failFile("the chain of pages is damaged or the file is truncated");
    if (pages > kMaxPages)
      failFile(std::to_string(pages) + " pages; at most " + std::to_string(kMaxPages) +
               " (256 cameras) are supported");
    if (pages % 2 != 0)
      failFile("odd number of pages (" + std::to_string(pages) +
               "): each camera needs a colour page followed by a depth page");

    Tiff3DFrame frame;
    std::vector<tdir_t> page_of_camera;  // parallel to frame.cameras, for duplicate messages
    for (tdir_t pair = 0; pair < pages / 2; ++pair) {
      Tiff3DCamera cam;
      const PageRef colour = readColourPage(2 * pair, cam);
      const PageRef depth = readDepthPage(2 * pair + 1, colour, cam);
      for (std::size_t i = 0; i < frame.cameras.size(); ++i)
        if (frame.cameras[i].index == cam.index)
          fail(depth, "camera " + std::to_string(cam.index) + " appears twice (also on page " +
                          std::to_string(page_of_camera[i]) + ")");
      frame.cameras.push_back(std::move(cam));
      page_of_camera.push_back(depth.index);
    }
    return frame;
  }

 private:
  [[noreturn]] void failFile(const std::string& problem) const {
    throw InputError(name_, withMessages(problem));
  }
  [[noreturn]] void fail(const PageRef& page, const std::string& problem) const {
    throw InputError(name_, InputLocation::atKey(page.label()), withMessages(problem));
  }
  std::string withMessages(const std::string& problem) const {
    const std::string libtiff = messages_.text();
    return libtiff.empty() ? problem : problem + " (" + libtiff + ")";
  }
  // libtiff calls count as failed when they return failure or report an error on the side.
  void check(const PageRef& page, bool ok, const std::string& what) const {
    if (!ok || !messages_.empty()) fail(page, what);
  }

  void checkMagic() const {
    const auto b = file_.in;
    auto is = [&](const char* m) { return b.size() >= 4 && std::memcmp(b.data(), m, 4) == 0; };
    // Classic TIFF ("II*\0", "MM\0*") and BigTIFF ("II+\0", "MM\0+").
    if (b.size() < 8 || !(is("II*\0") || is("MM\0*") || is("II+\0") || is("MM\0+")))
      failFile("not a TIFF file (" + std::to_string(b.size()) +
               " bytes that do not start with a TIFF header)");
  }

  std::string tagName(std::uint16_t tag) const {
    const TIFFField* field = TIFFFindField(tif_.get(), tag, TIFF_ANY);  // quiet when unknown
    const char* known = field != nullptr ? TIFFFieldName(field) : nullptr;
    return std::to_string(tag) + (known != nullptr ? std::string(" (") + known + ")" : "");
  }

  void moveTo(const PageRef& page) {
    if (page.index > 0) {  // TIFFClientOpen already read the first directory
      messages_.clear();
      check(page, TIFFReadDirectory(tif_.get()) == 1, "cannot read the page's directory");
    }
    checkTagExtents(page);
  }

  // libtiff drops a tag whose value lies beyond the end of the file with only a warning, so a
  // truncated file could lose its ImageDescription quietly. Every tag value must be in the file.
  void checkTagExtents(const PageRef& page) const {
    TIFF* t = tif_.get();
    const bool big = TIFFIsBigTIFF(t) != 0;
    const std::endian order = TIFFIsBigEndian(t) != 0 ? std::endian::big : std::endian::little;
    const std::uint64_t file_size = file_.in.size();
    ByteCursor c(file_.in, name_);
    c.seek(TIFFCurrentDirOffset(t), "the page's directory");
    const std::uint64_t entries = big ? c.read<std::uint64_t>("directory size", order)
                                      : c.read<std::uint16_t>("directory size", order);
    const std::size_t entry_size = big ? 20 : 12, inline_size = big ? 8 : 4;
    if (entries > c.remaining() / entry_size)
      fail(page, "the page's directory is cut off; the file is truncated");
    for (std::uint64_t e = 0; e < entries; ++e) {
      const auto tag = c.read<std::uint16_t>("tag", order);
      const auto type = c.read<std::uint16_t>("tag type", order);
      const std::uint64_t count = big ? c.read<std::uint64_t>("tag count", order)
                                      : c.read<std::uint32_t>("tag count", order);
      const std::uint64_t offset = big ? c.read<std::uint64_t>("tag value", order)
                                       : c.read<std::uint32_t>("tag value", order);
      const std::uint64_t unit = tagTypeSize(type);
      if (unit == 0) continue;  // a type libtiff does not know: it ignores the tag
      if (count > file_size / unit ||
          (count * unit > inline_size && (offset > file_size || count * unit > file_size - offset)))
        fail(page, "the value of tag " + tagName(tag) +
                       " lies beyond the end of the file; the file is truncated");
    }
    c.need(inline_size, "the offset of the next page");
  }

  PageInfo pageInfo(tdir_t index) const {
    TIFF* t = tif_.get();
    PageInfo p;
    p.index = index;
    TIFFGetField(t, TIFFTAG_IMAGEWIDTH, &p.width);
    TIFFGetField(t, TIFFTAG_IMAGELENGTH, &p.height);
    TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &p.samples);
    TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &p.bits);
    TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLEFORMAT, &p.format);
    TIFFGetFieldDefaulted(t, TIFFTAG_PLANARCONFIG, &p.planar);
    TIFFGetFieldDefaulted(t, TIFFTAG_ORIENTATION, &p.orientation);
    TIFFGetFieldDefaulted(t, TIFFTAG_COMPRESSION, &p.compression);
    if (TIFFGetField(t, TIFFTAG_PHOTOMETRIC, &p.photometric) != 1) p.photometric = 0xffff;
    char* description = nullptr;
    if (TIFFGetField(t, TIFFTAG_IMAGEDESCRIPTION, &description) == 1 && description != nullptr)
      p.description = std::string(description);
    p.tiled = TIFFIsTiled(t) != 0;
    return p;
  }

  void checkCommon(const PageInfo& p, const PageRef& page) const {
    if (p.width < 1 || p.width > kMaxSide || p.height < 1 || p.height > kMaxSide)
      fail(page, "image is " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                     "; each side must be 1.." + std::to_string(kMaxSide) + " pixels");
    if (p.orientation != ORIENTATION_TOPLEFT)
      fail(page, "Orientation " + std::to_string(p.orientation) +
                     " is not supported (rows must run top to bottom, 1)");
    if (!maxExpansion(p.compression))
      fail(page, "compression " + std::to_string(p.compression) +
                     " is not supported (none, LZW, deflate, PackBits, LZMA or ZSTD)");
  }

  // A "role" key, when present, must agree with what the samples say the page is.
  void checkRole(const std::optional<json>& desc, const PageRef& page, const char* expected,
                 const PageInfo& p) const {
    if (!desc || !desc->contains("role")) return;
    const json& role = desc->at("role");
    if (!role.is_string()) fail(page, "ImageDescription: \"role\" must be a string");
    if (role.get<std::string>() != expected)
      fail(page, "ImageDescription says role " + role.dump() + " but the page holds " +
                     describeSamples(p) + ", which makes it the " + page.role + " page");
  }

  PageRef readColourPage(tdir_t index, Tiff3DCamera& cam) {
    PageRef page{index, "colour", std::nullopt};
    moveTo(page);
    const PageInfo p = pageInfo(index);
    const std::optional<json> desc = jsonObject(p.description);
    if (desc && desc->contains("camera")) {
      page.camera = integerValue(desc->at("camera"));
      if (!page.camera) fail(page, "ImageDescription: \"camera\" must be an integer");
    }
    if (!looksLikeColour(p))
      fail(page,
           "expected the colour page of a camera (3 samples of 8-bit unsigned integer, "
           "RGB), found " +
               describeSamples(p) +
               (looksLikeDepth(p) ? "; each camera's colour page must come before its "
                                    "depth page"
                                  : ""));
    checkRole(desc, page, "color", p);
    if (p.photometric != PHOTOMETRIC_RGB)
      fail(page,
           "colour page must have PhotometricInterpretation RGB (2), not " +
               (p.photometric == 0xffff ? std::string("none") : std::to_string(p.photometric)));
    if (p.planar != PLANARCONFIG_CONTIG)
      fail(page, "separate colour planes (PlanarConfiguration 2) are not supported");
    checkCommon(p, page);
    cam.intrinsics.width = static_cast<int>(p.width);
    cam.intrinsics.height = static_cast<int>(p.height);
    decode(p, page, 3, cam.rgb);
    return page;
  }

  PageRef readDepthPage(tdir_t index, const PageRef& colour, Tiff3DCamera& cam) {
    PageRef page{index, "depth", colour.camera};
    moveTo(page);
    const PageInfo p = pageInfo(index);
    const std::optional<json> peek = jsonObject(p.description);
    if (peek && peek->contains("camera")) {
      if (const auto k = integerValue(peek->at("camera"))) page.camera = k;
    }
    if (!looksLikeDepth(p))
      fail(page, "a depth page must hold 1 sample of 32-bit float (SampleFormat IEEEFP), found " +
                     describeSamples(p));
    checkRole(peek, page, "depth", p);
    checkCommon(p, page);
    if (static_cast<int>(p.width) != cam.intrinsics.width ||
        static_cast<int>(p.height) != cam.intrinsics.height)
      fail(page, "is " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                     " but the colour page " + std::to_string(colour.index) + " before it is " +
                     std::to_string(cam.intrinsics.width) + "x" +
                     std::to_string(cam.intrinsics.height));

    if (!p.description)
      fail(page,
           "has no ImageDescription; a depth page carries the camera's JSON "
           "(docs/tiff3d.md)");
    json desc;
    try {
      desc = json::parse(*p.description);
    } catch (const json::exception& e) {
      // parse_error, and out_of_range for a number like 1e400. Drop nlohmann's
      // "[json.exception.parse_error.101] " prefix.
      std::string what = e.what();
      if (const auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
      fail(page, "ImageDescription is not valid JSON: " + what);
    }
    if (!desc.is_object()) fail(page, "ImageDescription must be a JSON object");
    readCameraJson(desc, page, p, cam);
    if (colour.camera && *colour.camera != cam.index)
      fail(page, "camera " + std::to_string(cam.index) + " does not match camera " +
                     std::to_string(*colour.camera) + " of the colour page " +
                     std::to_string(colour.index) + " before it");

    decode(p, page, 1, cam.depth_m);
    checkDepthValues(page, cam);
    return page;
  }

  void readCameraJson(const json& desc, const PageRef& page, const PageInfo& p,
                      Tiff3DCamera& cam) const {
    auto member = [&](const char* key) -> const json& {
      const auto it = desc.find(key);
      if (it == desc.end())
        fail(page, std::string("ImageDescription: missing key \"") + key + "\"");
      return *it;
    };
    auto integer = [&](const char* key, std::int64_t lo, std::int64_t hi) {
      const auto v = integerValue(member(key));
      if (!v || *v < lo || *v > hi)
        fail(page, std::string("ImageDescription: \"") + key + "\" must be an integer in " +
                       std::to_string(lo) + ".." + std::to_string(hi));
      return *v;
    };
    auto number = [&](const json& v, const std::string& key) {
      if (!v.is_number()) fail(page, "ImageDescription: \"" + key + "\" must be a number");
      const double x = v.get<double>();
      if (!std::isfinite(x)) fail(page, "ImageDescription: \"" + key + "\" must be finite");
      return x;
    };

    cam.index = static_cast<int>(integer("camera", 0, kMaxCameraIndex));
    const std::int64_t w = integer("width", 1, kMaxSide), h = integer("height", 1, kMaxSide);
    if (w != p.width || h != p.height)
      fail(page, "ImageDescription says " + std::to_string(w) + "x" + std::to_string(h) +
                     " but the page is " + std::to_string(p.width) + "x" +
                     std::to_string(p.height));
    PinholeIntrinsics& k = cam.intrinsics;
    k.fx = number(member("fx"), "fx");
    k.fy = number(member("fy"), "fy");
    k.cx = number(member("cx"), "cx");
    k.cy = number(member("cy"), "cy");
    if (!(k.fx > 0) || !(k.fy > 0))
      fail(page, "ImageDescription: \"fx\" and \"fy\" must be positive (pixels)");

    const json& t = member("T_rig_camera");
    if (!t.is_array() || t.size() != 16)
      fail(page,
           "ImageDescription: \"T_rig_camera\" must be an array of 16 numbers (a 4x4 "
           "matrix, row by row)");
    std::array<double, 16> m{};
    for (std::size_t i = 0; i < 16; ++i)
      m[i] = number(t[i], "T_rig_camera[" + std::to_string(i) + "]");
    std::string why;
    const std::optional<Pose> T = poseFromRowMajor(m, &why);
    if (!T) fail(page, "ImageDescription: \"T_rig_camera\": " + why);
    cam.T_rig_camera = *T;
  }

  // Negative depth has no meaning and infinity is no measurement spelled wrongly; both point
  // at a broken writer, so they are refused rather than skipped. -0 counts as 0.
  void checkDepthValues(const PageRef& page, const Tiff3DCamera& cam) const {
    const std::size_t w = static_cast<std::size_t>(cam.intrinsics.width);
    for (std::size_t i = 0; i < cam.depth_m.size(); ++i) {
      const float z = cam.depth_m[i];
      if (std::isinf(z) || z < 0) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", static_cast<double>(z));
        fail(page, "pixel (u " + std::to_string(i % w) + ", v " + std::to_string(i / w) +
                       ") has depth " + value +
                       " m; depth must be positive, or 0 or NaN for no measurement");
      }
    }
  }

  // Decodes a page's strips or tiles into `pixels` (width*height*samples, row-major).
  template <typename Sample>
  void decode(const PageInfo& p, const PageRef& page, std::size_t samples,
              std::vector<Sample>& pixels) {
    TIFF* t = tif_.get();
    const std::size_t bytes_per_pixel = samples * sizeof(Sample);
    const std::uint64_t row_bytes = std::uint64_t{p.width} * bytes_per_pixel;
    std::uint64_t chunk_bytes = 0;  // what libtiff will decode, whole chunks
    std::uint32_t chunk_w = p.width, chunk_h = p.height, chunks = 0;
    if (p.tiled) {
      TIFFGetField(t, TIFFTAG_TILEWIDTH, &chunk_w);
      TIFFGetField(t, TIFFTAG_TILELENGTH, &chunk_h);
      if (chunk_w == 0 || chunk_h == 0 || chunk_w > kMaxSide || chunk_h > kMaxSide)
        fail(page, "tiles of " + std::to_string(chunk_w) + "x" + std::to_string(chunk_h) +
                       " pixels are not supported");
      if (TIFFTileSize64(t) != std::uint64_t{chunk_w} * chunk_h * bytes_per_pixel)
        fail(page, "tile size does not match the sample layout");
      const std::uint64_t across = (p.width + chunk_w - 1) / chunk_w;
      const std::uint64_t down = (p.height + chunk_h - 1) / chunk_h;
      chunks = static_cast<std::uint32_t>(across * down);
      chunk_bytes = across * down * TIFFTileSize64(t);
    } else {
      TIFFGetFieldDefaulted(t, TIFFTAG_ROWSPERSTRIP, &chunk_h);
      chunk_h = std::clamp<std::uint32_t>(chunk_h, 1, p.height);
      if (TIFFScanlineSize64(t) != row_bytes)
        fail(page, "row size does not match the sample layout");
      chunks = (p.height + chunk_h - 1) / chunk_h;
      chunk_bytes = row_bytes * p.height;
    }
    if (p.tiled ? TIFFNumberOfTiles(t) < chunks : TIFFNumberOfStrips(t) < chunks)
      fail(page, "has fewer " + std::string(p.tiled ? "tiles" : "strips") + " than its size needs");
    checkBudget(p, page, chunks, chunk_bytes);
    // Only now, with the size justified by the file, is the memory taken.
    pixels.resize(std::size_t{p.width} * p.height * samples);
    const std::span<std::byte> out = std::as_writable_bytes(std::span(pixels));

    if (!p.tiled) {
      for (std::uint32_t s = 0; s < chunks; ++s) {
        const std::uint64_t y0 = std::uint64_t{s} * chunk_h;
        const std::uint64_t rows = std::min<std::uint64_t>(chunk_h, p.height - y0);
        const auto n = static_cast<tmsize_t>(rows * row_bytes);
        const tmsize_t got = TIFFReadEncodedStrip(t, s, out.data() + y0 * row_bytes, n);
        check(page, got == n, "cannot decode strip " + std::to_string(s));
      }
      return;
    }
    const std::uint64_t tile_row_bytes = std::uint64_t{chunk_w} * bytes_per_pixel;
    std::vector<std::byte> tile(static_cast<std::size_t>(TIFFTileSize64(t)));
    for (std::uint32_t y0 = 0; y0 < p.height; y0 += chunk_h) {
      for (std::uint32_t x0 = 0; x0 < p.width; x0 += chunk_w) {
        const std::uint32_t index = TIFFComputeTile(t, x0, y0, 0, 0);
        const auto n = static_cast<tmsize_t>(tile.size());
        check(page, TIFFReadEncodedTile(t, index, tile.data(), n) == n,
              "cannot decode tile " + std::to_string(index));
        const std::uint32_t rows = std::min(chunk_h, p.height - y0);
        const std::uint64_t copy = std::uint64_t{std::min(chunk_w, p.width - x0)} * bytes_per_pixel;
        for (std::uint32_t r = 0; r < rows; ++r)
          std::memcpy(out.data() + (y0 + r) * row_bytes + x0 * bytes_per_pixel,
                      tile.data() + r * tile_row_bytes, copy);
      }
    }
  }

  // Refuses pages whose declared size the file cannot hold: more than the compression could
  // expand the stored chunks to, or more than the per-file limit.
  void checkBudget(const PageInfo& p, const PageRef& page, std::uint32_t chunks,
                   std::uint64_t chunk_bytes) {
    TIFF* t = tif_.get();
    const std::uint64_t file_size = file_.in.size();
    std::uint64_t stored = 0;
    for (std::uint32_t c = 0; c < chunks; ++c) {
      const std::uint64_t offset = TIFFGetStrileOffset(t, c);
      const std::uint64_t count = TIFFGetStrileByteCount(t, c);
      // A compressed chunk cut short can still decode in full (deflate's checksum comes last and
      // libtiff stops once it has its pixels), so the extent is checked here.
      if (offset > file_size || count > file_size - offset)
        fail(page, std::string(p.tiled ? "tile " : "strip ") + std::to_string(c) +
                       " lies beyond the end of the file; the file is truncated");
      stored += count;
    }
    if (!messages_.empty()) fail(page, "cannot read the strip offsets and sizes");
    if (chunk_bytes > stored * *maxExpansion(p.compression))
      fail(page, "declares " + std::to_string(chunk_bytes) + " bytes of pixels but the file " +
                     "holds only " + std::to_string(stored) +
                     " bytes of its data; the file is truncated or its tags are wrong");
    decoded_total_ += chunk_bytes;
    if (decoded_total_ > kMaxDecodedBytes)
      fail(page, "the frame decodes to more than " + std::to_string(kMaxDecodedBytes >> 20) +
                     " MiB, the limit for one file");
  }

  std::string name_;
  MemoryFile file_;
  TiffMessages messages_;
  TiffPtr tif_;
  std::uint64_t decoded_total_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Writing

[[noreturn]] void refuse(const Tiff3DCamera& cam, const std::string& problem) {
  throw std::invalid_argument("writeTiff3D: camera " + std::to_string(cam.index) + ": " + problem);
}

void validateForWriting(const Tiff3DFrame& frame) {
  if (frame.cameras.empty()) throw std::invalid_argument("writeTiff3D: the frame has no camera");
  if (frame.cameras.size() > kMaxPages / 2)
    throw std::invalid_argument("writeTiff3D: more than 256 cameras");
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < frame.cameras.size(); ++i) {
    const Tiff3DCamera& cam = frame.cameras[i];
    const PinholeIntrinsics& k = cam.intrinsics;
    if (cam.index < 0 || cam.index > kMaxCameraIndex) refuse(cam, "index out of 0..65535");
    for (std::size_t j = 0; j < i; ++j)
      if (frame.cameras[j].index == cam.index) refuse(cam, "index used twice");
    if (k.width < 1 || k.width > static_cast<int>(kMaxSide) || k.height < 1 ||
        k.height > static_cast<int>(kMaxSide))
      refuse(cam, "size out of 1..16384 pixels");
    const std::size_t pixels =
        static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
    if (cam.depth_m.size() != pixels) refuse(cam, "depth_m does not hold width*height values");
    if (!cam.rgb.empty() && cam.rgb.size() != 3 * pixels)
      refuse(cam, "rgb holds neither 0 nor width*height*3 values");
    if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) ||
        !std::isfinite(k.cy) || !(k.fx > 0) || !(k.fy > 0))
      refuse(cam, "intrinsics must be finite with fx, fy > 0");
    std::string why;
    if (!poseFromRowMajor(toRowMajor(cam.T_rig_camera), &why)) refuse(cam, "T_rig_camera " + why);
    for (float z : cam.depth_m)
      if (std::isinf(z) || z < 0) refuse(cam, "depth values must be positive, 0 or NaN");
    total += 7 * std::uint64_t{pixels};
  }
  if (total > kMaxDecodedBytes) throw std::invalid_argument("writeTiff3D: frame larger than 1 GiB");
}

class Writer {
 public:
  explicit Writer(std::size_t pages) : pages_(pages) {
    // libtiff holds pointers to file_ and messages_, so a Writer never moves.
    file_.out = &bytes_;
    // Classic TIFF in the host's byte order. Never a swapped order: libtiff 4.5 then writes the
    // floating-point predictor wrongly (tiffcp -B shows it; an independent Technote 3 decoder
    // reads garbage, and so does libtiff itself).
    tif_ = openMemory(file_, messages_, "Tiff3D", "w");
    if (!tif_) failed("cannot start the file");
  }

  void page(int width, int height, int samples, std::uint16_t format, std::uint16_t photometric,
            std::uint16_t predictor, const std::string& description, const std::byte* data) {
    TIFF* t = tif_.get();
    const auto w = static_cast<std::uint32_t>(width), h = static_cast<std::uint32_t>(height);
    const int bits = format == SAMPLEFORMAT_IEEEFP ? 32 : 8;
    const std::uint64_t row_bytes =
        std::uint64_t{w} * static_cast<std::uint64_t>(samples * bits / 8);
    const auto rows_per_strip =
        static_cast<std::uint32_t>(std::clamp<std::uint64_t>(kTargetStripBytes / row_bytes, 1, h));
    const bool ok = TIFFSetField(t, TIFFTAG_SUBFILETYPE, std::uint32_t{FILETYPE_PAGE}) == 1 &&
                    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w) == 1 &&
                    TIFFSetField(t, TIFFTAG_IMAGELENGTH, h) == 1 &&
                    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, samples) == 1 &&
                    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits) == 1 &&
                    TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, format) == 1 &&
                    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, photometric) == 1 &&
                    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG) == 1 &&
                    TIFFSetField(t, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT) == 1 &&
                    TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE) == 1 &&
                    TIFFSetField(t, TIFFTAG_PREDICTOR, predictor) == 1 &&
                    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, rows_per_strip) == 1 &&
                    TIFFSetField(t, TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(page_),
                                 static_cast<std::uint16_t>(pages_)) == 1 &&
                    TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, description.c_str()) == 1 &&
                    TIFFSetField(t, TIFFTAG_SOFTWARE, "ShaftWatch " SHAFTWATCH_VERSION) == 1;
    if (!ok || !messages_.empty()) failed("cannot set the tags of page " + std::to_string(page_));
    // libtiff takes a non-const buffer (byte swapping and predictors may work in place), so each
    // strip goes through a scratch copy and the caller's frame stays untouched.
    std::vector<std::byte> strip;
    for (std::uint32_t y0 = 0, s = 0; y0 < h; y0 += rows_per_strip, ++s) {
      const std::uint64_t rows = std::min<std::uint64_t>(rows_per_strip, h - y0);
      const auto n = static_cast<tmsize_t>(rows * row_bytes);
      strip.assign(data + y0 * row_bytes, data + y0 * row_bytes + rows * row_bytes);
      if (TIFFWriteEncodedStrip(t, s, strip.data(), n) != n)
        failed("cannot write strip " + std::to_string(s) + " of page " + std::to_string(page_));
    }
    if (TIFFWriteDirectory(t) != 1 || !messages_.empty())
      failed("cannot write the directory of page " + std::to_string(page_));
    ++page_;
  }

  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  std::vector<std::byte> finish() && {
    tif_.reset();  // TIFFClose flushes
    if (!messages_.empty()) failed("cannot finish the file");
    return std::move(bytes_);
  }

 private:
  [[noreturn]] void failed(const std::string& what) const {
    throw std::runtime_error("writeTiff3D: " + what +
                             (messages_.empty() ? "" : " (" + messages_.text() + ")"));
  }

  std::vector<std::byte> bytes_;
  MemoryFile file_;
  TiffMessages messages_;
  TiffPtr tif_;
  std::size_t pages_ = 0, page_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Points

void appendPoints(const Tiff3DCamera& cam, const Pose& T_out_camera, int stride, bool colour,
                  PointCloud& out) {
  const PinholeIntrinsics& k = cam.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(std::max(k.width, 0)) *
                             static_cast<std::size_t>(std::max(k.height, 0));
  if (cam.depth_m.size() != pixels || (!cam.rgb.empty() && cam.rgb.size() != 3 * pixels))
    throw std::invalid_argument("pointsInRigFrame: camera " + std::to_string(cam.index) +
                                ": depth_m or rgb does not match width x height");
  for (int v = 0; v < k.height; v += stride) {
    for (int u = 0; u < k.width; u += stride) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                            static_cast<std::size_t>(u);
      const auto z = static_cast<double>(cam.depth_m[i]);
      if (!(z > 0) || !std::isfinite(z)) continue;  // 0 or NaN: no measurement
      const Eigen::Vector3d p_camera((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z);
      out.points.push_back((T_out_camera * p_camera).cast<float>());
      if (!colour) continue;
      if (cam.rgb.empty()) {
        out.rgb.push_back({kGrey, kGrey, kGrey});
      } else {
        out.rgb.push_back({cam.rgb[3 * i], cam.rgb[3 * i + 1], cam.rgb[3 * i + 2]});
      }
    }
  }
}

void checkStride(int stride) {
  if (stride < 1) throw std::invalid_argument("Tiff3D points: stride must be at least 1");
}

}  // namespace

Tiff3DFrame parseTiff3D(std::span<const std::byte> bytes, const std::string& name) {
  return Parser(bytes, name).parse();
}

Tiff3DFrame readTiff3D(const std::filesystem::path& path) {
  const MappedFile file(path);
  return parseTiff3D(file.bytes(), displayName(path));
}

std::vector<std::byte> encodeTiff3D(const Tiff3DFrame& frame) {
  validateForWriting(frame);
  Writer writer(2 * frame.cameras.size());
  for (const Tiff3DCamera& cam : frame.cameras) {
    const PinholeIntrinsics& k = cam.intrinsics;
    nlohmann::ordered_json colour = {{"camera", cam.index}, {"role", "color"}};
    nlohmann::ordered_json depth = {
        {"camera", cam.index}, {"role", "depth"}, {"width", k.width},
        {"height", k.height},  {"fx", k.fx},      {"fy", k.fy},
        {"cx", k.cx},          {"cy", k.cy},      {"T_rig_camera", toRowMajor(cam.T_rig_camera)}};
    std::vector<std::uint8_t> grey;
    if (cam.rgb.empty()) grey.assign(cam.depth_m.size() * 3, kGrey);
    const std::vector<std::uint8_t>& rgb = cam.rgb.empty() ? grey : cam.rgb;
    writer.page(k.width, k.height, 3, SAMPLEFORMAT_UINT, PHOTOMETRIC_RGB, PREDICTOR_HORIZONTAL,
                colour.dump(), reinterpret_cast<const std::byte*>(rgb.data()));
    writer.page(k.width, k.height, 1, SAMPLEFORMAT_IEEEFP, PHOTOMETRIC_MINISBLACK,
                PREDICTOR_FLOATINGPOINT, depth.dump(),
                reinterpret_cast<const std::byte*>(cam.depth_m.data()));
  }
  return std::move(writer).finish();
}

void writeTiff3D(const std::filesystem::path& path, const Tiff3DFrame& frame) {
  const std::vector<std::byte> bytes = encodeTiff3D(frame);
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

PointCloud pointsInCameraFrame(const Tiff3DCamera& camera, int stride) {
  checkStride(stride);
  PointCloud cloud;
  appendPoints(camera, Pose::Identity(), stride, !camera.rgb.empty(), cloud);
  return cloud;
}

PointCloud pointsInRigFrame(const Tiff3DFrame& frame, int stride) {
  checkStride(stride);
  const bool colour = std::any_of(frame.cameras.begin(), frame.cameras.end(),
                                  [](const Tiff3DCamera& c) { return !c.rgb.empty(); });
  PointCloud cloud;
  for (const Tiff3DCamera& cam : frame.cameras)
    appendPoints(cam, cam.T_rig_camera, stride, colour, cloud);
  return cloud;
}

}  // namespace sw
