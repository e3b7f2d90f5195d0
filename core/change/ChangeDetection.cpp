#include "core/change/ChangeDetection.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/change/ChangeClusters.h"
#include "core/tsd/Slice.h"

namespace sw {

const char* toString(ChangeKind kind) {
  return kind == ChangeKind::Gain ? "gain" : "loss";
}

void ChangeConfig::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (threshold_m && !(std::isfinite(*threshold_m) && *threshold_m > 0))
    bad("threshold must be a positive number of metres");
  if (registration_m && !(std::isfinite(*registration_m) && *registration_m >= 0))
    bad("registration error must be zero or a positive number of metres");
  if (!(std::isfinite(min_threshold_m) && min_threshold_m >= 0))
    bad("minimum threshold must be zero or positive");
  if (!(std::isfinite(min_area_m2) && min_area_m2 >= 0)) bad("minimum area must be >= 0 m2");
  if (!(std::isfinite(false_rate_per_100m) && false_rate_per_100m >= 0 &&
        false_rate_per_100m <= 100))
    bad("false-change rate must be 0 .. 100 per 100 m");
  if (!(std::isfinite(min_uncovered_area_m2) && min_uncovered_area_m2 >= 0))
    bad("minimum uncovered area must be >= 0 m2");
  if (!(std::isfinite(merge_gap_m) && merge_gap_m >= 0 && merge_gap_m <= 5))
    bad("merge gap must be between 0 and 5 m");
  if (!(std::isfinite(join_gap_m) && join_gap_m >= 0 && join_gap_m <= 5))
    bad("join gap must be between 0 and 5 m");
  if (!(std::isfinite(smoothing_m) && smoothing_m >= 0 && smoothing_m <= 1))
    bad("smoothing window must be between 0 and 1 m");
  if (opening_px < 0 || opening_px > 5) bad("opening radius must be 0 .. 5 pixels");
  if (closing_px < 0 || closing_px > 5) bad("closing radius must be 0 .. 5 pixels");
  if (!(std::isfinite(max_displacement_m) && max_displacement_m > 0 && max_displacement_m <= 10))
    bad("maximum displacement must be between 0 and 10 m");
  if (min_weight < 1 || min_weight > 65535) bad("minimum weight must be 1 .. 65535");
  if (!(min_weight_ratio >= 0 && min_weight_ratio <= 1)) bad("minimum weight ratio must be 0 .. 1");
  if (!(min_typical_weight > 0 && min_typical_weight <= 1))
    bad("minimum typical weight fraction must be in (0, 1]");
}

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// |tsd| below which a voxel lies at a wall: a third of the truncation, one voxel at the default
// of three.
constexpr float kWallTsd = 1.0f / 3.0f;
// Wall pixels that share their observations: a 4 x 4 patch (8 cm at 2 cm voxels, the footprint
// of a few range-image pixels at a shaft's range, over which fused tsd errors are correlated)
// counts as one sample in the local standard error of the averaged difference.
constexpr float kCorrelatedPixels = 16.0f;
// The height of shaft over which one lateral shift between the volumes is fitted
// (estimateLateralShifts): a frame's reach along the shaft, about a metre.
constexpr double kLateralBandM = 1.0;
// The least spread of the walls' normals (the smaller eigenvalue of their 2 x 2 second moment;
// 0.5 for a full circle) with which a shift is told apart from a bias.
constexpr double kMinNormalSpread = 0.1;
// Where the robust fit of a lateral shift stops: a step smaller than this (metres).
constexpr double kShiftConvergedM = 1e-5;
// The least slope of a wall against the slice plane that a slice compares: sin(30 deg).
constexpr float kMinWallSlope = 0.5f;

// The quantised tsd of a voxel observed only as free space.
constexpr std::int16_t kFreeTsdQ = static_cast<std::int16_t>(Voxel::kScale);

// Reads a volume in the reference's voxel lattice: `offset` = (current origin - reference
// origin) / voxel, so reference voxel v is voxel v - offset of the other volume. Caches the last
// block, since callers walk along x.
class LatticeReader {
 public:
  LatticeReader(const TsdVolume& volume, const Eigen::Vector3i& offset, int min_weight)
      : volume_(volume), offset_(offset), min_weight_(min_weight) {}

  // The tsd the campaign knows at reference voxel v: the fused value, +1 for a cell it saw
  // through or a voxel fused too few times to count whose every observation was free space
  // (one truncation or more in front of the wall: its tsd is exactly +1), NaN when it knows
  // nothing. Free space, unlike a fused distance, carries no bias of the directions it was seen
  // from, so a few observations of it suffice.
  float known(const VoxelIndex& v_ref) {
    const VoxelIndex v{v_ref.x - offset_.x(), v_ref.y - offset_.y(), v_ref.z - offset_.z()};
    const Voxel voxel = fetch(v);
    if (voxel.weight >= min_weight_) return voxel.tsd();
    if (voxel.weight == 0 ? volume_.freeSpace().seenFree(v) : voxel.tsd_q == kFreeTsdQ) return 1.0f;
    return kNaN;
  }
  // The fused value only (no free-space cells), NaN when not observed often enough.
  float fused(const VoxelIndex& v_ref) {
    const VoxelIndex v{v_ref.x - offset_.x(), v_ref.y - offset_.y(), v_ref.z - offset_.z()};
    const Voxel voxel = fetch(v);
    return voxel.weight >= min_weight_ ? voxel.tsd() : kNaN;
  }

