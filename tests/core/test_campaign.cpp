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
  EXPECT_EQ(c.sensor, SensorModel::Points);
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

struct BadCampaign {
  const char* json;
  const char* message;  // expected substring of the error
};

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
        BadCampaign{R"({"format": "shaftwatch-campaign", "version": 1e400})", "not usable JSON"},
        BadCampaign{R"({"format": "other", "version": 1})", "format: is not \"shaftwatch-campaign\""},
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
