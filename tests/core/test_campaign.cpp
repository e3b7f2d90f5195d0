#include <gtest/gtest.h>

#include "core/campaign/Campaign.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

const char* kMinimal = R"({"format": "shaftwatch-campaign", "version": 1,
  "name": "Shaft 2, May survey", "date": "2026-05-04",
  "site": {"mine": "Example mine", "shaft": "Shaft 2", "compartment": "east"},
  "sensor": {"model": "points", "serial": "X1"},
  "vendor_key": {"a": 1},
  "frames": [{"file": "frames/000000.ply", "time": 0.5, "quality": 3,
              "T_world_sensor": [1,0,0,10, 0,1,0,20, 0,0,1,-5, 0,0,0,1]}]})";

TEST(Campaign, ParsesTheDesignExample) {
  const Campaign c = parseCampaign(kMinimal, "campaign.json", "/data/c");
  EXPECT_EQ(c.name, "Shaft 2, May survey");
  EXPECT_EQ(c.mine, "Example mine");
  EXPECT_EQ(c.sensor, SensorType::Points);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_DOUBLE_EQ(c.frames[0].T_world_sensor.translation().z(), -5.0);
  EXPECT_DOUBLE_EQ(*c.frames[0].time, 0.5);
  EXPECT_EQ(c.framePath(0), std::filesystem::path("/data/c/frames/000000.ply"));
}

TEST(Campaign, KeepsUnknownKeysOnSave) {
  const Campaign c = parseCampaign(kMinimal, "campaign.json", "/data/c");
  const Campaign again = parseCampaign(campaignToJson(c), "again.json", "/data/c");
  EXPECT_EQ(again.extra.at("vendor_key").at("a"), 1);
  EXPECT_EQ(again.site_extra.at("compartment"), "east");
  EXPECT_EQ(again.sensor_extra.at("serial"), "X1");
  EXPECT_EQ(again.frames[0].extra.at("quality"), 3);
  EXPECT_TRUE(again.frames[0].T_world_sensor.isApprox(c.frames[0].T_world_sensor, 0));
}

TEST(Campaign, KeepsMillimetresAtUtmCoordinates) {
  Campaign c;
  Frame f;
  f.file = "a.ply";
  f.T_world_sensor.translation() = Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005);
  c.frames.push_back(f);
  const Campaign again = parseCampaign(campaignToJson(c), "c.json", ".");
  EXPECT_EQ(again.frames[0].T_world_sensor.translation(), f.T_world_sensor.translation());
}

TEST(Campaign, BothEpochsShareOneOriginAtMineGridCoordinates) {
  // Two surveys of the same wall point from different sensor positions, 800 m below a UTM collar.
  const Eigen::Vector3d wall_world(654321.1234, 5712345.6789, -812.0005);
  Campaign reference, current;
  Frame a, b;
  a.T_world_sensor.translation() = Eigen::Vector3d(654319.5, 5712344.25, -811.5);
  b.T_world_sensor.translation() = Eigen::Vector3d(654320.75, 5712346.5, -813.25);
  b.T_world_sensor.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  reference.frames.push_back(a);
  current.frames.push_back(b);
  const Eigen::Vector3d origin = inspectionOrigin(reference);
  EXPECT_EQ(origin, Eigen::Vector3d(654320, 5712344, -812));
  // Sensor-frame points as a frame file stores them (float), then into the shared local frame.
  const Eigen::Vector3f in_a = (a.T_world_sensor.inverse() * wall_world).cast<float>();
  const Eigen::Vector3f in_b = (b.T_world_sensor.inverse() * wall_world).cast<float>();
  const Pose T_local_world = localFromWorld(origin);
  const Eigen::Vector3f local_a =
      ((T_local_world * a.T_world_sensor) * in_a.cast<double>()).cast<float>();
  const Eigen::Vector3f local_b =
      ((T_local_world * b.T_world_sensor) * in_b.cast<double>()).cast<float>();
  EXPECT_LT((local_a - local_b).norm(), 1e-5f);  // metres: 0.01 mm
  EXPECT_LT((local_a.cast<double>() + origin - wall_world).norm(), 1e-5);
}

struct BadCampaign {
  const char* json;
  const char* message;  // expected substring of the error
};

void PrintTo(const BadCampaign& c, std::ostream* os) {
  *os << c.message;
}

class CampaignErrors : public ::testing::TestWithParam<BadCampaign> {};

TEST_P(CampaignErrors, NameTheProblem) {
  try {
    parseCampaign(GetParam().json, "bad/campaign.json", "bad");
    FAIL() << "accepted: " << GetParam().json;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad/campaign.json: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, CampaignErrors,
    ::testing::Values(
        BadCampaign{"{\"format\": ", "byte 12: not valid JSON"},
        BadCampaign{"[]", "top level must be a JSON object"},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1e400})",
                    "not valid JSON: number overflow parsing '1e400'"},
        BadCampaign{R"({"format": "other", "version": 1})",
                    "format: is not \"shaftwatch-campaign\""},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 2})",
                    "version: version 2 is not supported"},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1, "sensor": {"model": "x"},
                     "frames": []})",
                    "sensor.model: \"x\" is not a sensor model"},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1,
                     "sensor": {"model": "points"}})",
                    "missing key \"frames\""},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1,
                     "sensor": {"model": "points"}, "frames": [{"file": "a.ply",
                     "T_world_sensor": [1,0,0,0, 0,1,0,0, 0,0,1,0]}]})",
                    "frames[0].T_world_sensor: must be an array of 16 numbers"},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1,
                     "sensor": {"model": "points"}, "frames": [{"file": "a.ply",
                     "T_world_sensor": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]})",
                    "frames[0].T_world_sensor: rotation part is not orthonormal"},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1,
                     "sensor": {"model": "points"}, "frames": [{"file": "a.ply",
                     "T_world_sensor": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}]})",
                    "last row is not 0 0 0 1"},
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1,
                     "sensor": {"model": "points"}, "frames": [{"file": 3,
                     "T_world_sensor": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]})",
                    "frames[0].file: must be a string"}));

TEST(Campaign, MissingDirectoryIsAnInputError) {
  test::TempDir tmp;
  EXPECT_THROW(loadCampaign(tmp.path()), InputError);
}

}  // namespace
}  // namespace sw

namespace sw {
namespace {

// Real trackers write rotations that are orthonormal only to a few 1e-4 (7-Scenes: 1.6e-4);
// they are accepted and re-orthonormalised. A scaled matrix is not.
TEST(Pose, AcceptsTrackerRoundingAndReorthonormalises) {
  std::array<double, 16> m{1.0003, 0.0002, 0, 0.5, -0.0002, 0.9998, 0, 0, 0, 0, 1, -3, 0, 0, 0, 1};
  std::string why;
  const auto T = poseFromRowMajor(m, &why);
  ASSERT_TRUE(T.has_value()) << why;
  EXPECT_LT((T->linear().transpose() * T->linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(T->translation().z(), -3.0);
  m[0] = 1.01;
  EXPECT_FALSE(poseFromRowMajor(m, &why).has_value());
  EXPECT_EQ(why, "rotation part is not orthonormal");
}

}  // namespace
}  // namespace sw
