#pragma once
// The signed displacement of a current surface against the reference volume, per vertex, for the
// 3D view's displacement colouring. Plain core data in and out (no Qt, no VTK), so that the
// caller runs it on a worker thread.

#include <vector>

#include "core/tsd/Mesh.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

struct VertexDisplacementConfig {
  // Beyond the truncation band the reference's tsd only says "at least a truncation away"; its
  // wall is then searched for along the current vertex normal up to this far (metres), as the
  // developed view does (DevelopedViewConfig::max_follow_m).
  double max_follow_m = 0.5;
};

// Per current-mesh vertex: the reference's signed distance there (metres, DESIGN.md conventions:
// positive in front of the reference wall, i.e. material gained in the shaft space), NaN where
// the reference did not observe. A vertex whose reference tsd is saturated and whose reference
// wall lies beyond max_follow_m gets +-max_follow_m. Runs in parallel (TBB, the caller's arena);
// reports progress and throws Cancelled when cancelled.
std::vector<float> vertexDisplacement(const TsdVolume& reference, const TriangleMesh& current,
                                      const VertexDisplacementConfig& config = {},
                                      Progress& progress = NullProgress::instance());

}  // namespace sw