 private:
  Voxel fetch(const VoxelIndex& v) {
    const BlockIndex b = blockOf(v);
    if (!(b == cached_index_) || !has_cache_) {
      cached_index_ = b;
      has_cache_ = true;
      cached_ = inPackableRange(b) ? volume_.findBlock(b) : nullptr;
    }
    return cached_ == nullptr ? Voxel{} : (*cached_)[static_cast<std::size_t>(offsetInBlock(v))];
  }

  const TsdVolume& volume_;
  Eigen::Vector3i offset_;
  int min_weight_;
  BlockIndex cached_index_;
  bool has_cache_ = false;
  const VoxelBlock* cached_ = nullptr;
};

// The block layers (block z in the reference lattice) that either volume occupies, each with the
// xy rectangle of blocks to cover, in reference voxels.
struct Slab {
  int bz = 0;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // voxel range, inclusive
  std::vector<std::uint32_t> reference_slots, current_slots;
};

std::vector<Slab> slabsOf(const TsdVolume& reference, const TsdVolume& current,
                          const Eigen::Vector3i& offset) {
  std::unordered_map<int, Slab> by_z;
  auto add = [&](int bz, int x0, int y0) -> Slab& {
    const int x1 = x0 + kBlockSide - 1, y1 = y0 + kBlockSide - 1;
    auto [it, fresh] = by_z.try_emplace(bz, Slab{bz, x0, y0, x1, y1, {}, {}});
    Slab& s = it->second;
    s.x0 = std::min(s.x0, x0);
    s.y0 = std::min(s.y0, y0);
    s.x1 = std::max(s.x1, x1);
    s.y1 = std::max(s.y1, y1);
    return s;
  };
  for (std::uint32_t slot = 0; slot < reference.blockCount(); ++slot) {
    const BlockIndex b = reference.blockIndex(slot);
    const VoxelIndex f = firstVoxel(b);
    add(b.z, f.x, f.y).reference_slots.push_back(slot);
  }
  for (std::uint32_t slot = 0; slot < current.blockCount(); ++slot) {
    const VoxelIndex f = firstVoxel(current.blockIndex(slot));
    const int x = f.x + offset.x(), y = f.y + offset.y(), z = f.z + offset.z();
    // A current block straddles two reference block layers when the origins differ.
    const int bz0 = z >> kBlockShift, bz1 = (z + kBlockSide - 1) >> kBlockShift;
    add(bz0, x, y).current_slots.push_back(slot);
    if (bz1 != bz0) add(bz1, x, y).current_slots.push_back(slot);
  }
  std::vector<Slab> out;
  out.reserve(by_z.size());
  for (const auto& [bz, s] : by_z)
    out.push_back(s);
  std::sort(out.begin(), out.end(), [](const Slab& a, const Slab& b) { return a.bz < b.bz; });
  for (const Slab& s : out)
    if (s.x1 - s.x0 + 1 > kMaxSliceSidePx || s.y1 - s.y0 + 1 > kMaxSliceSidePx)
      throw std::runtime_error("a slice of the volumes would be wider than " +
                               std::to_string(kMaxSliceSidePx) +
                               " voxels: the volumes are not of one shaft");
  return out;
}

// Statistics of the smoothed wall difference `d` (metres) on the unchanged shaft: its median
// (`bias`), the surface noise as 1.4826 times the median absolute deviation (the sigma of the
// Gaussian core), and the systematic misfit: the part of the spread that the noise does not
// explain, sqrt(rms^2 - noise^2), with the rms taken over the 99 % of smallest deviations (the
// rest may be changes). Differences of two reconstructions are heavy-tailed (walls seen at other
// angles, mosaics of drifting frames), which the Gaussian core alone would hide. All 0 for fewer
// than 100 values. Reorders `d`.
double systematicMisfit(std::vector<float>& d, double* noise, double* bias) {
  *noise = *bias = 0;
  if (d.size() < 100) return 0;
  auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  const float med = *mid;
  *bias = static_cast<double>(med);
  for (float& x : d)
    x = std::abs(x - med);
  std::nth_element(d.begin(), mid, d.end());
  *noise = 1.4826 * static_cast<double>(*mid);
  const auto keep = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(d.size()));
  std::nth_element(d.begin(), d.begin() + keep, d.end());
  double sum2 = 0;
  for (auto it = d.begin(); it != d.begin() + keep; ++it)
    sum2 += static_cast<double>(*it) * static_cast<double>(*it);
  const double rms2 = sum2 / static_cast<double>(keep);
  return std::sqrt(std::max(0.0, rms2 - *noise * *noise));
}

struct SlabOutput {
  std::vector<ChangedVoxel> changed;
  std::vector<ChangedVoxel> uncovered;  // kind: Gain = seen by the current only
  // Voxels of reference wall.
  double compared_surface = 0, reference_only_surface = 0, current_only_surface = 0,
         sparse_surface = 0;
};

cv::Mat structuringElement(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

void cleanMask(cv::Mat& mask, const ChangeConfig& config) {
  if (config.opening_px > 0)
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, structuringElement(config.opening_px));
  if (config.closing_px > 0)
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, structuringElement(config.closing_px));
}

