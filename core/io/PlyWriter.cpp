// PLY and XYZ writers (the readers are in PlyReader.cpp and XyzReader.cpp).
#include <bit>
#include <cstdio>
#include <ostream>
#include <vector>

#include "core/io/ByteCursor.h"
#include "core/io/PointCloudIO.h"
#include "core/util/FileIO.h"

namespace sw {
namespace {

template <typename T>
void putBinary(std::vector<char>& buf, T v, bool big_endian) {
  if (big_endian != (std::endian::native == std::endian::big)) v = ByteCursor::byteswapValue(v);
  const auto* p = reinterpret_cast<const char*>(&v);
  buf.insert(buf.end(), p, p + sizeof(T));
}

}  // namespace

void writePly(const std::filesystem::path& path, const PointCloud& cloud,
              const PlyWriteOptions& options) {
  const bool has_i = cloud.hasIntensity(), has_rgb = cloud.hasColor();
  const char* coord = options.double_precision ? "double" : "float";
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "ply\nformat "
        << (options.encoding == PlyEncoding::Ascii                ? "ascii"
            : options.encoding == PlyEncoding::BinaryLittleEndian ? "binary_little_endian"
                                                                  : "binary_big_endian")
        << " 1.0\ncomment written by ShaftWatch " << SHAFTWATCH_VERSION << "\n";
    if (!options.absolute && !cloud.origin.isZero()) {
      char line[160];
      std::snprintf(line, sizeof line, "comment origin %.17g %.17g %.17g\n", cloud.origin.x(),
                    cloud.origin.y(), cloud.origin.z());
      out << line;
    }
    out << "element vertex " << cloud.size() << "\n";
    out << "property " << coord << " x\nproperty " << coord << " y\nproperty " << coord << " z\n";
    if (has_i) out << "property float intensity\n";
    if (has_rgb) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out << "end_header\n";

    const bool big = options.encoding == PlyEncoding::BinaryBigEndian;
    std::vector<char> buf;
    char line[256];
    constexpr std::size_t kChunk = 1 << 16;
    for (std::size_t start = 0; start < cloud.size(); start += kChunk) {
      buf.clear();
      const std::size_t end = std::min(cloud.size(), start + kChunk);
      for (std::size_t i = start; i < end; ++i) {
        const Eigen::Vector3d p =
            options.absolute ? cloud.absolute(i) : cloud.points[i].cast<double>();
        if (options.encoding == PlyEncoding::Ascii) {
          int n = options.double_precision
                      ? std::snprintf(line, sizeof line, "%.17g %.17g %.17g", p.x(), p.y(), p.z())
                      : std::snprintf(line, sizeof line, "%.9g %.9g %.9g", p.x(), p.y(), p.z());
          if (has_i)
            n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " %.9g",
                               static_cast<double>(cloud.intensity[i]));
          if (has_rgb)
            n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " %u %u %u",
                               cloud.rgb[i][0], cloud.rgb[i][1], cloud.rgb[i][2]);
          buf.insert(buf.end(), line, line + n);
          buf.push_back('\n');
        } else {
          for (int k = 0; k < 3; ++k) {
            if (options.double_precision)
              putBinary(buf, p[k], big);
            else
              putBinary(buf, static_cast<float>(p[k]), big);
          }
          if (has_i) putBinary(buf, cloud.intensity[i], big);
          if (has_rgb) buf.insert(buf.end(), cloud.rgb[i].begin(), cloud.rgb[i].end());
        }
      }
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    }
  });
}

void writeXyz(const std::filesystem::path& path, const PointCloud& cloud) {
  writeFileAtomically(path, [&](std::ostream& out) {
    char line[128];
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = cloud.absolute(i);
      const int n = std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      out.write(line, n);
    }
  });
}

}  // namespace sw
