#pragma once
// Surface extraction from a TsdVolume: marching cubes over the sparse blocks, and the zero
// crossings of the volume as points with normals.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/geometry/PointCloud.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

// Vertices relative to `origin` (world, metres), like PointCloud.
struct TriangleMesh {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;                 // unit, pointing into free space
  std::vector<std::array<std::uint8_t, 3>> colors;      // empty unless the volume has colour
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from free space

  Eigen::Vector3d absolute(std::size_t i) const { return origin + vertices[i].cast<double>(); }
  bool empty() const { return triangles.empty(); }
};

// Sum of the triangle areas, m^2.
double surfaceArea(const TriangleMesh& mesh);
// Bounds of the vertices, absolute world coordinates.
Bounds3d bounds(const TriangleMesh& mesh);

// Marching cubes on the voxel-centre lattice (case table: MarchingCubes.h). A cell yields
// triangles only when all eight of its corners were observed. Vertices on an edge are shared by
// every cell around it, also across block borders, so the mesh has no cracks; a vertex lies on
// the edge where the linearly interpolated tsd is zero. Its normal is the tsd gradient there
// (along the edge the slope of the interpolated tsd, across it the central differences at the
// two voxels, interpolated alike), colour is interpolated the same way. `origin` is the volume's
// origin. A voxel with tsd exactly 0 counts as free space, so a vertex can sit on a voxel and a
// triangle can have zero area; triangles still share their edges by index, so the connectivity
// is the same as anywhere else.
//
// Runs in parallel over blocks with TBB (in the caller's task arena). The output is the same
// for any number of threads: vertices come block by block in slot order, and within a block in
// the order (edge axis, z, y, x) of their edge's start voxel; triangles come block by block and
// cell by cell (z, y, x). Reports progress per block and throws Cancelled between chunks of
// blocks when a cancel is requested. An empty result (no surface) is not an error here.
TriangleMesh extractMesh(const TsdVolume& volume, Progress& progress = NullProgress::instance());

struct MeshPlyOptions {
  // Absolute double coordinates (what most viewers expect). Otherwise float coordinates relative
  // to the origin, which is then recorded in a "comment origin X Y Z" line, the convention of
  // writePly that readPointCloud understands (so the origin is not written with absolute
  // coordinates: a reader would add it twice).
  bool absolute_double = true;
};

// Binary little-endian PLY: element vertex with x y z (double or float), nx ny nz (float),
// optional red green blue (uchar), then element face with "property list uchar int
// vertex_indices". Written atomically. Throws std::runtime_error for a mesh with more vertices
// than an int can index.
void writeMeshPly(const std::filesystem::path& path, const TriangleMesh& mesh,
                  const MeshPlyOptions& options = {});

// Every zero crossing of the tsd between two observed neighbouring voxels (along x, y and z),
// located by linear interpolation along the voxel edge, with the normal from the tsd gradient.
// World axes, relative to `origin` (the volume's origin). Unlike the mesh, no observed cell is
// needed around the edge.
struct SurfacePoints {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3f> points;   // relative to origin
  std::vector<Eigen::Vector3f> normals;  // unit, pointing into free space
};
// Order and threading as for extractMesh: points block by block in slot order, within a block in
// the order (edge axis, z, y, x).
SurfacePoints extractSurfacePoints(const TsdVolume& volume,
                                   Progress& progress = NullProgress::instance());

// The same zero crossings a stretch of height at a time, for volumes too long to hold all of
// their points at once: a shaft a kilometre deep at 2 cm has some 70 million (1.7 GB). The
// volume must outlive this and stay unchanged.
class SurfacePointStretches {
 public:
  // Sorts the blocks by height and computes their occupancy masks: about 140 bytes a block,
  // against some 900 for extractSurfacePoints' points and edge masks.
  explicit SurfacePointStretches(const TsdVolume& volume);
  SurfacePointStretches(TsdVolume&&) = delete;  // it keeps a reference
  ~SurfacePointStretches();
  SurfacePointStretches(const SurfacePointStretches&) = delete;
  SurfacePointStretches& operator=(const SurfacePointStretches&) = delete;

  const TsdVolume& volume() const { return volume_; }
  // World z bounds of every point the blocks can hold; +inf and -inf for an empty volume.
  double zMin() const;
  double zMax() const;
  // The height from world z up (or down) whose block layers hold about `blocks` blocks, at
  // least one layer: stretches stay near that size where blocks crowd (a station, specks above
  // the collar) as where they are sparse.
  double heightAbove(double z_world, std::size_t blocks) const;
  double heightBelow(double z_world, std::size_t blocks) const;
  // How many steps of `step_m` from world z up fit in heightAbove(z_world, blocks): at least 1,
  // at most `at_most` (the rows or bins left), so that a stretch holds whole ones.
  std::size_t stepsAbove(double z_world, std::size_t blocks, double step_m,
                         std::size_t at_most) const;
  // The points of extractSurfacePoints whose world z (origin.z() + point.z(), in double) lies in
  // [z_lo, z_hi], in the same order. Runs in parallel; throws Cancelled when a cancel is
  // requested, std::invalid_argument for a NaN bound.
  SurfacePoints extract(double z_lo_world, double z_hi_world,
                        const Progress& progress = NullProgress::instance()) const;

 private:
  struct Index;
  double layerM() const;                      // height of a block layer (metres)
  std::size_t layerAt(double z_world) const;  // clamped to the layers held
  const TsdVolume& volume_;
  std::unique_ptr<Index> index_;
};

}  // namespace sw