// One layer of both volumes as images: what each campaign knows of every voxel, the difference
// where both know it, and that difference averaged over the wall around each pixel.
struct LayerImages {
  cv::Mat r, c;          // tsd, NaN where unknown (CV_32F)
  cv::Mat wall;          // 1 where either campaign has its wall and both know the voxel (CV_32F)
  cv::Mat d;             // (c - r) * truncation at wall pixels, 0 elsewhere (CV_32F)
  cv::Mat d_smooth;      // d averaged over the wall pixels of the window, NaN without enough
  cv::Mat d_sigma;       // the standard error of that average, from the spread in the window
  cv::Mat inv_r, inv_c;  // 1 / weight of the fused voxels, 0 elsewhere (free-space cells are sure)
  cv::Mat inv_n;         // mean over the window of 1/n_ref + 1/n_cur at the wall pixels
  cv::Mat nx, ny;        // the wall's horizontal normal at compared pixels (towards free space)
  cv::Mat sparse;        // 1 where the balance rules leave a voxel out (CV_8U)
};

// A lateral shift between the two volumes over a stretch of the shaft (metres, world x and y):
// the wall difference there is d = bias + n . shift for a wall of horizontal normal n.
struct LateralShift {
  float x = 0, y = 0;
};

class SlabComparer {
 public:
  SlabComparer(const Slab& slab, const TsdVolume& reference, const TsdVolume& current,
               const Eigen::Vector3i& offset, const ChangeConfig& config)
      : slab_(slab),
        reference_(reference),
        current_(current),
        offset_(offset),
        config_(config),
        ref_(reference, Eigen::Vector3i::Zero(), config.min_weight),
        cur_(current, offset, config.min_weight),
        w_(slab.x1 - slab.x0 + 1),
        h_(slab.y1 - slab.y0 + 1) {
    const double voxel = reference.config().voxel_size_m;
    window_ = std::max(1, 2 * static_cast<int>(std::lround(0.5 * config.smoothing_m / voxel)) + 1);
    min_weight_ratio_ = static_cast<float>(config.min_weight_ratio);
    for (cv::Mat* m : {&img_.r, &img_.c, &img_.wall, &img_.d, &img_.d_smooth, &img_.d_sigma,
                       &img_.inv_r, &img_.inv_c, &img_.inv_n, &img_.nx, &img_.ny})
      m->create(h_, w_, CV_32F);
    img_.sparse.create(h_, w_, CV_8U);
  }

