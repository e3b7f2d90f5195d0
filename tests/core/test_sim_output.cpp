// The simulator's output on disk: determinism, frames in the sensor frame, poses in the
// reference world, atomic replacement, and the tiff3d and profiler sensors.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <map>

#include "core/campaign/Campaign.h"
#include "core/io/PointCloudIO.h"
#include "core/io/Tiff3D.h"
#include "core/sim/Presets.h"
#include "core/sim/ShaftModel.h"
#include "core/sim/Simulator.h"
#include "core/sim/Truth.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw::sim {
namespace {
namespace fs = std::filesystem;

// The demo shaft with few rays and frames, so a run takes about a second in a debug build.
SimConfig smallDemo(std::uint64_t seed = 1) {
  SimConfig c = presetConfig("demo", seed);
  c.frame_spacing_m = 2.0;
  c.points_azimuth_count = 90;
  c.points_elevation_count = 30;
  return c;
}

SimConfig noiseFree(SimConfig c) {
  c.range_noise_m = 0;
  c.dropout_fraction = 0;
  c.grazing_dropout_cos = 0;
  c.outlier_fraction = 0;
  return c;
}

// Frames are sensor-frame clouds: read them without moving the origin.
PointCloud readFrame(const fs::path& path) {
  CloudReadOptions options;
  options.origin = Eigen::Vector3d::Zero();
  return readPointCloud(path, options);
}

std::map<std::string, std::string> readTree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = test::readFile(e.path());
  return files;
}

TEST(SimOutput, IsByteIdenticalForTheSameSeedWhateverTheThreads) {
  test::TempDir tmp;
  const SimConfig c = smallDemo(1);
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { simulate(c, tmp / "a"); });
  const SimulationSummary s = simulate(c, tmp / "b");
  simulate(smallDemo(2), tmp / "c");
  const auto a = readTree(tmp / "a"), b = readTree(tmp / "b"), other = readTree(tmp / "c");
  EXPECT_EQ(s.reference.frames, 13u);
  EXPECT_EQ(a.size(), 2u * 13u + 3u);  // frames, two campaign.json, truth.json
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between runs";
  }
  ASSERT_EQ(a.size(), other.size());
  int differing = 0;
  for (const auto& [name, bytes] : a)
    differing += bytes != other.at(name) ? 1 : 0;
  EXPECT_EQ(differing, static_cast<int>(a.size()));  // a new seed changes every file
  EXPECT_TRUE(a.count("truth.json"));
  EXPECT_TRUE(a.count("reference/frames/000012.ply"));
}

TEST(SimOutput, FramesAreInTheSensorFrame) {
  test::TempDir tmp;
  const SimConfig c = noiseFree(smallDemo());
  simulate(c, tmp / "sim");
  const ShaftModel model = buildShaftModel(c);
  const Truth truth = loadTruth(tmp / "sim" / "truth.json");
  for (const char* which : {"reference", "current"}) {
    const bool ref = std::string(which) == "reference";
    const Campaign campaign = loadCampaign(tmp / "sim" / which);
    const auto& poses =
        ref ? truth.reference_T_world_sensor_true : truth.current_T_world_sensor_true;
    ASSERT_EQ(campaign.frames.size(), poses.size());
    const Scene& scene = ref ? model.reference : model.current;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < campaign.frames.size(); i += 3) {
      const PointCloud cloud = readFrame(campaign.framePath(i));
      EXPECT_GT(cloud.size(), 1500u);  // of 2700 rays; near the collar some leave the shaft
      EXPECT_TRUE(cloud.origin.isZero());
      const Pose& T = poses[i];
      const Eigen::Vector3d o = T.translation();
      for (std::size_t k = 0; k < cloud.size(); k += 7) {
        const Eigen::Vector3d p = T * cloud.points[k].cast<double>();
        const auto hit = scene.castRay(o, p - o, 20);
        ASSERT_TRUE(hit);
        EXPECT_NEAR(hit->t, (p - o).norm(), 1e-4) << which << " frame " << i;
        ++checked;
      }
    }
    EXPECT_GT(checked, 1000u);
  }
  // campaign.json carries the drifting estimate, not the truth.
  const Campaign cur = loadCampaign(tmp / "sim" / "current");
  const Pose& last_est = cur.frames.back().T_world_sensor;
  const Pose& last_true = truth.current_T_world_sensor_true.back();
  EXPECT_GT((last_est.translation() - last_true.translation()).head<2>().norm(), 0.5);
}

