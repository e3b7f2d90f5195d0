#include <gtest/gtest.h>
#include <tiffio.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "core/io/Tiff3D.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A frame with distinct cameras: random depth in 0.5..20 m with some zeros and NaNs, random
// colour, intrinsics that differ per camera and rig poses around a ring (like the real rig).
Tiff3DFrame makeFrame(int cameras, int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> depth(0.5f, 20.0f);
  std::uniform_int_distribution<int> byte(0, 255), pick(0, 9);
  Tiff3DFrame frame;
  for (int c = 0; c < cameras; ++c) {
    Tiff3DCamera cam;
    cam.index = c;
    cam.intrinsics = {width,
                      height,
                      50.0 + c,
                      52.5 + 0.25 * c,
                      (width - 1) / 2.0 + 0.1 * c,
                      (height - 1) / 2.0 - 0.05 * c};
    const double yaw = 2 * M_PI * c / cameras + 0.01;
    cam.T_rig_camera =
        poseFromXyzRpy(Eigen::Vector3d(0.1 * std::cos(yaw), 0.1 * std::sin(yaw), 0.02 * c),
                       0.3 + 0.01 * c, -M_PI / 2, yaw);
    for (int i = 0; i < width * height; ++i) {
      const int p = pick(rng);
      cam.depth_m.push_back(p == 0 ? 0.0f : p == 1 ? kNaN : depth(rng));
      for (int k = 0; k < 3; ++k)
        cam.rgb.push_back(static_cast<std::uint8_t>(byte(rng)));
    }
    frame.cameras.push_back(std::move(cam));
  }
  return frame;
}

std::string toString(const std::vector<std::byte>& b) {
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

// Expects parsing to fail with an InputError whose message contains `substring`.
void expectInputError(const std::string& bytes, const std::string& name,
                      const std::string& substring) {
  try {
    parseTiff3D(test::asBytes(bytes), name);
    ADD_FAILURE() << "accepted, expected: " << substring;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(substring), std::string::npos)
        << "message: " << e.what() << "\nexpected: " << substring;
  }
}

// ---------------------------------------------------------------------------------------------
// An independent writer of TIFF pages, straight through libtiff, for files our writer would
// never produce (other tags, other layouts, deliberate mistakes).

struct RawPage {
  std::uint32_t width = 0, height = 0;
  std::uint16_t samples = 1, bits = 32, format = SAMPLEFORMAT_IEEEFP;
  std::uint16_t photometric = PHOTOMETRIC_MINISBLACK;
  std::optional<std::string> description;
  std::vector<std::byte> pixels;
  std::uint16_t compression = COMPRESSION_NONE;
  std::uint32_t tile = 0;  // tile side; 0 writes one strip per page
};

RawPage colourPage(std::uint32_t w, std::uint32_t h, std::optional<std::string> description) {
  RawPage p{w, h, 3, 8, SAMPLEFORMAT_UINT, PHOTOMETRIC_RGB, std::move(description), {}};
  for (std::uint32_t i = 0; i < 3 * w * h; ++i)
    p.pixels.push_back(std::byte(i * 7 % 251));
  return p;
}

RawPage depthPage(std::uint32_t w, std::uint32_t h, const json& description,
                  const std::vector<float>& depth = {}) {
  RawPage p{w, h, 1, 32, SAMPLEFORMAT_IEEEFP, PHOTOMETRIC_MINISBLACK, description.dump(), {}};
  std::vector<float> z = depth;
  if (z.empty())
    for (std::uint32_t i = 0; i < w * h; ++i)
      z.push_back(1.0f + 0.01f * static_cast<float>(i));
  p.pixels.resize(z.size() * 4);
  std::memcpy(p.pixels.data(), z.data(), p.pixels.size());
  return p;
}

