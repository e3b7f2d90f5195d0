#pragma once
// The result of comparing two volumes (DESIGN.md, "changes.json"): measured changes of the shaft
// wall, the areas only one campaign saw, and the detection limit that was used. Plain structs:
// they cross from core to the UI and the report.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sw {

// DESIGN.md, "Conventions": a gain is material added to the shaft's free space, a loss is
// material removed.
enum class ChangeKind { Gain, Loss };
const char* toString(ChangeKind kind);

// The colour of each kind (RGB) in every picture of a change: the developed view, the
// cross-sections, the slice viewer, the 3D view and the change list. Neither occurs in the
// red/blue slice colours or the red-white-blue displacement scale.
inline constexpr std::array<std::uint8_t, 3> kGainRgb = {170, 0, 170};
inline constexpr std::array<std::uint8_t, 3> kLossRgb = {0, 135, 60};
constexpr std::array<std::uint8_t, 3> kindRgb(ChangeKind kind) {
  return kind == ChangeKind::Gain ? kGainRgb : kLossRgb;
}

// An oriented box in the reference campaign's world: `axes` holds the unit axes as rows, `extent`
// the full side lengths along them (metres).
struct Box3 {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

struct DetectedChange {
  int id = 0;  // 1, 2, ... by depth
  ChangeKind kind = ChangeKind::Gain;
  Box3 box;  // PCA box of the changed surface points of both volumes
  // Displacement of the wall, metres, as magnitudes in the direction of `kind` (changes.json
  // writes them like truth.json does). Per point it is the reference's signed distance at the
  // current surface (positive in front of the reference wall: gain).
  double max_displacement_m = 0;   // 95th percentile of the points' |displacement|
  double mean_displacement_m = 0;  // mean |displacement|
  double area_m2 = 0;              // footprint on the wall
  double volume_m3 = 0;            // material gained or lost
  // area x (mean displacement - threshold): the volume by which the change stands out of the
  // noise, which the false-alarm limit tests (DetectionLimit::min_excess_volume_m3).
  double excess_volume_m3 = 0;
  double depth_m = 0;           // depth of the box centre below the collar (-z)
  double bearing_deg = 0;       // of the centre about the shaft axis, clockwise from north
  double score = 0;             // 0 .. 1, how far the change stands above the detection limit
  std::size_t voxels = 0;       // changed voxels
  double z_min = 0, z_max = 0;  // world z range of the changed voxels
  // How far the change stands out of the campaigns' own points (PointCheck.h), metres; unset
  // where it was not checked. Optional in changes.json.
  std::optional<double> point_standout_m;
};

// An area where one campaign saw the wall and the other saw nothing: never a change.
struct UncoveredArea {
  std::string seen_by;  // "reference" or "current"
  Box3 box;
  double area_m2 = 0;
  double depth_m = 0;
  double bearing_deg = 0;
  double z_min = 0, z_max = 0;
};

// How the detection limit was found (METHOD.md, the M3C2-style level of detection):
// LoD95 = 1.96 * (surface_noise + registration), with the surface noise of both volumes measured
// together where their walls agree.
struct DetectionLimit {
  double surface_noise_m = 0;  // robust sigma of the smoothed difference on unchanged wall
  double bias_m = 0;           // its median: a systematic offset between the volumes
  double misfit_m = 0;        // systematic misfit of the unchanged wall beyond the noise (measured)
  double registration_m = 0;  // registration error used
  std::string registration_source;  // "given" (e.g. by the alignment) or "measured" (misfit_m)
  double lod95_m = 0;               // the level of detection
  double threshold_m = 0;           // the threshold actually used
  bool fixed = false;               // the threshold was given, not computed
  std::size_t samples = 0;          // wall voxels the surface noise was measured on
  // The largest lateral shift between the volumes taken out of the wall difference before the
  // comparison (a metre of shaft at a time; 0 when none could be measured).
  double lateral_shift_max_m = 0;
  // The false-alarm limit on a change's excess volume, area x (mean displacement - threshold),
  // from the tail of every cluster the threshold gave (ChangeConfig::false_rate_per_100m).
  std::size_t clusters = 0;         // clusters measured: the population of the tail
  double excess_scale_m3 = 0;       // the scale of its exponential tail (0: not fitted)
  double min_excess_volume_m3 = 0;  // the limit a change must reach (0: none)
  std::size_t below_excess = 0;     // clusters above the splinter area that it turned away
  // The minimum weight used (ChangeConfig::min_weight, lowered to what three quarters of the
  // sparser volume's wall voxels reach where that is less), and those weights per volume.
  // Optional in changes.json; 0 when absent.
  int min_weight_used = 0;
  int reference_wall_weight = 0, current_wall_weight = 0;
  // Whether the changes were checked against the campaigns' own points (PointCheck.h): only
  // where the campaigns themselves were at hand, not for two volume files. Optional in
  // changes.json; false when absent.
  bool points_checked = false;
};

struct CoverageSummary {
  double compared_m2 = 0;        // reference wall compared with the current
  double reference_only_m2 = 0;  // reference wall the current did not see
  double current_only_m2 = 0;    // current wall the reference did not see
  // Reference wall both saw, but too few times to compare (min_typical_weight, min_weight_ratio):
  // not in compared_m2. Optional in changes.json ("sparse_m2"), 0 when absent.
  double sparse_m2 = 0;
};

struct ChangeSet {
  DetectionLimit limit;
  CoverageSummary coverage;
  std::vector<DetectedChange> changes;
  std::vector<UncoveredArea> uncovered;
  // Changes of the volumes that the campaigns' own points do not show (PointCheck.h), numbered
  // apart from `changes`. Optional in changes.json ("dismissed").
  std::vector<DetectedChange> dismissed;
  double z_min = 0, z_max = 0;  // world z range compared
  double seconds = 0;
};

}  // namespace sw
