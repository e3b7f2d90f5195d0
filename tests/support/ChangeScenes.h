#pragma once
// Simulated campaign pairs fused into two volumes and compared: the scenes with known answers
// that the change-detection tests of the default and the slow suite share.
#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "core/change/ChangeDetection.h"
#include "core/sim/SimConfig.h"
#include "core/sim/Truth.h"
#include "core/tsd/Fusion.h"

namespace sw::test {

struct ComparedScene {
  sim::Truth truth;
  ChangeSet changes;
  double fuse_seconds = 0;
};

// Simulates `config`, fuses the reference from its own poses and the current from the poses a
// perfect alignment gives (truth: current_T_world_sensor_in_ref) on the reference's lattice, and
// compares them, and checks the changes against both campaigns' points when
// `change.point_check` (as `inspect` does). `label` heads a printed table of the detections.
// `current_frames` > 0 keeps only the first that many current frames (a campaign that stopped
// early).
// `pose_error` (when given) then changes each current frame's pose (its index, the pose in the
// reference's world): an alignment error of known size.
ComparedScene simulateAndCompare(
    const sim::SimConfig& config, const std::string& label, const ChangeConfig& change = {},
    const FuseConfig& fuse = {}, std::size_t current_frames = 0,
    const std::function<void(std::size_t, Eigen::Isometry3d&)>& pose_error = {});

}  // namespace sw::test