json cameraJson(int camera, int w, int h) {
  return {{"camera", camera}, {"width", w},
          {"height", h},      {"fx", 40.0},
          {"fy", 41.0},       {"cx", 3.5},
          {"cy", 2.5},        {"T_rig_camera", {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};
}

// "w" little-endian, "wb" big-endian.
std::string buildTiff(const std::vector<RawPage>& pages, const char* mode = "wl") {
  test::TempDir dir;
  const fs::path path = dir / "raw.tif";
  TIFF* t = TIFFOpen(path.c_str(), mode);
  if (t == nullptr) throw std::runtime_error("TIFFOpen failed");
  for (const RawPage& p : pages) {
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, p.width);
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, p.height);
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, p.samples);
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, p.bits);
    TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, p.format);
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, p.photometric);
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(t, TIFFTAG_COMPRESSION, p.compression);
    if (p.description) TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, p.description->c_str());
    const std::size_t bpp = std::size_t{p.samples} * p.bits / 8;
    if (p.tile == 0) {
      TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, p.height);
      TIFFWriteEncodedStrip(t, 0, const_cast<std::byte*>(p.pixels.data()),
                            static_cast<tmsize_t>(p.pixels.size()));
    } else {
      TIFFSetField(t, TIFFTAG_TILEWIDTH, p.tile);
      TIFFSetField(t, TIFFTAG_TILELENGTH, p.tile);
      std::vector<std::byte> tile(p.tile * p.tile * bpp);
      for (std::uint32_t y0 = 0; y0 < p.height; y0 += p.tile) {
        for (std::uint32_t x0 = 0; x0 < p.width; x0 += p.tile) {
          std::fill(tile.begin(), tile.end(), std::byte{0xEE});
          for (std::uint32_t y = y0; y < std::min(p.height, y0 + p.tile); ++y)
            for (std::uint32_t x = x0; x < std::min(p.width, x0 + p.tile); ++x)
              std::memcpy(&tile[((y - y0) * p.tile + (x - x0)) * bpp],
                          &p.pixels[(std::size_t{y} * p.width + x) * bpp], bpp);
          TIFFWriteTile(t, tile.data(), x0, y0, 0, 0);
        }
      }
    }
    TIFFWriteDirectory(t);
  }
  TIFFClose(t);
  return test::readFile(path);
}

