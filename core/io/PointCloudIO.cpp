// Picks a point-cloud reader by file extension and runs it on the memory-mapped file.
#include "core/io/PointCloudIO.h"

#include <string>

#include "core/util/Error.h"
#include "core/util/FileIO.h"

namespace sw {

CloudFormat cloudFormatFromPath(const std::filesystem::path& path) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".ply") return CloudFormat::Ply;
  if (ext == ".pcd") return CloudFormat::Pcd;
  if (ext == ".xyz" || ext == ".txt" || ext == ".csv" || ext == ".pts") return CloudFormat::Xyz;
  if (ext == ".las") return CloudFormat::Las;
  if (ext == ".laz")
    throw InputError(displayName(path),
                     "LAZ (compressed LAS) is not supported; decompress it to .las first, e.g. "
                     "with laszip or PDAL");
  throw InputError(displayName(path),
                   (ext.empty() ? std::string("no file extension")
                                : "unknown point-cloud extension \"" + ext + "\"") +
                       " (supported: .ply, .pcd, .xyz, .txt, .csv, .pts, .las)");
}

PointCloud readPointCloud(const std::filesystem::path& path, const CloudReadOptions& options) {
  const CloudFormat format = cloudFormatFromPath(path);  // before opening: a bad name fails fast
  const MappedFile file(path);
  const std::string name = displayName(path);
  switch (format) {
    case CloudFormat::Ply:
      return parsePly(file.bytes(), name, options);
    case CloudFormat::Pcd:
      return parsePcd(file.bytes(), name, options);
    case CloudFormat::Xyz:
      return parseXyz(file.bytes(), name, options);
    case CloudFormat::Las:
      return parseLas(file.bytes(), name, options);
  }
  throw InputError(name, "unsupported point-cloud format");
}

}  // namespace sw