  // Builds the images of layer `layer` (0 .. kBlockSide-1) of the slab.
  const LayerImages& layer(int layer) {
    const int z = slab_.bz * kBlockSide + layer;
    paint(img_.r, img_.inv_r, reference_, slab_.reference_slots, Eigen::Vector3i::Zero(), z);
    paint(img_.c, img_.inv_c, current_, slab_.current_slots, offset_, z);
    const float trunc = reference_.truncation();
    for (int row = 0; row < h_; ++row) {
      float* rr = img_.r.ptr<float>(row);
      float* cr = img_.c.ptr<float>(row);
      for (int col = 0; col < w_; ++col) {
        // Beyond the fused band, space the other campaign saw through counts as free (+1).
        // Looked up only where one side has a fused voxel: elsewhere nothing is compared.
        const bool rk = !std::isnan(rr[col]), ck = !std::isnan(cr[col]);
        if (rk == ck) continue;
        const VoxelIndex v{slab_.x0 + col, slab_.y0 + row, z};
        if (!rk) rr[col] = ref_.known(v);
        if (!ck) cr[col] = cur_.known(v);
      }
    }
    // A wall that runs across the slice has an in-slice gradient of about one voxel per
    // truncation; a face lying in the slice (the top or bottom of a bunton) has almost none, and
    // a slice cannot measure it: a vertical shift of a few millimetres changes the whole face.
    // Such faces are compared where they meet the slices at an angle, along their sides.
    const float min_gradient = kMinWallSlope * reference_.voxelSize() / trunc;
    auto crossesSlice = [&](const cv::Mat& image, int row, int col) {
      if (row == 0 || col == 0 || row == h_ - 1 || col == w_ - 1) return false;
      const float gx = 0.5f * (image.at<float>(row, col + 1) - image.at<float>(row, col - 1));
      const float gy = 0.5f * (image.at<float>(row + 1, col) - image.at<float>(row - 1, col));
      return gx * gx + gy * gy >= min_gradient * min_gradient;  // false for NaN neighbours
    };
    for (int row = 0; row < h_; ++row) {
      const float* rr = img_.r.ptr<float>(row);
      const float* cr = img_.c.ptr<float>(row);
      float* wall = img_.wall.ptr<float>(row);
      float* d = img_.d.ptr<float>(row);
      float* inv_n = img_.inv_n.ptr<float>(row);
      const float* ir = img_.inv_r.ptr<float>(row);
      const float* ic = img_.inv_c.ptr<float>(row);
      std::uint8_t* sparse = img_.sparse.ptr<std::uint8_t>(row);
      for (int col = 0; col < w_; ++col) {
        const float a = rr[col], b = cr[col];
        // Compared only at a wall of either campaign: the tsd in the band is a projective
        // distance, scaled by the angle of view, which differs between campaigns; at a wall
        // the own term is near zero and the difference is the other's distance to it.
        // Where both saw it far less often than the shaft's walls typically are (the ends of
        // the shaft, beyond the first and the last frame, seen from one side only), its fused
        // distance carries the bias of those few directions, and it is left out of the
        // comparison. So, if asked for (min_weight_ratio), is a voxel one campaign saw far less
        // often than the other.
        const bool balanced =
            (ir[col] == 0 || ic[col] == 0 ||
             std::min(ir[col], ic[col]) >= min_weight_ratio_ * std::max(ir[col], ic[col])) &&
            (max_inv_n_ == 0 || ir[col] + ic[col] <= max_inv_n_);
        sparse[col] = balanced ? 0 : 1;
        const bool compared = balanced && !std::isnan(a) && !std::isnan(b) &&
                              ((std::abs(a) < kWallTsd && crossesSlice(img_.r, row, col)) ||
                               (std::abs(b) < kWallTsd && crossesSlice(img_.c, row, col)));
        wall[col] = compared ? 1.0f : 0.0f;
        d[col] = compared ? (b - a) * trunc : 0.0f;
        inv_n[col] = compared ? ir[col] + ic[col] : 0.0f;
        float* nx = img_.nx.ptr<float>(row);
        float* ny = img_.ny.ptr<float>(row);
        nx[col] = ny[col] = 0;
        if (compared) {
          // The normal of the reference's wall where it has one here, else the current's.
          const cv::Mat& image =
              std::abs(a) < kWallTsd && crossesSlice(img_.r, row, col) ? img_.r : img_.c;
          const float gx = image.at<float>(row, col + 1) - image.at<float>(row, col - 1);
          const float gy = image.at<float>(row + 1, col) - image.at<float>(row - 1, col);
          const float g = std::sqrt(gx * gx + gy * gy);
          if (g > 0) {
            nx[col] = gx / g;
            ny[col] = gy / g;
            d[col] -= nx[col] * shift_.x + ny[col] * shift_.y;
          }
        }
      }
    }
    // The M3C2 idea on an image: the difference averaged over the wall within a window, so that
    // the statistical part of the noise shrinks before the threshold.
    cv::Mat sum_d, sum_d2, sum_w;
    const cv::Size k(window_, window_);
    cv::boxFilter(img_.d, sum_d, CV_32F, k, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::sqrBoxFilter(img_.d, sum_d2, CV_32F, k, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::boxFilter(img_.wall, sum_w, CV_32F, k, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::boxFilter(img_.inv_n, img_.inv_n, CV_32F, k, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    const float min_support = static_cast<float>(window_);  // about a line of wall across it
    for (int row = 0; row < h_; ++row) {
      const float* sd = sum_d.ptr<float>(row);
      const float* sd2 = sum_d2.ptr<float>(row);
      const float* sw = sum_w.ptr<float>(row);
      const float* wall = img_.wall.ptr<float>(row);
      float* out = img_.d_smooth.ptr<float>(row);
      float* sigma = img_.d_sigma.ptr<float>(row);
      for (int col = 0; col < w_; ++col) {
        if (wall[col] == 0 || sw[col] < min_support) {
          out[col] = sigma[col] = kNaN;
          continue;
        }
        const float mean = sd[col] / sw[col];
        const float var = std::max(0.0f, sd2[col] / sw[col] - mean * mean);
        out[col] = mean;
        img_.inv_n.ptr<float>(row)[col] /= sw[col];
        // Neighbouring voxels share observations: count kCorrelatedPixels as one sample.
        sigma[col] = std::sqrt(var * kCorrelatedPixels / sw[col]);
      }
    }
    return img_;
  }

  int width() const { return w_; }
  int height() const { return h_; }
  // Voxels whose 1/n_ref + 1/n_cur exceeds this are not compared (0: all are).
  void setMaxInverseWeight(float max_inv_n) { max_inv_n_ = max_inv_n; }
  // Taken out of the difference before anything else (estimateLateralShifts).
  void setLateralShift(LateralShift shift) { shift_ = shift; }

 private:
  // Writes layer `z` (reference lattice) of the blocks into `image`.
  void paint(cv::Mat& image, cv::Mat& inverse_weight, const TsdVolume& volume,
             const std::vector<std::uint32_t>& slots, const Eigen::Vector3i& shift, int z) const {
    image.setTo(kNaN);
    inverse_weight.setTo(0);
    for (const std::uint32_t slot : slots) {
      const VoxelIndex f = firstVoxel(volume.blockIndex(slot));
      const int local_z = z - shift.z() - f.z;
      if (local_z < 0 || local_z >= kBlockSide) continue;
      const VoxelBlock& block = volume.block(slot);
      for (int y = 0; y < kBlockSide; ++y) {
        const int r = f.y + shift.y() + y - slab_.y0, c = f.x + shift.x() - slab_.x0;
        float* row = image.ptr<float>(r) + c;
        float* inv = inverse_weight.ptr<float>(r) + c;
        const Voxel* v = &block[static_cast<std::size_t>(kBlockSide * (y + kBlockSide * local_z))];
        for (int x = 0; x < kBlockSide; ++x)
          if (v[x].weight >= config_.min_weight) {
            row[x] = v[x].tsd();
            inv[x] = 1.0f / static_cast<float>(v[x].weight);
          }
      }
    }
  }

  const Slab& slab_;
  const TsdVolume& reference_;
  const TsdVolume& current_;
  Eigen::Vector3i offset_;
  const ChangeConfig& config_;
  LatticeReader ref_, cur_;
  int w_, h_;
  int window_ = 5;
  float min_weight_ratio_ = 0;
  float max_inv_n_ = 0;  // 0: no limit
  LateralShift shift_;
  LayerImages img_;
};

// The smoothed differences where both campaigns have their wall: the unchanged shaft, apart
// from the few changes, which the robust statistics ignore.
struct WallSamples {
  std::vector<float> d;      // smoothed difference, metres
  std::vector<float> inv_n;  // its mean 1/n_ref + 1/n_cur
};

WallSamples sampleWallDifferences(const Slab& slab, const TsdVolume& reference,
                                  const TsdVolume& current, const Eigen::Vector3i& offset,
                                  LateralShift shift, const ChangeConfig& config) {
  SlabComparer comparer(slab, reference, current, offset, config);
  comparer.setLateralShift(shift);
  WallSamples out;
  for (int layer = 0; layer < kBlockSide; layer += 2) {
    const LayerImages& img = comparer.layer(layer);
    for (int row = 0; row < comparer.height(); ++row) {
      const float* rr = img.r.ptr<float>(row);
      const float* cr = img.c.ptr<float>(row);
      const float* ds = img.d_smooth.ptr<float>(row);
      const float* inv = img.inv_n.ptr<float>(row);
      for (int col = 0; col < comparer.width(); ++col)
        if (!std::isnan(ds[col]) && std::abs(rr[col]) < kWallTsd && std::abs(cr[col]) < kWallTsd) {
          out.d.push_back(ds[col]);
          out.inv_n.push_back(inv[col]);
        }
    }
  }
  return out;
}

// The smoothed wall difference with the wall's horizontal normal, for estimateLateralShifts.
struct NormalSamples {
  std::vector<float> d, nx, ny;
};

NormalSamples sampleWallNormals(const Slab& slab, const TsdVolume& reference,
                                const TsdVolume& current, const Eigen::Vector3i& offset,
                                const ChangeConfig& config) {
  SlabComparer comparer(slab, reference, current, offset, config);
  NormalSamples out;
  for (int layer = 0; layer < kBlockSide; layer += 4) {
    const LayerImages& img = comparer.layer(layer);
    for (int row = 0; row < comparer.height(); ++row) {
      const float* rr = img.r.ptr<float>(row);
      const float* cr = img.c.ptr<float>(row);
      const float* ds = img.d_smooth.ptr<float>(row);
      const float* nx = img.nx.ptr<float>(row);
      const float* ny = img.ny.ptr<float>(row);
      for (int col = 0; col < comparer.width(); ++col)
        if (!std::isnan(ds[col]) && (nx[col] != 0 || ny[col] != 0) &&
            std::abs(rr[col]) < kWallTsd && std::abs(cr[col]) < kWallTsd) {
          out.d.push_back(ds[col]);
          out.nx.push_back(nx[col]);
          out.ny.push_back(ny[col]);
        }
    }
  }
  return out;
}

// d = bias + n . shift over the given samples, fitted robustly (Tukey's biweight, the scale from
// the median absolute deviation, so that the few changed walls in the stretch do not pull it).
// Zero where the normals do not point around enough to tell a shift from a bias (a wall seen on
// one side only), or with too few samples.
LateralShift fitLateralShift(const std::vector<const NormalSamples*>& parts) {
  std::size_t n = 0;
  for (const NormalSamples* p : parts)
    n += p->d.size();
  if (n < 500) return {};
  Eigen::Vector3d params(0, 0, 0);
  std::vector<float> residual(n);
  for (int iteration = 0; iteration < 8; ++iteration) {
    std::size_t k = 0;
    for (const NormalSamples* p : parts)
      for (std::size_t i = 0; i < p->d.size(); ++i, ++k)
        residual[k] =
            p->d[i] - static_cast<float>(params[0] + static_cast<double>(p->nx[i]) * params[1] +
                                         static_cast<double>(p->ny[i]) * params[2]);
    std::vector<float> absolute(residual.size());
    for (std::size_t i = 0; i < n; ++i)
      absolute[i] = std::abs(residual[i]);
    auto mid = absolute.begin() + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(absolute.begin(), mid, absolute.end());
    const double cutoff = 4.685 * std::max(1e-4, 1.4826 * static_cast<double>(*mid));
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    Eigen::Matrix2d normals = Eigen::Matrix2d::Zero();
    double weights = 0;
    k = 0;
    for (const NormalSamples* p : parts)
      for (std::size_t i = 0; i < p->d.size(); ++i, ++k) {
        const double u = static_cast<double>(residual[k]) / cutoff;
        if (std::abs(u) >= 1) continue;
        const double w = (1 - u * u) * (1 - u * u);
        const Eigen::Vector3d row(1, static_cast<double>(p->nx[i]), static_cast<double>(p->ny[i]));
        a += w * row * row.transpose();
        b += w * row * static_cast<double>(p->d[i]);
        normals += w * row.tail<2>() * row.tail<2>().transpose();
        weights += w;
      }
    if (weights <= 0) return {};
    // Normals all in one direction cannot separate a shift from a bias: leave it alone.
    if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(normals / weights).eigenvalues()[0] <
        kMinNormalSpread)
      return {};
    const Eigen::Vector3d previous = params;
    params = a.ldlt().solve(b);
    // Converged to well below anything a voxel lattice shows.
    if ((params - previous).cwiseAbs().maxCoeff() < kShiftConvergedM) break;
  }
  return {static_cast<float>(params[1]), static_cast<float>(params[2])};
}

// The lateral shift of each slab, fitted over the slabs within kLateralBandM / 2 of it. A frame
// of the current campaign is aligned rigidly to a reference that was itself fused from drifting
// poses (sheared by millimetres per metre); mid-shaft the wall a frame sees lies evenly about
// it and the fit is right, but at the collar and at the bottom it is one-sided, and the frames
// there come out a few millimetres off, sideways (measured on the demo and survey122: 4 to 6 mm
// in the top and bottom 3 m, 0.3 to 2 mm elsewhere). That shift reads as a gain on one side of
// the shaft and a loss on the other. A real change of the wall is not a translation of the whole
// section: it stays.
std::vector<LateralShift> estimateLateralShifts(const std::vector<Slab>& slabs,
                                                const TsdVolume& reference,
                                                const TsdVolume& current,
                                                const Eigen::Vector3i& offset,
                                                const ChangeConfig& config) {
  std::vector<NormalSamples> samples(slabs.size());
  tbb::parallel_for(std::size_t{0}, slabs.size(), [&](std::size_t i) {
    samples[i] = sampleWallNormals(slabs[i], reference, current, offset, config);
  });
  const double slab_m = kBlockSide * reference.config().voxel_size_m;
  const int reach = std::max(1, static_cast<int>(std::lround(0.5 * kLateralBandM / slab_m)));
  std::vector<LateralShift> shifts(slabs.size());
  tbb::parallel_for(std::size_t{0}, slabs.size(), [&](std::size_t i) {
    std::vector<const NormalSamples*> band;
    for (std::size_t j = 0; j < slabs.size(); ++j)
      if (std::abs(slabs[j].bz - slabs[i].bz) <= reach) band.push_back(&samples[j]);
    shifts[i] = fitLateralShift(band);
  });
  return shifts;
}

// The per-pixel detection limit (METHOD.md, M3C2): 1.96 (sigma sqrt(1/n1 + 1/n2) + reg), with
// sigma measured at the shaft's typical weights and scaled to the pixel's own.
struct PixelLimits {
  float noise_m = 0;        // surface noise at the typical weights
  float inv_n_typical = 0;  // the typical 1/n_ref + 1/n_cur
  float registration_m = 0;
  float floor_m = 0;  // the shaft's threshold (LoD95 or the fixed one)
  bool fixed = false;
};

SlabOutput compareSlab(const Slab& slab, const TsdVolume& reference, const TsdVolume& current,
                       const Eigen::Vector3i& offset, LateralShift shift, const PixelLimits& limits,
                       const ChangeConfig& config) {
  const float registration_t = 1.96f * limits.registration_m;
  SlabOutput out;
  SlabComparer comparer(slab, reference, current, offset, config);
  comparer.setLateralShift(shift);
  if (limits.inv_n_typical > 0)
    comparer.setMaxInverseWeight(limits.inv_n_typical /
                                 static_cast<float>(config.min_typical_weight));
  const int w = comparer.width(), h = comparer.height();
  cv::Mat gain(h, w, CV_8U), loss(h, w, CV_8U), ref_only(h, w, CV_8U), cur_only(h, w, CV_8U);
  for (int layer = 0; layer < kBlockSide; ++layer) {
    const int z = slab.bz * kBlockSide + layer;
    const LayerImages& img = comparer.layer(layer);
    gain.setTo(0);
    loss.setTo(0);
    ref_only.setTo(0);
    cur_only.setTo(0);
    // The difference image, thresholded. Negative means the current is more solid than the
    // reference (material gained), positive that it is freer (material lost).
    for (int row = 0; row < h; ++row) {
      const float* rr = img.r.ptr<float>(row);
      const float* cr = img.c.ptr<float>(row);
      const float* ds = img.d_smooth.ptr<float>(row);
      const float* sg = img.d_sigma.ptr<float>(row);
      const float* inv = img.inv_n.ptr<float>(row);
      const std::uint8_t* sp = img.sparse.ptr<std::uint8_t>(row);
      std::uint8_t* g = gain.ptr<std::uint8_t>(row);
      std::uint8_t* l = loss.ptr<std::uint8_t>(row);
      std::uint8_t* ro = ref_only.ptr<std::uint8_t>(row);
      std::uint8_t* co = cur_only.ptr<std::uint8_t>(row);
      for (int col = 0; col < w; ++col) {
        const float a = rr[col], b = cr[col];
        const bool a_wall = std::abs(a) < 0.5f, b_wall = std::abs(b) < 0.5f;
        if (std::isnan(a) || std::isnan(b)) {
          if (a_wall && std::isnan(b)) ro[col] = 255;
          if (b_wall && std::isnan(a)) co[col] = 255;
          continue;
        }
        if (a_wall) (sp[col] != 0 ? out.sparse_surface : out.compared_surface) += 1;
        // Significant twice over: above the detection limit of the shaft, and above the local
        // limit of this window (1.96 standard errors of its own spread plus the registration
        // error), which rises where a wall is seen badly (grazing faces of buntons).
        float t = limits.floor_m;
        if (!limits.fixed && limits.inv_n_typical > 0)
          t = std::max(t, 1.96f * limits.noise_m * std::sqrt(inv[col] / limits.inv_n_typical) +
                              registration_t);
        t = std::max(t, 1.96f * sg[col] + registration_t);
        if (ds[col] < -t) g[col] = 255;
        if (ds[col] > t) l[col] = 255;
      }
    }
    out.reference_only_surface += cv::countNonZero(ref_only);
    out.current_only_surface += cv::countNonZero(cur_only);
    cleanMask(gain, config);
    cleanMask(loss, config);
    cleanMask(ref_only, config);
    cleanMask(cur_only, config);
    // Changed pixels back to voxels.
    auto collect = [&](const cv::Mat& mask, ChangeKind kind, std::vector<ChangedVoxel>& into) {
      for (int row = 0; row < h; ++row) {
        const std::uint8_t* m = mask.ptr<std::uint8_t>(row);
        for (int col = 0; col < w; ++col)
          if (m[col] != 0) into.push_back({VoxelIndex{slab.x0 + col, slab.y0 + row, z}, kind});
      }
    };
    collect(gain, ChangeKind::Gain, out.changed);
    collect(loss, ChangeKind::Loss, out.changed);
    collect(cur_only, ChangeKind::Gain, out.uncovered);
    collect(ref_only, ChangeKind::Loss, out.uncovered);
  }
  return out;
}

}  // namespace

std::string describeExcessLimit(const DetectionLimit& l) {
  char line[256];
  if (l.min_excess_volume_m3 > 0)
    std::snprintf(line, sizeof line,
                  "false-alarm limit: a change stands %.2f L or more above the threshold (area x "
                  "excess displacement; the tail of %zu clusters); %zu cluster%s turned away",
                  l.min_excess_volume_m3 * 1e3, l.clusters, l.below_excess,
                  l.below_excess == 1 ? "" : "s");
  else
    std::snprintf(line, sizeof line, "false-alarm limit: none (%zu clusters%s)", l.clusters,
                  l.clusters < kMinTailClusters ? ", too few for a tail" : "");
  return line;
}

std::string describeMinWeight(const DetectionLimit& l) {
  if (l.min_weight_used <= 0) return {};
  char line[200];
  std::snprintf(line, sizeof line,
                "voxels compared where each campaign saw them %d or more times (three quarters "
                "of the walls were seen %d or more times by the reference, %d or more by the "
                "current)",
                l.min_weight_used, l.reference_wall_weight, l.current_wall_weight);
  return line;
}

ChangeSet detectChanges(const TsdVolume& reference, const TsdVolume& current,
                        const ChangeConfig& config, Progress& progress) {
  return detectChanges(reference, current, nullptr, config, progress);
}

namespace {

// How often a volume saw its walls: the weight that three quarters of its observed voxels within a
// third of the truncation of a surface reach (the lower quartile), from every eighth block by a
// hash of its index, so that the answer does not depend on the order the blocks were made in.
int wallWeightQuartile(const TsdVolume& volume) {
  const std::span<const BlockIndex> keys = volume.blockIndices();
  const bool sampled = keys.size() >= 8 * 1024;
  std::vector<std::size_t> histogram(65536, 0);
  std::size_t total = 0;
  const auto wall_q = static_cast<int>(kWallTsd * Voxel::kScale);
  for (std::size_t slot = 0; slot < keys.size(); ++slot) {
    if (sampled && (packBlockIndex(keys[slot]) * 0x9e3779b97f4a7c15ull) >> 61 != 0) continue;
    for (const Voxel& v : volume.block(static_cast<std::uint32_t>(slot)))
      if (v.weight != 0 && std::abs(static_cast<int>(v.tsd_q)) < wall_q) {
        ++histogram[v.weight];
        ++total;
      }
  }
  std::size_t seen = 0;
  for (std::size_t w = 1; w < histogram.size(); ++w) {
    seen += histogram[w];
    if (4 * seen > total) return static_cast<int>(w);
  }
  return 0;
}

}  // namespace

ChangeSet detectChanges(const TsdVolume& reference, const TsdVolume& current, const ShaftAxis* axis,
                        const ChangeConfig& config_in, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  config_in.validate();
  if (std::abs(reference.config().voxel_size_m - current.config().voxel_size_m) >
      1e-9 * reference.config().voxel_size_m)
    throw std::invalid_argument("the volumes have different voxel sizes (" +
                                std::to_string(reference.config().voxel_size_m) + " and " +
                                std::to_string(current.config().voxel_size_m) +
                                " m); fuse both at the same voxel size");
  if (std::abs(reference.config().truncation_m - current.config().truncation_m) >
      1e-9 * reference.config().truncation_m)
    throw std::invalid_argument("the volumes have different truncation distances (" +
                                std::to_string(reference.config().truncation_m) + " and " +
                                std::to_string(current.config().truncation_m) + " m)");
  if (reference.blockCount() == 0) throw std::invalid_argument("the reference volume is empty");
  if (current.blockCount() == 0) throw std::invalid_argument("the current volume is empty");

  // The minimum weight, lowered to what the sparser volume's walls reach (ChangeConfig).
  const int reference_wall_weight = wallWeightQuartile(reference);
  const int current_wall_weight = wallWeightQuartile(current);
  ChangeConfig config = config_in;
  config.min_weight =
      std::clamp(std::min(reference_wall_weight, current_wall_weight), 1, config_in.min_weight);

  const double voxel = reference.config().voxel_size_m;
  const Eigen::Vector3d shift = (current.origin() - reference.origin()) / voxel;
  const Eigen::Vector3i offset = shift.array().round().cast<int>();

  ChangeSet set;
  set.limit.min_weight_used = config.min_weight;
  set.limit.reference_wall_weight = reference_wall_weight;
  set.limit.current_wall_weight = current_wall_weight;
  // The detection limit (METHOD.md): LoD95 = 1.96 (sigma + registration).
  progress.update("measuring surface noise", 0);
  DetectionLimit& limit = set.limit;
  const std::vector<Slab> slabs = slabsOf(reference, current, offset);
  std::vector<LateralShift> shifts =
      estimateLateralShifts(slabs, reference, current, offset, config);
  progress.checkCancel();
  float inv_n_typical = 0;
  {
    // Every fourth slab is plenty (hundreds of thousands of wall pixels on a long shaft).
    std::vector<WallSamples> parts((slabs.size() + 3) / 4);
    tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t i) {
      parts[i] =
          sampleWallDifferences(slabs[4 * i], reference, current, offset, shifts[4 * i], config);
    });
    std::vector<float> d, inv_n;
    for (const WallSamples& part : parts) {
      d.insert(d.end(), part.d.begin(), part.d.end());
      inv_n.insert(inv_n.end(), part.inv_n.begin(), part.inv_n.end());
    }
    if (!inv_n.empty()) {
      auto mid = inv_n.begin() + static_cast<std::ptrdiff_t>(inv_n.size() / 2);
      std::nth_element(inv_n.begin(), mid, inv_n.end());
      inv_n_typical = *mid;
    }
    limit.samples = d.size();
    limit.misfit_m = systematicMisfit(d, &limit.surface_noise_m, &limit.bias_m);
  }
  // The registration term: given (inspect passes what the alignment measured), or else the
  // misfit of the unchanged wall that the surface noise does not explain.
  limit.registration_m = config.registration_m.value_or(limit.misfit_m);
  // A lateral shift within what the registration term already allows for (1.96 times it, as
  // the limit counts it) stays in the data: the limit covers it, and taking out a shift that is
  // mostly the fit's own noise would move the edges of small changes for nothing. Larger ones,
  // at the ends of the shaft, are taken out.
  const double keep_below = 1.96 * limit.registration_m;
  for (LateralShift& s : shifts) {
    const double norm = std::hypot(static_cast<double>(s.x), static_cast<double>(s.y));
    if (norm <= keep_below) {
      s = {};
      continue;
    }
    limit.lateral_shift_max_m = std::max(limit.lateral_shift_max_m, norm);
  }
  limit.registration_source = config.registration_m ? "given" : "measured";
  limit.lod95_m = 1.96 * (limit.surface_noise_m + limit.registration_m);
  limit.fixed = config.threshold_m.has_value();
  limit.threshold_m =
      config.threshold_m ? *config.threshold_m : std::max(limit.lod95_m, config.min_threshold_m);