// Two cameras of 8x6, written the way another program might: no "role" keys, no description
// on the colour pages.
std::vector<RawPage> twoCameraPages() {
  return {colourPage(8, 6, std::nullopt), depthPage(8, 6, cameraJson(0, 8, 6)),
          colourPage(8, 6, std::nullopt), depthPage(8, 6, cameraJson(1, 8, 6))};
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(Tiff3D, RoundTripsEightCamerasBitExact) {
  const Tiff3DFrame frame = makeFrame(8, 64, 48, 7);
  test::TempDir dir;
  const fs::path path = dir / "frame.tif";
  writeTiff3D(path, frame);
  const Tiff3DFrame back = readTiff3D(path);
  ASSERT_EQ(back.cameras.size(), 8u);
  for (std::size_t c = 0; c < 8; ++c) {
    const Tiff3DCamera& a = frame.cameras[c];
    const Tiff3DCamera& b = back.cameras[c];
    EXPECT_EQ(b.index, a.index);
    EXPECT_EQ(b.intrinsics.width, 64);
    EXPECT_EQ(b.intrinsics.height, 48);
    EXPECT_EQ(b.intrinsics.fx, a.intrinsics.fx);
    EXPECT_EQ(b.intrinsics.fy, a.intrinsics.fy);
    EXPECT_EQ(b.intrinsics.cx, a.intrinsics.cx);
    EXPECT_EQ(b.intrinsics.cy, a.intrinsics.cy);
    EXPECT_LT((b.T_rig_camera.matrix() - a.T_rig_camera.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_EQ(b.depth_m.size(), a.depth_m.size());
    // Bit for bit, so NaN stays NaN and 0 stays 0.
    EXPECT_EQ(std::memcmp(b.depth_m.data(), a.depth_m.data(), a.depth_m.size() * 4), 0);
    EXPECT_EQ(b.rgb, a.rgb);
  }
  std::size_t nans = 0, zeros = 0;
  for (float z : back.cameras[3].depth_m) {
    nans += std::isnan(z) ? 1 : 0;
    zeros += z == 0.0f ? 1 : 0;
  }
  EXPECT_GT(nans, 100u);  // about 10 % of 3072
  EXPECT_GT(zeros, 100u);
}

TEST(Tiff3D, CompressesWithDeflateAndPredictors) {
  // A smooth depth image must shrink: the floating-point predictor makes neighbours similar.
  Tiff3DFrame frame = makeFrame(1, 256, 128, 1);
  for (int v = 0; v < 128; ++v)
    for (int u = 0; u < 256; ++u)
      frame.cameras[0].depth_m[static_cast<std::size_t>(v * 256 + u)] = 3.0f + 0.001f * u;
  std::fill(frame.cameras[0].rgb.begin(), frame.cameras[0].rgb.end(), 90);
  const std::vector<std::byte> bytes = encodeTiff3D(frame);
  EXPECT_LT(bytes.size(), 256u * 128 * 7 / 10);
  const Tiff3DFrame back = parseTiff3D(bytes, "smooth.tif");
  EXPECT_EQ(back.cameras[0].depth_m, frame.cameras[0].depth_m);
}

TEST(Tiff3D, TiffinfoListsSixteenPages) {
  if (!fs::exists("/usr/bin/tiffinfo")) GTEST_SKIP() << "tiffinfo (libtiff-tools) not installed";
  test::TempDir dir;
  const fs::path path = dir / "frame.tif";
  writeTiff3D(path, makeFrame(8, 64, 48, 3));
  const test::CommandResult r = test::runCommand("/usr/bin/tiffinfo " + path.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // libtiff has no complaint about our file
  std::size_t pages = 0;
  for (std::size_t at = 0; (at = r.out.find("TIFF Directory at offset", at)) != std::string::npos;
       ++at)
    ++pages;
  EXPECT_EQ(pages, 16u);
  EXPECT_NE(r.out.find("Compression Scheme: AdobeDeflate"), std::string::npos);
  EXPECT_NE(r.out.find("Sample Format: IEEE floating point"), std::string::npos);
  EXPECT_NE(r.out.find("Predictor: floating point predictor 3 (0x3)"), std::string::npos);
  EXPECT_NE(r.out.find("Predictor: horizontal differencing 2 (0x2)"), std::string::npos);
  EXPECT_NE(r.out.find("ImageDescription: {\"camera\":7,\"role\":\"depth\",\"width\":64"),
            std::string::npos);
}

TEST(Tiff3D, CameraWithoutColourGetsGreyPage) {
  Tiff3DFrame frame = makeFrame(2, 5, 4, 2);
  frame.cameras[1].rgb.clear();
  const Tiff3DFrame back = parseTiff3D(encodeTiff3D(frame), "grey.tif");
  EXPECT_EQ(back.cameras[0].rgb, frame.cameras[0].rgb);
  EXPECT_EQ(back.cameras[1].rgb, std::vector<std::uint8_t>(60, 128));
}

TEST(Tiff3D, WriterRefusesBadFramesAndKeepsTheOldFile) {
  test::TempDir dir;
  const fs::path path = dir / "frame.tif";
  test::writeFile(path, "old");
  Tiff3DFrame frame = makeFrame(2, 5, 4, 2);
  frame.cameras[1].depth_m[7] = -1.0f;
  EXPECT_THROW(writeTiff3D(path, frame), std::invalid_argument);
  frame = makeFrame(2, 5, 4, 2);
  frame.cameras[1].index = 0;
  EXPECT_THROW(writeTiff3D(path, frame), std::invalid_argument);
  frame = makeFrame(2, 5, 4, 2);
  frame.cameras[0].intrinsics.fx = 0;
  EXPECT_THROW(writeTiff3D(path, frame), std::invalid_argument);
  EXPECT_THROW(writeTiff3D(path, Tiff3DFrame{}), std::invalid_argument);
  EXPECT_EQ(test::readFile(path), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

// Other writers: no "role", no colour description, uncompressed or LZW, strips or tiles
// (partial tiles at the edges), little- or big-endian.
struct Layout {
  std::uint16_t compression;
  std::uint32_t tile;
  const char* mode;
};

class Tiff3DLayouts : public ::testing::TestWithParam<Layout> {};

TEST_P(Tiff3DLayouts, AreRead) {
  const Layout l = GetParam();
  if (!TIFFIsCODECConfigured(l.compression)) GTEST_SKIP() << "codec not in this libtiff";
  std::vector<float> z(40 * 30);
  for (std::size_t i = 0; i < z.size(); ++i)
    z[i] = 0.25f * static_cast<float>(i % 97);
  z[5] = kNaN;
  std::vector<RawPage> pages = {colourPage(40, 30, R"({"camera": 4})"),
                                depthPage(40, 30, cameraJson(4, 40, 30), z)};
  for (RawPage& p : pages) {
    p.compression = l.compression;
    p.tile = l.tile;
  }
  const Tiff3DFrame f = parseTiff3D(test::asBytes(buildTiff(pages, l.mode)), "other.tif");
  ASSERT_EQ(f.cameras.size(), 1u);
  const Tiff3DCamera& cam = f.cameras[0];
  EXPECT_EQ(cam.index, 4);
  EXPECT_EQ(cam.intrinsics.fx, 40.0);
  EXPECT_EQ(cam.intrinsics.cy, 2.5);
  EXPECT_EQ(cam.T_rig_camera.translation().x(), 0.5);
  EXPECT_TRUE(std::isnan(cam.depth_m[5]));
  EXPECT_EQ(cam.depth_m[1199], 0.25f * (1199 % 97));
  EXPECT_EQ(cam.depthAt(39, 29), 0.25f * (1199 % 97));
  ASSERT_EQ(cam.rgb.size(), 3600u);
  for (std::size_t i = 0; i < cam.rgb.size(); ++i)
    ASSERT_EQ(cam.rgb[i], i * 7 % 251) << i;
}

INSTANTIATE_TEST_SUITE_P(Tiff3D, Tiff3DLayouts,
                         ::testing::Values(Layout{COMPRESSION_NONE, 0, "wl"},
                                           Layout{COMPRESSION_NONE, 16, "wb"},
                                           Layout{COMPRESSION_LZW, 16, "wl"},
                                           Layout{COMPRESSION_PACKBITS, 0, "wb"},
                                           Layout{COMPRESSION_ADOBE_DEFLATE, 32, "wb"}));

// ---------------------------------------------------------------------------------------------
// Bad input

TEST(Tiff3D, RejectsBytesThatAreNotATiff) {
  expectInputError("PK\x03\x04 this is a zip, not a tiff at all", "frame.tif",
                   "frame.tif: not a TIFF file");
  expectInputError("", "empty.tif", "empty.tif: not a TIFF file (0 bytes");
  // The right magic and nothing behind it.
  expectInputError(std::string("II*\0\xff\xff\xff\x0f", 8), "magic.tif",
                   "magic.tif: cannot read the first page (libtiff");
}

TEST(Tiff3D, RejectsTruncatedFilesQuietly) {
  const std::string whole = toString(encodeTiff3D(makeFrame(2, 16, 12, 5)));
  ASSERT_NO_THROW(parseTiff3D(test::asBytes(whole), "whole.tif"));
  // Every length short of the whole file, including the one that loses only the final NUL of
  // the last tag (libtiff alone would quietly drop that tag).
  testing::internal::CaptureStderr();
  for (std::size_t n = 0; n < whole.size(); ++n) {
    try {
      parseTiff3D(test::asBytes(whole.substr(0, n)), "cut.tif");
      ADD_FAILURE() << "accepted a file cut to " << n << " bytes";
    } catch (const InputError& e) {
      ASSERT_EQ(std::string(e.what()).rfind("cut.tif: ", 0), 0u) << e.what();
    }
  }
  // libtiff's messages go into the exception, not onto stderr.
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  expectInputError(whole.substr(0, 10), "cut.tif", "cut.tif: cannot read the first page (libtiff");
  expectInputError(whole.substr(0, whole.size() / 2), "cut.tif",
                   "cut.tif: the chain of pages is damaged or the file is truncated (libtiff");
  expectInputError(whole.substr(0, whole.size() * 9 / 10), "cut.tif",
                   "cut.tif: the chain of pages is damaged or the file is truncated (libtiff");
  expectInputError(whole.substr(0, whole.size() - 1), "cut.tif",
                   "cut.tif: page 3 (camera 1 depth): the value of tag 305 (Software) lies beyond "
                   "the end of the file; the file is truncated");
}

TEST(Tiff3D, KeepsLibtiffMessagesOfThreadsApart) {
  // Each handle has its own message collector, so parallel readers never see each other's
  // libtiff errors.
  const std::string whole = toString(encodeTiff3D(makeFrame(2, 16, 12, 5)));
  const std::string cut = whole.substr(0, whole.size() / 2);
  std::vector<std::string> failures(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      const std::string name = "thread" + std::to_string(t) + ".tif";
      for (int i = 0; i < 50; ++i) {
        try {
          parseTiff3D(test::asBytes(cut), name);
          failures[t] = "accepted";
        } catch (const InputError& e) {
          const std::string m = e.what();
          // Ours names the file first; libtiff's quoted message names its handle again.
          bool ok = m.rfind(name + ": the chain of pages", 0) == 0 &&
                    m.find(name, name.size()) != std::string::npos;
          for (int other = 0; other < 4; ++other)
            if (other != t && m.find("thread" + std::to_string(other)) != std::string::npos)
              ok = false;
          if (!ok) failures[t] = m;
        }
      }
    });
  }
  for (std::thread& t : threads)
    t.join();
  for (const std::string& f : failures)
    EXPECT_EQ(f, "");
}

TEST(Tiff3D, RejectsCorruptCompressedData) {
  std::string bytes = toString(encodeTiff3D(makeFrame(1, 32, 32, 9)));
  // Overwrite the middle of the depth page's first strip; its offset comes from libtiff.
  test::TempDir dir;
  test::writeFile(dir / "f.tif", bytes);
  TIFF* t = TIFFOpen((dir / "f.tif").c_str(), "r");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(TIFFSetDirectory(t, 1), 1);
  const std::uint64_t offset = TIFFGetStrileOffset(t, 0), count = TIFFGetStrileByteCount(t, 0);
  TIFFClose(t);
  ASSERT_GT(count, 64u);
  for (std::uint64_t i = offset + 8; i < offset + 40; ++i)
    bytes[i] = static_cast<char>(0xA5 ^ i);
  expectInputError(bytes, "corrupt.tif",
                   "corrupt.tif: page 1 (camera 0 depth): cannot decode strip 0 (libtiff");
}

// Patches ImageWidth and ImageLength of the first page in a little-endian classic TIFF.
void patchFirstPageSize(std::string& bytes, std::uint32_t w, std::uint32_t h) {
  auto u16 = [&](std::size_t at) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[at]) |
                                      static_cast<unsigned char>(bytes[at + 1]) << 8);
  };
  auto u32 = [&](std::size_t at) {
    return std::uint32_t{u16(at)} | std::uint32_t{u16(at + 2)} << 16;
  };
  const std::size_t ifd = u32(4);
  for (std::size_t e = 0; e < u16(ifd); ++e) {
    const std::size_t entry = ifd + 2 + 12 * e;
    const std::uint16_t tag = u16(entry), type = u16(entry + 2);
    if (tag != TIFFTAG_IMAGEWIDTH && tag != TIFFTAG_IMAGELENGTH) continue;
    const std::uint32_t v = tag == TIFFTAG_IMAGEWIDTH ? w : h;
    ASSERT_TRUE(type == TIFF_SHORT || type == TIFF_LONG);
    const std::size_t n = type == TIFF_SHORT ? 2 : 4;
    for (std::size_t b = 0; b < n; ++b)
      bytes[entry + 8 + b] = static_cast<char>(v >> (8 * b));
  }
}

TEST(Tiff3D, RefusesSizesTheFileCannotHold) {
  // 16384 x 16384 RGB claimed by a page whose data is 8x6: refused before anything is allocated.
  std::string bytes = buildTiff(twoCameraPages());
  patchFirstPageSize(bytes, 16384, 16384);
  expectInputError(bytes, "liar.tif",
                   "liar.tif: page 0 (colour): declares 805306368 bytes of pixels but the file "
                   "holds only");
  bytes = buildTiff(twoCameraPages());
  patchFirstPageSize(bytes, 16385, 6);
  expectInputError(bytes, "wide.tif",
                   "wide.tif: page 0 (colour): image is 16385x6; each side must be 1..16384");
}

struct BadPages {
  const char* name;
  std::function<void(std::vector<RawPage>&)> damage;
  const char* message;  // expected substring
};

void PrintTo(const BadPages& b, std::ostream* os) {
  *os << b.name;
}

class Tiff3DErrors : public ::testing::TestWithParam<BadPages> {};

TEST_P(Tiff3DErrors, NameFilePageAndProblem) {
  std::vector<RawPage> pages = twoCameraPages();
  GetParam().damage(pages);
  expectInputError(buildTiff(pages), "bad.tif", GetParam().message);
}

json withKey(json j, const char* key, json value) {
  j[key] = std::move(value);
  return j;
}

std::vector<float> depthWith(std::size_t at, float z) {
  std::vector<float> d(48, 2.0f);
  d[at] = z;
  return d;
}

INSTANTIATE_TEST_SUITE_P(
    Tiff3D, Tiff3DErrors,
    ::testing::Values(
        BadPages{"OddPageCount", [](auto& p) { p.pop_back(); },
                 "bad.tif: odd number of pages (3): each camera needs a colour page followed by a "
                 "depth page"},
        BadPages{"BadJson",
                 [](auto& p) {
                   p[2].description = R"({"camera": 1, "role": "color"})";
                   p[3].description = R"({"camera": 1, "fx": 40,)";
                 },
                 "bad.tif: page 3 (camera 1 depth): ImageDescription is not valid JSON: parse "
                 "error"},
        BadPages{"NumberOverflow",
                 [](auto& p) {
                   std::string j = cameraJson(0, 8, 6).dump();
                   j.replace(j.find("\"fx\":40.0"), 9, "\"fx\":4e400");
                   p[1].description = j;
                 },
                 "bad.tif: page 1 (depth): ImageDescription is not valid JSON: number overflow "
                 "parsing '4e400'"},
        BadPages{"MissingFx",
                 [](auto& p) {
                   json j = cameraJson(0, 8, 6);
                   j.erase("fx");
                   p[1].description = j.dump();
                 },
                 "bad.tif: page 1 (camera 0 depth): ImageDescription: missing key \"fx\""},
        BadPages{"NonRigidPose",
                 [](auto& p) {
                   p[3].description = withKey(cameraJson(1, 8, 6), "T_rig_camera",
                                              {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})
                                          .dump();
                 },
                 "bad.tif: page 3 (camera 1 depth): ImageDescription: \"T_rig_camera\": "
                 "rotation part is not orthonormal"},
        BadPages{
            "ShortPose",
            [](auto& p) {
              p[1].description = withKey(cameraJson(0, 8, 6), "T_rig_camera", {1, 0, 0, 0}).dump();
            },
            "\"T_rig_camera\" must be an array of 16 numbers"},
        BadPages{"JsonSizeMismatch",
                 [](auto& p) { p[1].description = cameraJson(0, 16, 6).dump(); },
                 "bad.tif: page 1 (camera 0 depth): ImageDescription says 16x6 but the page is "
                 "8x6"},
        BadPages{"PairSizeMismatch", [](auto& p) { p[2] = colourPage(8, 5, std::nullopt); },
                 "bad.tif: page 3 (camera 1 depth): is 8x6 but the colour page 2 before it is "
                 "8x5"},
        BadPages{"Uint16Depth",
                 [](auto& p) {
                   p[1].bits = 16;
                   p[1].format = SAMPLEFORMAT_UINT;
                   p[1].pixels.resize(96);
                 },
                 "bad.tif: page 1 (camera 0 depth): a depth page must hold 1 sample of 32-bit "
                 "float (SampleFormat IEEEFP), found 1 sample of 16-bit unsigned integer"},
        BadPages{"DepthBeforeColour", [](auto& p) { std::swap(p[0], p[1]); },
                 "bad.tif: page 0 (camera 0 colour): expected the colour page of a camera (3 "
                 "samples of 8-bit unsigned integer, RGB), found 1 sample of 32-bit float; each "
                 "camera's colour page must come before its depth page"},
        BadPages{"RoleContradictsSamples",
                 [](auto& p) {
                   p[1].description = withKey(cameraJson(0, 8, 6), "role", "color").dump();
                 },
                 "bad.tif: page 1 (camera 0 depth): ImageDescription says role \"color\" but the "
                 "page holds 1 sample of 32-bit float"},
        BadPages{"NoDescription", [](auto& p) { p[3].description.reset(); },
                 "bad.tif: page 3 (depth): has no ImageDescription"},
        BadPages{"DuplicateCamera", [](auto& p) { p[3].description = cameraJson(0, 8, 6).dump(); },
                 "bad.tif: page 3 (camera 0 depth): camera 0 appears twice (also on page 1)"},
        BadPages{"CameraMismatchInPair",
                 [](auto& p) { p[2].description = R"({"camera": 5, "role": "color"})"; },
                 "bad.tif: page 3 (camera 1 depth): camera 1 does not match camera 5 of the "
                 "colour page 2 before it"},
        BadPages{"ZeroFocalLength",
                 [](auto& p) { p[1].description = withKey(cameraJson(0, 8, 6), "fy", 0).dump(); },
                 "\"fx\" and \"fy\" must be positive"},
        BadPages{
            "StringNumber",
            [](auto& p) { p[1].description = withKey(cameraJson(0, 8, 6), "cx", "3.5").dump(); },
            "page 1 (camera 0 depth): ImageDescription: \"cx\" must be a number"},
        BadPages{
            "FractionalCamera",
            [](auto& p) { p[1].description = withKey(cameraJson(0, 8, 6), "camera", 0.5).dump(); },
            "ImageDescription: \"camera\" must be an integer in 0..65535"},
        BadPages{"NegativeDepth",
                 [](auto& p) { p[3] = depthPage(8, 6, cameraJson(1, 8, 6), depthWith(13, -2)); },
                 "bad.tif: page 3 (camera 1 depth): pixel (u 5, v 1) has depth -2 m; depth must "
                 "be positive, or 0 or NaN for no measurement"},
        BadPages{"InfiniteDepth",
                 [](auto& p) {
                   p[1] = depthPage(8, 6, cameraJson(0, 8, 6),
                                    depthWith(47, std::numeric_limits<float>::infinity()));
                 },
                 "bad.tif: page 1 (camera 0 depth): pixel (u 7, v 5) has depth inf m"},
        BadPages{"GreyColourPage",
                 [](auto& p) {
                   p[0].samples = 1;
                   p[0].photometric = PHOTOMETRIC_MINISBLACK;
                   p[0].pixels.resize(48);
                 },
                 "bad.tif: page 0 (colour): expected the colour page of a camera (3 samples of "
                 "8-bit unsigned integer, RGB), found 1 sample of 8-bit unsigned integer"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Tiff3D, AcceptsNegativeZeroAndNanAsNoMeasurement) {
  std::vector<RawPage> pages = twoCameraPages();
  std::vector<float> d = depthWith(0, -0.0f);
  d[1] = kNaN;
  pages[1] = depthPage(8, 6, cameraJson(0, 8, 6), d);
  const Tiff3DFrame f = parseTiff3D(test::asBytes(buildTiff(pages)), "ok.tif");
  EXPECT_EQ(pointsInCameraFrame(f.cameras[0]).size(), 46u);
}

// ---------------------------------------------------------------------------------------------
// Points

TEST(Tiff3D, PointsInRigFrameRecoverAPlane) {
  // A 40x30 camera, fx 50, fy 60, principal point at the image centre, facing a plane 2.5 m
  // ahead. Its rig pose, a +90 deg turn about y, maps camera z to rig +x and camera x to rig -z,
  // then shifts by (1, 2, 3).
  Tiff3DCamera cam;
  cam.index = 3;
  cam.intrinsics = {40, 30, 50.0, 60.0, 19.5, 14.5};
  cam.depth_m.assign(1200, 2.5f);
  cam.depth_m[0] = 0.0f;
  cam.depth_m[1] = kNaN;
  cam.T_rig_camera.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  cam.T_rig_camera.translation() = Eigen::Vector3d(1, 2, 3);

  const PointCloud in_camera = pointsInCameraFrame(cam);
  ASSERT_EQ(in_camera.size(), 1198u);
  EXPECT_FALSE(in_camera.hasColor());
  // Pixel (2, 0): X = (2 - 19.5) 2.5 / 50 = -0.875, Y = (0 - 14.5) 2.5 / 60 = -0.604167.
  EXPECT_FLOAT_EQ(in_camera.points[0].x(), -0.875f);
  EXPECT_FLOAT_EQ(in_camera.points[0].y(), -0.6041667f);
  EXPECT_FLOAT_EQ(in_camera.points[0].z(), 2.5f);
  // The last pixel (39, 29): X = 19.5 * 0.05 = 0.975, Y = 14.5 * 2.5 / 60 = 0.604167.
  EXPECT_FLOAT_EQ(in_camera.points.back().x(), 0.975f);
  EXPECT_FLOAT_EQ(in_camera.points.back().y(), 0.6041667f);

  Tiff3DFrame frame;
  frame.cameras.push_back(cam);
  const PointCloud in_rig = pointsInRigFrame(frame);
  ASSERT_EQ(in_rig.size(), 1198u);
  EXPECT_EQ(in_rig.origin, Eigen::Vector3d::Zero());
  // Camera z is rig +x, camera x is rig -z, camera y is rig y: the plane is x = 1 + 2.5.
  for (const Eigen::Vector3f& p : in_rig.points)
    ASSERT_NEAR(p.x(), 3.5f, 1e-6f);
  EXPECT_NEAR(in_rig.points[0].y(), 2 - 0.6041667, 1e-6);
  EXPECT_NEAR(in_rig.points[0].z(), 3 + 0.875, 1e-6);
  const Bounds3d b = bounds(in_rig);
  EXPECT_NEAR(b.min.y(), 2 - 0.6041667, 1e-6);
  EXPECT_NEAR(b.max.y(), 2 + 0.6041667, 1e-6);
  EXPECT_NEAR(b.min.z(), 3 - 0.975, 1e-6);
  EXPECT_NEAR(b.max.z(), 3 + 0.975, 1e-6);
}

TEST(Tiff3D, PointsTakeStrideAndColour) {
  Tiff3DFrame frame = makeFrame(2, 10, 8, 4);
  for (auto& cam : frame.cameras)
    std::fill(cam.depth_m.begin(), cam.depth_m.end(), 1.0f);
  frame.cameras[0].rgb[3 * 22 + 1] = 200;  // pixel (2, 2), green
  frame.cameras[1].rgb.clear();
  const PointCloud all = pointsInRigFrame(frame);
  EXPECT_EQ(all.size(), 160u);
  ASSERT_EQ(all.rgb.size(), 160u);
  const PointCloud sparse = pointsInRigFrame(frame, 2);
  ASSERT_EQ(sparse.size(), 40u);  // 5 x 4 per camera
  // Camera 0 with stride 2: the 7th point is pixel (2, 2).
  EXPECT_EQ(sparse.rgb[6][1], 200);
  EXPECT_EQ(sparse.rgb[39], (std::array<std::uint8_t, 3>{128, 128, 128}));
  EXPECT_THROW(pointsInRigFrame(frame, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sw