TEST(SimOutput, CurrentPosesInRefLandOnTheReferenceGeometry) {
  test::TempDir tmp;
  SimConfig c = noiseFree(smallDemo());
  c.frame_spacing_m = 1.0;
  c.shaft_length_m = 12;
  simulate(c, tmp / "sim");
  const ShaftModel model = buildShaftModel(c);
  const Truth truth = loadTruth(tmp / "sim" / "truth.json");
  const Campaign ref = loadCampaign(tmp / "sim" / "reference");
  const Campaign cur = loadCampaign(tmp / "sim" / "current");
  ASSERT_EQ(truth.current_T_world_sensor_in_ref.size(), cur.frames.size());
  std::size_t checked = 0;
  double worst = 0;
  for (std::size_t i = 0; i < cur.frames.size(); ++i) {
    const Pose& T_true = truth.current_T_world_sensor_true[i];
    const Pose& T_in_ref = truth.current_T_world_sensor_in_ref[i];
    // The reference frame nearest in depth: its estimated pose shows reference geometry at
    // M_ref_j * p; undo that with its true pose.
    std::size_t j = 0;
    for (std::size_t k = 0; k < ref.frames.size(); ++k)
      if (std::abs(truth.reference_T_world_sensor_true[k].translation().z() -
                   T_true.translation().z()) <
          std::abs(truth.reference_T_world_sensor_true[j].translation().z() -
                   T_true.translation().z()))
        j = k;
    const Pose back =
        truth.reference_T_world_sensor_true[j] * ref.frames[j].T_world_sensor.inverse();
    const PointCloud cloud = readFrame(cur.framePath(i));
    const Eigen::Vector3d o = T_true.translation();
    for (std::size_t k = 0; k < cloud.size(); k += 11) {
      const Eigen::Vector3d s = cloud.points[k].cast<double>();
      const Eigen::Vector3d p = T_true * s;
      bool near_change = false;
      for (const ChangeTruth& ch : model.changes)
        near_change |= ch.box.contains(p, 0.1);
      if (near_change) continue;
      const Eigen::Vector3d p_back = back * (T_in_ref * s);
      worst = std::max(worst, (p_back - p).norm());
      // And it lies on the reference shaft's surface.
      const auto hit = model.reference.castRay(o, p_back - o, 20);
      ASSERT_TRUE(hit);
      EXPECT_NEAR(hit->t, (p_back - o).norm(), 0.004) << "frame " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000u);
  EXPECT_LT(worst, 0.004);  // within the reference's own frame-to-frame drift
  // Without the correction the current frames would be metres off in the reference world.
  const Pose& est = cur.frames.back().T_world_sensor;
  EXPECT_GT((est.translation() - truth.current_T_world_sensor_in_ref.back().translation()).norm(),
            0.2);
}

TEST(SimOutput, ChangesInTruthCarryTheReferenceFrame) {
  test::TempDir tmp;
  const SimConfig c = smallDemo();
  simulate(c, tmp / "sim");
  const Truth truth = loadTruth(tmp / "sim" / "truth.json");
  const ShaftModel model = buildShaftModel(c);
  const Trajectory ref = makeTrajectory(c, makeShaftAxis(c), CampaignRole::Reference);
  const ReferenceWarp warp(ref);
  ASSERT_EQ(truth.changes.size(), 5u);
  for (std::size_t i = 0; i < truth.changes.size(); ++i) {
    const TruthChange& t = truth.changes[i];
    EXPECT_EQ(t.kind, model.changes[i].gain ? "gain" : "loss");
    EXPECT_NEAR((t.box.center - model.changes[i].box.center).norm(), 0, 1e-12);
    const Pose M = warp.at(-t.box.center.z());
    EXPECT_NEAR((t.ref_box.center - M * t.box.center).norm(), 0, 1e-9);
    EXPECT_NEAR(
        (t.ref_box.axes.row(0).transpose() - M.linear() * t.box.axes.row(0).transpose()).norm(), 0,
        1e-9);
    // The reference drifts a little, so ref_frame differs from the true world.
    EXPECT_GT((t.ref_box.center - t.box.center).norm(), 1e-3);
  }
}

TEST(SimOutput, ReplacesAPreviousSimulationButNothingElse) {
  test::TempDir tmp;
  SimConfig c = smallDemo();
  c.shaft_length_m = 8;
  test::writeFile(tmp / "other" / "notes.txt", "mine");
  try {
    simulate(c, tmp / "other");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              (tmp / "other").string() +
                  " exists and is not a ShaftWatch simulation output; choose another --out");
  }
  EXPECT_EQ(test::readFile(tmp / "other" / "notes.txt"), "mine");

  fs::create_directories(tmp / "empty");
  EXPECT_NO_THROW(simulate(c, tmp / "empty"));
  EXPECT_TRUE(fs::exists(tmp / "empty" / "truth.json"));
  test::writeFile(tmp / "empty" / "marker", "old");
  c.shaft_length_m = 10;
  const SimulationSummary s = simulate(c, tmp / "empty");
  EXPECT_FALSE(fs::exists(tmp / "empty" / "marker"));  // the old output is gone, whole
  EXPECT_EQ(loadCampaign(tmp / "empty" / "reference").frames.size(), s.reference.frames);
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename().string().find('.'), std::string::npos) << e.path();
}

