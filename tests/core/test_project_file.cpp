// The project file (.swproj, docs/project-format.md): a project reads back exactly and gives the
// same bytes when written again, its paths are relative so that a moved folder still opens,
// every break of the contract is refused naming the file and the key, checkProject notices
// campaigns and inspections that changed on disk, and the parameters round-trip through
// InspectionConfig.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/change/ChangesFile.h"
#include "core/cli/Commands.h"
#include "core/project/InspectionParameters.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"
#include "core/util/Sha256.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Not the defaults anywhere, so that a parameter the file loses shows.
InspectionConfig sampleConfig() {
  InspectionConfig c;
  c.change.threshold_m = 0.012;
  c.change.min_area_m2 = 0.05;
  c.change.merge_gap_m = 0.35;
  c.change.join_gap_m = 0.8;
  c.change.false_rate_per_100m = 0.25;
  c.change.opening_px = 2;
  c.change.min_weight = 6;
  c.change.point_check = false;
  c.align.fuse.volume.voxel_size_m = 0.03;
  c.align.fuse.volume.truncation_m = 0.09;
  c.align.fuse.volume.free_space_m = 0.3;
  c.align.fuse.projection = PointsProjection::Cylindrical;
  c.align.frame.hold_tilt = false;
  return c;
}

ReviewRecord record(int id, ChangeKind kind, double depth_m, ReviewStatus status) {
  ReviewRecord r;
  r.change_id = id;
  r.kind = kind;
  r.center = {1.0 / 3, -0.25, -depth_m};
  r.depth_m = depth_m;
  r.review.status = status;
  r.review.inspector = "A. M\xc3\xbcller";
  r.review.decided_at = "2026-05-04T09:15:30Z";
  return r;
}

// A campaign folder holding only a manifest: checkProject reads nothing else.
fs::path makeCampaign(const fs::path& dir, const std::string& content) {
  fs::create_directories(dir);
  test::writeFile(dir / "campaign.json", content);
  return dir;
}

// A finished inspect output: inspect.json and a changes.json with `config`'s parameters.
void makeInspection(const fs::path& dir, const InspectionConfig& config, int changes = 2) {
  fs::create_directories(dir);
  test::writeFile(dir / "inspect.json", R"({"format": "shaftwatch-inspect", "version": 1})");
  ChangeSet set;
  set.limit.registration_source = "given";
  for (int i = 1; i <= changes; ++i) {
    DetectedChange c;
    c.id = i;
    c.kind = i % 2 ? ChangeKind::Loss : ChangeKind::Gain;
    c.box.center = {0.5, 0.5, -10.0 * i};
    c.box.extent = {0.1, 0.4, 0.5};
    c.depth_m = 10.0 * i;
    set.changes.push_back(c);
  }
  ChangesSources sources;
  const VolumeConfig& v = config.align.fuse.volume;
  sources.extra_parameters = {{"voxel_size_m", v.voxel_size_m},
                              {"truncation_m", v.truncation_m},
                              {"free_space_m", v.free_space_m}};
  saveChanges(dir / "changes.json", changesToJson(set, config.change, sources));
}

// A project in `root`/project.swproj with both campaigns and the inspection under `root`.
Project sampleProject(const fs::path& root) {
  Project p;
  p.site = {"Grube Erika", "Schacht 2", "Gef\xc3\xa4hrdungsbereich Nord"};
  p.inspector = "A. M\xc3\xbcller";
  p.reference.path = makeCampaign(root / "campaigns" / "2025-11", "{\"name\": \"2025\"}\n");
  p.current.path = makeCampaign(root / "campaigns" / "2026-05", "{\"name\": \"2026\"}\n");
  p.reference.manifest_sha256 = campaignManifestSha256(p.reference.path);
  p.current.manifest_sha256 = campaignManifestSha256(p.current.path);
  p.parameters = inspectionParameters(sampleConfig());
  p.inspection_dir = root / "inspection";
  makeInspection(p.inspection_dir, sampleConfig());
  p.review.created_by = "shaftwatch test";
  p.review.parameters = loadChanges(p.inspection_dir / "changes.json").parameters;
  p.review.decisions = {record(1, ChangeKind::Loss, 10, ReviewStatus::Confirmed),
                        record(2, ChangeKind::Gain, 20, ReviewStatus::Rejected)};
  p.review.decisions[0].review.note = "Spalling below the bunton,\nabout 7 cm deep.";
  p.review.decisions[0].review.severity = Severity::High;
  p.review.decisions[0].review.deadline = "2026-06-01";
  p.review.orphaned = {record(7, ChangeKind::Loss, 33.5, ReviewStatus::Pending)};
  return p;
}

