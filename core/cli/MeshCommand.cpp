// shaftwatch mesh VOLUME --out MESH.ply [--relative]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"

namespace sw::cli {

int runMesh(const std::vector<std::string>& args, Progress& progress) {
  const Args a(args,
               {{"--out", "MESH.ply", "PLY file to write (binary, with normals and faces)"},
                {"--relative", "",
                 "float coordinates relative to the volume origin (a \"comment origin\" line) "
                 "instead of absolute double coordinates"}},
               1, 1);
  const std::filesystem::path out = a.required("--out");
  checkOutputFile("--out", out);
  const std::filesystem::path volume_path = a.positional()[0];
  MeshPlyOptions options;
  options.absolute_double = !a.flag("--relative");

  const auto start = std::chrono::steady_clock::now();
  const LoadedVolume loaded = loadVolume(volume_path, progress);
  const TsdVolume& volume = loaded.volume;
  const TriangleMesh mesh = extractMesh(volume, progress);
  if (mesh.empty()) {
    const std::size_t blocks = volume.blockCount();
    throw std::runtime_error(displayName(volume_path) + " has no surface to mesh: its " +
                             std::to_string(blocks) +
                             (blocks == 1 ? " block holds " : " blocks hold ") +
                             std::to_string(volume.observedVoxelCount()) +
                             " observed voxels but no cell of eight observed voxels with a zero "
                             "crossing; no mesh written");
  }
  progress.update("writing mesh", 0.0);
  writeMeshPly(out, mesh, options);
  progress.update("writing mesh", 1.0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const Bounds3d b = bounds(mesh);
  const Eigen::Vector3d size = b.max - b.min;
  std::printf("meshed %s into %s\n", volume_path.string().c_str(), out.string().c_str());
  std::printf("  %zu triangles, %zu vertices%s, surface area %.3f m^2\n", mesh.triangles.size(),
              mesh.vertices.size(), mesh.colors.empty() ? "" : " with colour", surfaceArea(mesh));
  std::printf("  extent %.3f x %.3f x %.3f m, from (%.3f, %.3f, %.3f) to (%.3f, %.3f, %.3f)\n",
              size.x(), size.y(), size.z(), b.min.x(), b.min.y(), b.min.z(), b.max.x(), b.max.y(),
              b.max.z());
  std::printf("  %.2f s (load, extract, write); %s coordinates\n", seconds,
              options.absolute_double ? "absolute double" : "relative float");
  return 0;
}

}  // namespace sw::cli
