// The zero crossings of a volume as oriented points: the vertices marching cubes would place on
// every crossing edge between two observed voxels, without the need for a complete cell.
// Same two passes as Mesh.cpp: count per block, then write at the block's offset.
#include <stdexcept>

#include "core/tsd/MarchingCubesLattice.h"
#include "core/tsd/Mesh.h"

namespace sw {

SurfacePoints extractSurfacePoints(const TsdVolume& volume, Progress& progress) {
  SurfacePoints out;
  out.origin = volume.origin();
  const std::size_t n = volume.blockCount();
  if (n == 0) return out;
  ProgressCounter counter(progress, "extracting surface points", 3 * n);
  const std::vector<mc::BlockBits> bits = mc::computeBlockBits(volume);
  counter.add(n);

  std::vector<mc::EdgeBits> edges;
  mc::resizeForOutput(edges, n);
  mc::forEachBlock(n, progress, counter, [&](std::uint32_t slot) {
    mc::Neighbourhood nb;
    if (!nb.loadForward(volume, slot, bits)) return;
    mc::PaddedBits padded;
    padded.fill(nb, bits);  // the -x/-y/-z rows stay empty; crossings need only +neighbours
    edges[slot] = mc::crossingEdges(padded, false);
  });

  std::vector<std::size_t> first(n + 1);
  for (std::size_t s = 0; s < n; ++s)
    first[s + 1] = first[s] + edges[s].count();
  mc::resizeForOutput(out.points, first.back());
  mc::resizeForOutput(out.normals, first.back());

  const float voxel_size = volume.voxelSize();
  mc::forEachBlock(n, progress, counter, [&](std::uint32_t slot) {
    if (first[slot + 1] == first[slot]) return;
    mc::Neighbourhood nb;
    nb.loadForward(volume, slot, bits);
    nb.loadRest(volume);  // the gradient looks one voxel behind the block too
    std::size_t i = first[slot];
    mc::forEachEdgeVertex(nb, edges[slot], voxel_size,
                          [&](int, int, int, int, const mc::EdgeVertex& v) {
                            out.points[i] = v.position;
                            out.normals[i] = v.normal;
                            ++i;
                          });
  });
  return out;
}

}  // namespace sw