std::string errorOf(const std::string& text, const fs::path& file = "/site/p.swproj") {
  try {
    (void)parseProject(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

json sampleJson(const fs::path& root) {
  return json::parse(projectText(sampleProject(root), root / "project.swproj"));
}

TEST(ProjectFile, RoundTripKeepsEveryField) {
  test::TempDir dir;
  const fs::path file = dir / "project.swproj";
  const Project in = sampleProject(dir.path());
  saveProject(file, in);
  EXPECT_FALSE(fs::exists(dir / ("project.swproj.tmp-" + std::to_string(::getpid()))));

  const Project out = loadProject(file);
  EXPECT_EQ(out.site.mine, in.site.mine);
  EXPECT_EQ(out.site.shaft, in.site.shaft);
  EXPECT_EQ(out.site.compartment, in.site.compartment);
  EXPECT_EQ(out.inspector, in.inspector);
  EXPECT_EQ(out.reference.path, in.reference.path);
  EXPECT_EQ(out.current.path, in.current.path);
  EXPECT_EQ(out.reference.manifest_sha256, in.reference.manifest_sha256);
  EXPECT_EQ(out.current.manifest_sha256, sha256Hex(std::string_view("{\"name\": \"2026\"}\n")));
  EXPECT_EQ(out.parameters, in.parameters);
  EXPECT_EQ(out.inspection_dir, in.inspection_dir);
  EXPECT_EQ(out.created_by, std::string("shaftwatch ") + SHAFTWATCH_VERSION);
  EXPECT_TRUE(isIsoUtcTimestamp(out.saved_at)) << out.saved_at;
  EXPECT_EQ(out.review.created_by, "shaftwatch test");
  EXPECT_EQ(out.review.parameters, in.review.parameters);
  ASSERT_EQ(out.review.decisions.size(), 2u);
  EXPECT_EQ(out.review.decisions[0].review, in.review.decisions[0].review);
  EXPECT_EQ(out.review.decisions[1].review.status, ReviewStatus::Rejected);
  EXPECT_EQ(out.review.decisions[0].center, in.review.decisions[0].center);
  ASSERT_EQ(out.review.orphaned.size(), 1u);
  EXPECT_EQ(out.review.orphaned[0].change_id, 7);

  // Read back and written again: not a byte moves.
  const std::string text = test::readFile(file);
  EXPECT_EQ(projectText(out, file), text);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.substr(0, 17), "{\n \"created_by\": ");  // keys sorted, one-space indent
  EXPECT_TRUE(test::contains(text, "\"format\": \"shaftwatch-project\""));
  EXPECT_TRUE(test::contains(text, "\"version\": 1"));
}

TEST(ProjectFile, SameProjectGivesSameBytes) {
  test::TempDir dir;
  const Project p = sampleProject(dir.path());
  Project shuffled = p;
  std::swap(shuffled.review.decisions[0], shuffled.review.decisions[1]);
  EXPECT_EQ(projectText(p, dir / "a.swproj"), projectText(shuffled, dir / "a.swproj"));
}

TEST(ProjectFile, PathsAreRelativeAndSurviveAMove) {
  test::TempDir dir;
  const fs::path site = dir / "site";
  Project p = sampleProject(site);
  fs::create_directories(site / "projects");
  const fs::path file = site / "projects" / "inspection-2026.swproj";
  saveProject(file, p);
  const json doc = json::parse(test::readFile(file));
  EXPECT_EQ(doc.at("reference").at("path"), "../campaigns/2025-11");
  EXPECT_EQ(doc.at("current").at("path"), "../campaigns/2026-05");
  EXPECT_EQ(doc.at("inspection_dir"), "../inspection");
  EXPECT_FALSE(test::contains(test::readFile(file), dir.path().string()));

  // The whole site folder goes to another disk (here: another name).
  const fs::path moved = dir / "archive" / "site-2026";
  fs::create_directories(moved.parent_path());
  fs::rename(site, moved);
  const Project out = loadProject(moved / "projects" / "inspection-2026.swproj");
  EXPECT_EQ(out.reference.path, moved / "campaigns" / "2025-11");
  EXPECT_EQ(out.inspection_dir, moved / "inspection");
  const ProjectCheck check = checkProject(out);
  EXPECT_EQ(check.reference.state, CampaignState::Unchanged);
  EXPECT_EQ(check.current.state, CampaignState::Unchanged);
  EXPECT_EQ(check.inspection, InspectionState::Complete);
  EXPECT_TRUE(check.upToDate()) << check.problems.front();

  // A project beside its data, and an absolute path in a file written by hand.
  Project beside = out;
  beside.inspection_dir = moved / "projects";
  const json b = json::parse(projectText(beside, moved / "projects" / "p.swproj"));
  EXPECT_EQ(b.at("inspection_dir"), ".");
  json hand = b;
  hand["current"]["path"] = "/data/campaigns/2026/";
  EXPECT_EQ(parseProject(hand.dump(), moved / "p.swproj").current.path,
            fs::path("/data/campaigns/2026"));
}

TEST(ProjectFile, NewerVersionIsRefusedSayingWhichThisBuildReads) {
  test::TempDir dir;
  json doc = sampleJson(dir.path());
  doc["version"] = 2;
  const std::string e = errorOf(doc.dump(), "/site/shaft2.swproj");
  EXPECT_TRUE(test::contains(e, "/site/shaft2.swproj: version: "));
  EXPECT_TRUE(test::contains(
      e, "was written by a newer ShaftWatch (version 2); this build reads version 1"))
      << e;
  doc["version"] = 0;
  EXPECT_TRUE(test::contains(errorOf(doc.dump()), "this build reads version 1"));
  doc["version"] = "1";
  EXPECT_TRUE(test::contains(errorOf(doc.dump()), "version: must be an integer"));
}

TEST(ProjectFile, CorruptTruncatedAndForeignFilesAreRefusedNamingTheFile) {
  test::TempDir dir;
  const std::string text = sampleJson(dir.path()).dump(1) + "\n";
  // Every cut of the file, in steps, is refused naming it (the last one is whitespace only).
  for (std::size_t cut = 0; cut + 1 < text.size(); cut += 37) {
    SCOPED_TRACE(cut);
    EXPECT_TRUE(test::contains(errorOf(text.substr(0, cut)), "/site/p.swproj: "));
  }
  EXPECT_TRUE(test::contains(errorOf("\x89PNG\r\n\x1a\n"), "not valid JSON"));
  EXPECT_TRUE(test::contains(errorOf("[1, 2]"), "the top level must be a JSON object"));
  // A review.json opened as a project.
  const std::string review = reviewText(reviewToJson(sampleProject(dir.path()).review));
  EXPECT_TRUE(test::contains(errorOf(review),
                             "format: is not \"shaftwatch-project\"; this is not a ShaftWatch "
                             "project file"));

  // Loading a file names it too.
  test::writeFile(dir / "empty.swproj", "");
  try {
    (void)loadProject(dir / "empty.swproj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "empty.swproj")) << e.what();
  }
  EXPECT_THROW((void)loadProject(dir / "missing.swproj"), InputError);
}

TEST(ProjectFile, EveryBreakOfTheContractNamesTheKey) {
  test::TempDir dir;
  const json good = sampleJson(dir.path());
  struct Case {
    const char* pointer;  // JSON pointer of the value to replace
    json value;
    const char* expected;
  };
  const Case cases[] = {
      {"/site", "Erika", "site: must be an object, not string"},
      {"/site/mine", 3, "site.mine: must be a string"},
      {"/reference/path", nullptr, "reference.path: must be a string, not null"},
      {"/current/manifest_sha256", "ABC", "current.manifest_sha256: \"ABC\" is not a SHA-256"},
      {"/saved_at", "yesterday", "saved_at: \"yesterday\" is not a UTC time"},
      {"/parameters/voxel_size_m", 0, "parameters.voxel_size_m: must be in [0.0001, 10] m"},
      {"/parameters/projection", "fisheye",
       "parameters.projection: must be \"auto\", \"cube-map\" or"},
      {"/parameters/opening_px", 1.5, "parameters.opening_px: must be an integer"},
      {"/parameters", json::array(), "parameters: must be an object, not array"},
      {"/review/decisions/0/status", "maybe",
       "review.decisions[0].status: \"maybe\" is not a review status"},
      {"/review/decisions/1/change_id", 1, "review.decisions[1].change_id: change 1 has an"},
      {"/review/format", "x", "review.format: is not \"shaftwatch-review\""},
      {"/review", 5, "review: the top level must be a JSON object"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pointer);
    json doc = good;
    doc[json::json_pointer(c.pointer)] = c.value;
    const std::string e = errorOf(doc.dump());
    EXPECT_TRUE(test::contains(e, std::string("/site/p.swproj: ") + c.expected)) << e;
  }
  for (const char* key : {"/site", "/reference", "/parameters", "/review", "/format"}) {
    SCOPED_TRACE(key);
    json doc = good;
    doc.erase(std::string(key).substr(1));
    EXPECT_TRUE(test::contains(errorOf(doc.dump()), "missing key")) << errorOf(doc.dump());
  }
  // Unknown keys, here and in the nested objects, are ignored; optional ones may be missing.
  json doc = good;
  doc["written_by_version_1_1"] = {1, 2, 3};
  doc["site"]["level"] = "-840";
  doc.erase("inspector");
  doc.erase("inspection_dir");
  const Project p = parseProject(doc.dump(), dir / "p.swproj");
  EXPECT_EQ(p.inspector, "");
  EXPECT_TRUE(p.inspection_dir.empty());
  EXPECT_EQ(p.site.mine, "Grube Erika");
}

TEST(ProjectFile, ProjectTextRefusesWhatWouldNotReadBack) {
  test::TempDir dir;
  Project p = sampleProject(dir.path());
  p.reference.manifest_sha256 = "not a hash";
  EXPECT_THROW((void)projectText(p, dir / "p.swproj"), std::invalid_argument);
  p = sampleProject(dir.path());
  p.parameters["merge_gap_m"] = -1;
  try {
    (void)projectText(p, dir / "p.swproj");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(test::contains(e.what(), "parameters.merge_gap_m")) << e.what();
  }
  p = sampleProject(dir.path());
  p.review.decisions[1].change_id = 1;
  EXPECT_THROW((void)projectText(p, dir / "p.swproj"), std::invalid_argument);
  // Nothing of it reached the disk.
  EXPECT_THROW(saveProject(dir / "p.swproj", p), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "p.swproj"));
}

TEST(ProjectFile, CheckFindsChangedAndMissingCampaigns) {
  test::TempDir dir;
  Project p = sampleProject(dir.path());
  ProjectCheck check = checkProject(p);
  EXPECT_TRUE(check.upToDate()) << check.problems.front();
  EXPECT_EQ(check.changes, 2u);
  EXPECT_EQ(check.reference.manifest, p.reference.path / "campaign.json");
  EXPECT_EQ(check.reference.manifest_sha256, p.reference.manifest_sha256);

  // One byte of the current manifest changed: its hash no longer matches.
  test::writeFile(p.current.path / "campaign.json", "{\"name\": \"2027\"}\n");
  check = checkProject(p);
  EXPECT_EQ(check.reference.state, CampaignState::Unchanged);
  EXPECT_EQ(check.current.state, CampaignState::Changed);
  EXPECT_EQ(check.current.manifest_sha256, sha256Hex(std::string_view("{\"name\": \"2027\"}\n")));
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_TRUE(test::contains(check.problems[0], (p.current.path / "campaign.json").string()));
  EXPECT_TRUE(test::contains(check.problems[0], "has changed since it was added"));

  // The reference deleted, the current given as its manifest and re-recorded.
  fs::remove_all(p.reference.path);
  p.current.path /= "campaign.json";
  p.current.manifest_sha256 = campaignManifestSha256(p.current.path);
  check = checkProject(p);
  EXPECT_EQ(check.reference.state, CampaignState::Missing);
  EXPECT_EQ(check.current.state, CampaignState::Unchanged);
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_TRUE(test::contains(check.problems[0], "reference campaign is missing"));

  p.reference.path.clear();
  EXPECT_EQ(checkProject(p).reference.state, CampaignState::NotSet);
}

TEST(ProjectFile, CheckFindsStaleAndUnfinishedInspections) {
  test::TempDir dir;
  Project p = sampleProject(dir.path());

  // The project's parameters were edited after the inspection ran.
  p.parameters["merge_gap_m"] = 0.5;
  ProjectCheck check = checkProject(p);
  EXPECT_EQ(check.inspection, InspectionState::Complete);
  EXPECT_FALSE(check.parameters_match);
  EXPECT_TRUE(check.review_matches);
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_TRUE(test::contains(check.problems[0], "merge_gap_m: 0.35 there, 0.5 in the project"))
      << check.problems[0];
  // An empty parameter object means the defaults: sampleConfig differs from them.
  p.parameters = json::object();
  EXPECT_FALSE(checkProject(p).parameters_match);

  // The decisions belong to another run of the detection.
  p = sampleProject(dir.path());
  p.review.parameters["merge_gap_m"] = 0.1;
  check = checkProject(p);
  EXPECT_TRUE(check.parameters_match);
  EXPECT_FALSE(check.review_matches);

  p = sampleProject(dir.path());
  fs::remove(p.inspection_dir / "changes.json");
  EXPECT_EQ(checkProject(p).inspection, InspectionState::Incomplete);
  test::writeFile(p.inspection_dir / "changes.json", "{\"format\": ");
  check = checkProject(p);
  EXPECT_EQ(check.inspection, InspectionState::Damaged);
  EXPECT_TRUE(test::contains(check.problems.at(0), "changes.json")) << check.problems.at(0);
  fs::remove(p.inspection_dir / "inspect.json");
  EXPECT_EQ(checkProject(p).inspection, InspectionState::NotInspection);
  fs::remove_all(p.inspection_dir);
  EXPECT_EQ(checkProject(p).inspection, InspectionState::Missing);
  p.inspection_dir.clear();
  check = checkProject(p);
  EXPECT_EQ(check.inspection, InspectionState::NotRun);
  EXPECT_EQ(check.problems, std::vector<std::string>{"the inspection has not been run yet"});
}

// `shaftwatch info PROJECT`: runInfo's stdout, captured through a file.
struct InfoOutput {
  int status = -1;
  std::string out;
};
InfoOutput runInfoOn(const fs::path& project, const fs::path& capture) {
  std::fflush(stdout);
  const int saved = ::dup(1);
  std::FILE* f = std::fopen(capture.c_str(), "w");
  ::dup2(::fileno(f), 1);
  InfoOutput r;
  r.status = cli::runInfo({project.string()}, NullProgress::instance());
  std::fflush(stdout);
  ::dup2(saved, 1);
  ::close(saved);
  std::fclose(f);
  r.out = test::readFile(capture);
  return r;
}

TEST(ProjectFile, InfoDescribesAndChecksAProject) {
  test::TempDir dir;
  Project p = sampleProject(dir.path());
  const fs::path file = dir / "shaft2.swproj";
  saveProject(file, p);
  InfoOutput r = runInfoOn(file, dir / "out.txt");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(test::contains(r.out, "site               Grube Erika / Schacht 2 / Gef")) << r.out;
  EXPECT_TRUE(test::contains(r.out, "(campaign.json unchanged)")) << r.out;
  EXPECT_TRUE(test::contains(r.out, "voxel 0.030 m, cylindrical, threshold fixed 12.0 mm"));
  EXPECT_TRUE(test::contains(r.out, "(complete, 2 changes)")) << r.out;
  EXPECT_TRUE(test::contains(r.out, "1 confirmed, 1 rejected, 0 pending; 1 orphaned")) << r.out;
  EXPECT_TRUE(test::contains(r.out, "up to date")) << r.out;

  // The current campaign edited, the autosave read the same way.
  test::writeFile(p.current.path / "campaign.json", "{}");
  saveProject(dir / "shaft2.swproj.autosave", p);
  r = runInfoOn(dir / "shaft2.swproj.autosave", dir / "out.txt");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(test::contains(r.out, "(campaign.json changed)")) << r.out;
  EXPECT_TRUE(test::contains(r.out, "1 problem(s):")) << r.out;
  EXPECT_TRUE(test::contains(r.out, "NOT up to date")) << r.out;
}

// The default projection is decided per campaign (cylindrical for profiler rings); a project
// says so as "auto", and one written before, with "cube-map", keeps the cube map.
TEST(InspectionParameters, TheProjectionIsAutomaticUnlessAProjectChoseOne) {
  const InspectionConfig defaults;
  EXPECT_EQ(defaults.align.fuse.projection, PointsProjection::Auto);
  EXPECT_EQ(inspectionParameters(defaults).at("projection"), "auto");
  InspectionConfig config;
  applyInspectionParameters(json{{"projection", "cube-map"}}, config);
  EXPECT_EQ(config.align.fuse.projection, PointsProjection::CubeMap);
  applyInspectionParameters(json{{"projection", "auto"}}, config);
  EXPECT_EQ(config.align.fuse.projection, PointsProjection::Auto);
}

TEST(InspectionParameters, RoundTripThroughInspectionConfig) {
  const InspectionConfig in = sampleConfig();
  const json p = inspectionParameters(in);
  EXPECT_EQ(p.size(), 21u);
  EXPECT_EQ(p.at("projection"), "cylindrical");
  EXPECT_EQ(p.at("registration_m"), nullptr);

  InspectionConfig out;
  applyInspectionParameters(json::parse(p.dump()), out);  // through text, as from a file
  EXPECT_EQ(out.change.threshold_m, 0.012);
  EXPECT_FALSE(out.change.registration_m.has_value());
  EXPECT_EQ(out.change.min_area_m2, 0.05);
  EXPECT_EQ(out.change.merge_gap_m, 0.35);
  EXPECT_EQ(out.change.join_gap_m, 0.8);
  EXPECT_EQ(out.change.false_rate_per_100m, 0.25);
  EXPECT_EQ(out.change.opening_px, 2);
  EXPECT_EQ(out.change.min_weight, 6);
  EXPECT_FALSE(out.change.point_check);
  EXPECT_EQ(out.align.fuse.volume.voxel_size_m, 0.03);
  EXPECT_EQ(out.align.fuse.volume.truncation_m, 0.09);
  EXPECT_EQ(out.align.fuse.volume.free_space_m, 0.3);
  EXPECT_EQ(out.align.fuse.projection, PointsProjection::Cylindrical);
  EXPECT_FALSE(out.align.frame.hold_tilt);
  EXPECT_EQ(inspectionParameters(out), p);

  // The keys changes.json records are exactly the detection's and the volume's.
  ChangesSources sources;
  sources.extra_parameters = {
      {"voxel_size_m", 0.03}, {"truncation_m", 0.09}, {"free_space_m", 0.3}};
  ChangeSet empty;
  empty.limit.registration_source = "given";
  const json written = changesToJson(empty, in.change, sources).at("parameters");
  for (auto it = written.begin(); it != written.end(); ++it) {
    SCOPED_TRACE(it.key());
    EXPECT_EQ(p.at(it.key()), it.value());
  }
  EXPECT_EQ(written.size() + 2, p.size());  // plus projection and hold_tilt
}

TEST(InspectionParameters, MissingKeysKeepDefaultsAndTheVoxelSetsTheBands) {
  InspectionConfig c;
  applyInspectionParameters(json::object(), c);
  EXPECT_EQ(inspectionParameters(c), inspectionParameters(InspectionConfig{}));

  applyInspectionParameters({{"voxel_size_m", 0.05}, {"unknown", "ignored"}}, c);
  EXPECT_EQ(c.align.fuse.volume.voxel_size_m, 0.05);
  EXPECT_DOUBLE_EQ(c.align.fuse.volume.truncation_m, 0.15);  // 3 voxels, as inspect --voxel
  EXPECT_DOUBLE_EQ(c.align.fuse.volume.free_space_m, 0.15 + 7 * 0.05);
  EXPECT_EQ(c.change.merge_gap_m, ChangeConfig{}.merge_gap_m);

  // null clears an optional threshold; elsewhere it is "absent".
  c.change.threshold_m = 0.01;
  applyInspectionParameters({{"threshold_m", nullptr}, {"merge_gap_m", nullptr}}, c);
  EXPECT_FALSE(c.change.threshold_m.has_value());
  EXPECT_EQ(c.change.merge_gap_m, ChangeConfig{}.merge_gap_m);
}

TEST(InspectionParameters, BadValuesAreRefusedNamingTheKeyAndChangeNothing) {
  struct Case {
    json parameters;
    const char* key;
    const char* problem;
  };
  const Case cases[] = {
      {{{"voxel_size_m", "2 cm"}}, "voxel_size_m", "must be a number, not string"},
      {{{"voxel_size_m", 20}}, "voxel_size_m", "must be in [0.0001, 10] m, not 20"},
      {{{"voxel_size_m", 0.02}, {"truncation_m", 0.01}}, "truncation_m", "one voxel or more"},
      {{{"free_space_m", 0.01}}, "free_space_m", "the truncation or more"},
      {{{"threshold_m", 0}}, "threshold_m", "must be in (0, 1] m"},
      {{{"registration_m", -0.001}}, "registration_m", "must be in [0, 1] m"},
      {{{"merge_gap_m", 6}}, "merge_gap_m", "must be in [0, 5] m, not 6"},
      {{{"min_weight", 0}}, "min_weight", "integer in [1, 65535], not 0"},
      {{{"closing_px", 1e10}}, "closing_px", "must be an integer, not 10000000000.0"},
      {{{"hold_tilt", 1}}, "hold_tilt", "must be true or false, not 1"},
      {{{"point_check", "yes"}}, "point_check", "must be true or false, not \"yes\""},
      {{{"projection", 3}}, "projection", "not number"},
      {{{"min_typical_weight", 0}}, "min_typical_weight", "must be in (0, 1]"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.parameters.dump());
    InspectionConfig c = sampleConfig();
    try {
      applyInspectionParameters(k.parameters, c);
      ADD_FAILURE() << "accepted";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key(), k.key);
      EXPECT_TRUE(test::contains(e.problem(), k.problem)) << e.problem();
    }
    EXPECT_EQ(inspectionParameters(c), inspectionParameters(sampleConfig()));
  }
  InspectionConfig c;
  EXPECT_THROW(applyInspectionParameters(json::array(), c), ParameterError);
}

}  // namespace
}  // namespace sw