class CancelAfter final : public Progress {
 public:
  explicit CancelAfter(int n) : left_(n) {}
  void update(std::string_view, double) override { --left_; }
  bool isCancelRequested() const override { return left_ <= 0; }

 private:
  std::atomic<int> left_;
};

TEST(SimOutput, CancellingLeavesNothingBehind) {
  test::TempDir tmp;
  CancelAfter cancel(3);
  EXPECT_THROW(simulate(smallDemo(), tmp / "sim", cancel), Cancelled);
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(SimOutput, Tiff3DFramesSeeTheWall) {
  test::TempDir tmp;
  SimConfig c = noiseFree(smallDemo());
  c.sensor = SensorKind::Tiff3D;
  c.shaft_length_m = 9;
  c.frame_spacing_m = 4;
  c.camera_width = 32;
  c.camera_height = 24;
  simulate(c, tmp / "sim");
  const Campaign campaign = loadCampaign(tmp / "sim" / "reference");
  EXPECT_EQ(campaign.sensor, SensorType::Tiff3D);
  ASSERT_EQ(campaign.frames.size(), 3u);
  EXPECT_EQ(campaign.frames[0].file, "frames/000000.tif");
  const Truth truth = loadTruth(tmp / "sim" / "truth.json");
  const ShaftModel model = buildShaftModel(c);
  for (std::size_t f = 0; f < campaign.frames.size(); ++f) {
    const Tiff3DFrame frame = readTiff3D(campaign.framePath(f));
    ASSERT_EQ(frame.cameras.size(), 8u);
    std::size_t valid = 0;
    for (const Tiff3DCamera& cam : frame.cameras) {
      const PinholeIntrinsics& in = cam.intrinsics;
      ASSERT_EQ(in.width, 32);
      EXPECT_NEAR(in.fx, 16 / std::tan(34 * 3.14159265358979 / 180), 1e-6);
      // Camera k looks out at bearing k * 45 deg of the rig, tilted 10 deg down.
      const Eigen::Vector3d axis = cam.T_rig_camera.linear().col(2);
      const double b = cam.index * 45 * 3.14159265358979 / 180;
      EXPECT_NEAR(axis.head<2>().normalized().dot(Eigen::Vector2d(std::sin(b), std::cos(b))), 1,
                  1e-9);
      EXPECT_NEAR(axis.z(), -std::sin(10 * 3.14159265358979 / 180), 1e-9);
      const Pose T_world_cam = truth.reference_T_world_sensor_true[f] * cam.T_rig_camera;
      const Eigen::Vector3d o = T_world_cam.translation();
      for (int v = 0; v < in.height; ++v)
        for (int u = 0; u < in.width; ++u) {
          const double z = cam.depthAt(u, v);
          if (!(z > 0)) continue;
          ++valid;
          const Eigen::Vector3d p_cam((u - in.cx) / in.fx * z, (v - in.cy) / in.fy * z, z);
          const Eigen::Vector3d p = T_world_cam * p_cam;
          const auto hit = model.reference.castRay(o, p - o, 20);
          ASSERT_TRUE(hit);
          EXPECT_NEAR(hit->t, (p - o).norm(), 2e-4);
        }
    }
    EXPECT_GT(valid, 8u * 32u * 24u * 9u / 10u);
  }
}

TEST(SimOutput, ProfilerFramesAreFlatProfiles) {
  test::TempDir tmp;
  SimConfig c = noiseFree(smallDemo());
  c.sensor = SensorKind::Profiler;
  c.shaft_length_m = 1.3;
  c.changes.clear();
  c.profiler_beams = 720;
  simulate(c, tmp / "sim");
  const Campaign campaign = loadCampaign(tmp / "sim" / "current");
  EXPECT_EQ(campaign.sensor, SensorType::Points);
  EXPECT_EQ(campaign.sensor_extra.value("profile", false), true);
  ASSERT_EQ(campaign.frames.size(), 11u);  // 1.0 to 1.3 m every 3 cm
  for (std::size_t i = 0; i < campaign.frames.size(); ++i) {
    const PointCloud cloud = readFrame(campaign.framePath(i));
    EXPECT_EQ(cloud.size(), 720u);  // horizontal beams always meet the wall
    for (const Eigen::Vector3f& p : cloud.points) {
      EXPECT_EQ(p.z(), 0.0f);
      EXPECT_GT(p.head<2>().norm(), 1.0f);
      EXPECT_LT(p.head<2>().norm(), 2.7f);
    }
  }
}

}  // namespace
}  // namespace sw::sim