  PixelLimits pixel_limits;
  pixel_limits.noise_m = static_cast<float>(limit.surface_noise_m);
  pixel_limits.inv_n_typical = inv_n_typical;
  pixel_limits.registration_m = static_cast<float>(limit.registration_m);
  pixel_limits.floor_m = static_cast<float>(limit.threshold_m);
  pixel_limits.fixed = limit.fixed;

  // Slice by slice, in parallel over block layers; the outputs are kept in layer order.
  std::vector<SlabOutput> outputs(slabs.size());
  ProgressCounter counter(progress, "comparing slices", slabs.size());
  tbb::parallel_for(std::size_t{0}, slabs.size(), [&](std::size_t i) {
    if (progress.isCancelRequested()) return;
    outputs[i] = compareSlab(slabs[i], reference, current, offset, shifts[i], pixel_limits, config);
    counter.add();
  });
  progress.checkCancel();

  std::vector<ChangedVoxel> changed, uncovered;
  int compared_bz0 = std::numeric_limits<int>::max(),
      compared_bz1 = std::numeric_limits<int>::min();
  for (std::size_t i = 0; i < slabs.size(); ++i) {
    SlabOutput& o = outputs[i];
    if (o.compared_surface + o.sparse_surface > 0) {
      compared_bz0 = std::min(compared_bz0, slabs[i].bz);
      compared_bz1 = std::max(compared_bz1, slabs[i].bz);
    }
    changed.insert(changed.end(), o.changed.begin(), o.changed.end());
    uncovered.insert(uncovered.end(), o.uncovered.begin(), o.uncovered.end());
    const double voxel_area = voxel * voxel * voxel / reference.config().truncation_m;
    set.coverage.compared_m2 += o.compared_surface * voxel_area;
    set.coverage.reference_only_m2 += o.reference_only_surface * voxel_area;
    set.coverage.current_only_m2 += o.current_only_surface * voxel_area;
    set.coverage.sparse_m2 += o.sparse_surface * voxel_area;
    o = SlabOutput{};
  }
  if (!slabs.empty()) {
    set.z_min = reference.origin().z() + voxel * slabs.front().bz * kBlockSide;
    set.z_max = reference.origin().z() + voxel * (slabs.back().bz * kBlockSide + kBlockSide - 1);
  }

  progress.update("measuring changes", 0);
  progress.checkCancel();
  const ShaftAxis own_axis = axis ? ShaftAxis{} : estimateShaftAxis(reference, {}, progress);
  const double compared_length_m =
      compared_bz1 < compared_bz0 ? 0.0 : (compared_bz1 - compared_bz0 + 1) * kBlockSide * voxel;
  ClusterContext context{reference,        current, offset, config, limit, axis ? *axis : own_axis,
                         compared_length_m};
  MeasuredChanges measured = measureChanges(changed, context);
  set.changes = std::move(measured.changes);
  limit.clusters = measured.clusters;
  limit.excess_scale_m3 = measured.tail.scale_m3;
  limit.min_excess_volume_m3 = measured.tail.limit_m3;
  limit.below_excess = measured.below_excess;
  set.uncovered = measureUncovered(uncovered, context);
  // The old wall behind a gain (and the new one behind a loss) is seen by one campaign only by
  // nature: it belongs to the change, not to a gap in the coverage.
  std::erase_if(set.uncovered, [&](const UncoveredArea& u) {
    for (const DetectedChange& c : set.changes) {
      const Eigen::Vector3d q = c.box.axes * (u.box.center - c.box.center);
      if ((q.cwiseAbs().array() <= 0.5 * c.box.extent.array() + 0.25).all()) return true;
    }
    return false;
  });
  set.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return set;
}

}  // namespace sw
