// review.json (docs/review-format.md): decisions read back exactly, the same decisions always
// give the same bytes, every break of the contract is refused naming the key, and decisions
// carry over to a re-run of the detection with the same parameters.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/change/ChangesFile.h"
#include "core/change/ReviewFile.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

using nlohmann::json;

json sampleParameters() {
  return {{"threshold_m", nullptr}, {"merge_gap_m", 0.2},       {"min_area_m2", 0.02},
          {"opening_px", 1},        {"voxel_m", 0.1 / 3},       {"smoothing_m", 0.1},
          {"min_weight", 4},        {"registration_m", 1.0 / 7}};
}

DetectedChange change(int id, ChangeKind kind, Eigen::Vector3d center) {
  DetectedChange c;
  c.id = id;
  c.kind = kind;
  c.box.center = center;
  c.box.extent = {0.1, 0.6, 0.7};
  c.depth_m = -center.z();
  c.score = 0.5;
  return c;
}

// Centres a printer with too few digits would not bring back, and a negative zero.
std::vector<DetectedChange> sampleChanges() {
  return {change(1, ChangeKind::Loss, {1.0 / 3, -2.5e-9, -12.000000000000002}),
          change(2, ChangeKind::Gain, {-0.0, 2.0 / 3, -23.5}),
          change(3, ChangeKind::Loss, {-1.1, 0.4, -23.75}),
          change(4, ChangeKind::Gain, {0.9, -0.9, -47.125})};
}

std::vector<ChangeReview> sampleReviews() {
  std::vector<ChangeReview> r(4);
  r[0].status = ReviewStatus::Confirmed;
  r[0].note = "Spalling below the bunton,\nabout 7 cm deep. \"Watch it\" \xc3\xa4\xc3\xb6\xc3\xbc";
  r[0].inspector = "A. M\xc3\xbcller";
  r[0].decided_at = "2026-05-04T09:15:30Z";
  r[0].severity = Severity::High;
  r[0].action = "Scale and bolt";
  r[0].deadline = "2026-06-01";
  r[1].status = ReviewStatus::Rejected;
  r[1].note = "cable tray, moved";
  r[1].inspector = "jdoe";
  r[1].decided_at = "2026-05-04T09:16:00Z";
  // r[2] stays blank: no record.
  r[3].note = "look again next survey";  // pending with a note is a record
  r[3].inspector = "jdoe";
  r[3].decided_at = "2024-02-29T23:59:59Z";
  return r;
}

ReviewRecord sampleOrphan() {
  ReviewRecord o;
  o.change_id = 2;  // may repeat an id of `decisions`
  o.kind = ChangeKind::Loss;
  o.center = {5, 5, -80.5};
  o.depth_m = 80.5;
  o.review.status = ReviewStatus::Confirmed;
  o.review.severity = Severity::Critical;
  return o;
}

ReviewDocument sampleDoc() {
  return makeReviewDocument(sampleParameters(), sampleChanges(), sampleReviews(), {sampleOrphan()});
}

void expectSameRecord(const ReviewRecord& a, const ReviewRecord& b) {
  EXPECT_EQ(a.change_id, b.change_id);
  EXPECT_EQ(a.kind, b.kind);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.center[i], b.center[i]);
    EXPECT_EQ(std::signbit(a.center[i]), std::signbit(b.center[i]));
  }
  EXPECT_EQ(a.depth_m, b.depth_m);
  EXPECT_EQ(a.review, b.review);
}

TEST(ReviewFile, RoundTripKeepsEveryFieldExactly) {
  test::TempDir dir;
  const ReviewDocument in = sampleDoc();
  ASSERT_EQ(in.decisions.size(), 3u);  // the blank review of change 3 is left out
  EXPECT_EQ(in.decisions[2].change_id, 4);
  saveReview(dir / "review.json", in);
  EXPECT_FALSE(std::filesystem::exists(dir / ("review.json.tmp-" + std::to_string(::getpid()))));
  const ReviewDocument out = loadReview(dir / "review.json");

  EXPECT_EQ(out.created_by, std::string("shaftwatch ") + SHAFTWATCH_VERSION);
  EXPECT_EQ(parametersFingerprint(out.parameters), parametersFingerprint(sampleParameters()));
  EXPECT_EQ(out.parameters.at("voxel_m").get<double>(), 0.1 / 3);
  ASSERT_EQ(out.decisions.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    expectSameRecord(in.decisions[i], out.decisions[i]);
  }
  EXPECT_TRUE(std::signbit(out.decisions[1].center.x()));  // -0.0 stays -0.0
  EXPECT_EQ(out.decisions[0].review.note, sampleReviews()[0].note);
  EXPECT_EQ(out.decisions[0].review.severity, Severity::High);
  EXPECT_EQ(out.decisions[2].review.status, ReviewStatus::Pending);
  ASSERT_EQ(out.orphaned.size(), 1u);
  expectSameRecord(out.orphaned[0], sampleOrphan());
}

TEST(ReviewFile, SameDecisionsGiveSameBytesWhateverTheirOrder) {
  test::TempDir dir;
  saveReview(dir / "a.json", sampleDoc());
  ReviewDocument shuffled = sampleDoc();
  std::swap(shuffled.decisions[0], shuffled.decisions[2]);
  saveReview(dir / "b.json", shuffled);
  const std::string a = test::readFile(dir / "a.json");
  EXPECT_EQ(a, test::readFile(dir / "b.json"));
  EXPECT_EQ(a.substr(0, 17), "{\n \"created_by\": ");  // one-space indent, keys in order
  EXPECT_EQ(a.back(), '\n');
  // Read back and written again: not a byte moves.
  EXPECT_EQ(reviewText(reviewToJson(parseReview(a, "a.json"))), a);
}

TEST(ReviewFile, WritesEveryKeyOfEveryRecord) {
  const json doc = reviewToJson(sampleDoc());
  EXPECT_EQ(doc.at("format"), "shaftwatch-review");
  EXPECT_EQ(doc.at("version"), 1);
  const json& d = doc.at("decisions").at(0);
  EXPECT_EQ(d.size(), 11u);
  EXPECT_EQ(d.at("change_id"), 1);
  EXPECT_EQ(d.at("kind"), "loss");
  EXPECT_EQ(d.at("status"), "confirmed");
  EXPECT_EQ(d.at("severity"), "high");
  EXPECT_EQ(d.at("deadline"), "2026-06-01");
  EXPECT_EQ(doc.at("decisions").at(1).at("severity"), "none");
  EXPECT_EQ(doc.at("decisions").at(1).at("deadline"), "");
  EXPECT_EQ(doc.at("orphaned").at(0).at("change_id"), 2);
}

TEST(ReviewFile, ReadsAMinimalFileFromAnotherWriter) {
  const std::string text = R"({"format": "shaftwatch-review", "version": 1, "parameters": {},
    "decisions": [{"change_id": 7, "kind": "gain", "center": [0, 1, -2], "depth_m": 2,
                   "status": "rejected", "severity": null, "comment": "unknown keys are ignored"}]})";
  const ReviewDocument doc = parseReview(text, "review.json");
  EXPECT_EQ(doc.created_by, "");
  EXPECT_TRUE(doc.orphaned.empty());
  ASSERT_EQ(doc.decisions.size(), 1u);
  EXPECT_EQ(doc.decisions[0].change_id, 7);
  EXPECT_EQ(doc.decisions[0].center, Eigen::Vector3d(0, 1, -2));
  EXPECT_EQ(doc.decisions[0].review.status, ReviewStatus::Rejected);
  EXPECT_EQ(doc.decisions[0].review.severity, Severity::None);
  EXPECT_EQ(doc.decisions[0].review.note, "");
}

TEST(ReviewFile, EnumStringsAndTimesParse) {
  EXPECT_EQ(parseReviewStatus("confirmed"), ReviewStatus::Confirmed);
  EXPECT_EQ(parseReviewStatus("pending"), ReviewStatus::Pending);
  EXPECT_EQ(parseReviewStatus("Confirmed"), std::nullopt);
  EXPECT_EQ(parseSeverity("critical"), Severity::Critical);
  EXPECT_EQ(parseSeverity("none"), Severity::None);
  EXPECT_EQ(parseSeverity(""), std::nullopt);
  static_assert(isIsoUtcTimestamp("2026-05-04T09:15:30Z"));
  static_assert(isIsoDate("2024-02-29") && !isIsoDate("2023-02-29") && !isIsoDate("1900-02-29"));
  static_assert(isIsoDate("2000-02-29") && !isIsoDate("2026-04-31") && !isIsoDate("2026-13-01"));
  static_assert(!isIsoUtcTimestamp("2026-05-04T24:00:00Z") &&
                !isIsoUtcTimestamp("2026-05-04 09:15:30Z") &&
                !isIsoUtcTimestamp("2026-05-04T09:15:30+01:00") &&
                !isIsoUtcTimestamp("2026-05-04T09:15:30.5Z"));
}

struct Rejection {
  const char* name;
  std::function<void(json&)> mutate;
  const char* message;  // the whole "FILE: KEY: problem"
};

TEST(ReviewFile, RefusesEveryBreakOfTheContractNamingTheKey) {
  const std::vector<Rejection> cases = {
      {"not an object", [](json& d) { d = json::array(); },
       "review.json: the top level must be a JSON object"},
      {"format missing", [](json& d) { d.erase("format"); },
       "review.json: format: missing key \"format\""},
      {"wrong format", [](json& d) { d["format"] = "shaftwatch-changes"; },
       "review.json: format: is not \"shaftwatch-review\"; this is not a review file"},
      {"newer version", [](json& d) { d["version"] = 2; },
       "review.json: version: version 2 was written by a newer ShaftWatch (this one reads "
       "version 1)"},
      {"huge version", [](json& d) { d["version"] = 18446744073709551615u; },
       "review.json: version: version 18446744073709551615 was written by a newer ShaftWatch "
       "(this one reads version 1)"},
      {"version 0", [](json& d) { d["version"] = 0; },
       "review.json: version: version 0 is not supported (this reads version 1)"},
      {"version fractional", [](json& d) { d["version"] = 1.0; },
       "review.json: version: must be an integer"},
      {"created_by a number", [](json& d) { d["created_by"] = 3; },
       "review.json: created_by: must be a string, not number"},
      {"parameters missing", [](json& d) { d.erase("parameters"); },
       "review.json: parameters: missing key \"parameters\""},
      {"parameters a string", [](json& d) { d["parameters"] = "x"; },
       "review.json: parameters: must be an object"},
      {"decisions missing", [](json& d) { d.erase("decisions"); },
       "review.json: decisions: missing key \"decisions\""},
      {"decisions an object", [](json& d) { d["decisions"] = json::object(); },
       "review.json: decisions: must be an array"},
      {"decision not an object", [](json& d) { d["decisions"][1] = 5; },
       "review.json: decisions[1]: must be an object"},
      {"change_id missing", [](json& d) { d["decisions"][0].erase("change_id"); },
       "review.json: decisions[0].change_id: missing key \"change_id\""},
      {"change_id zero", [](json& d) { d["decisions"][0]["change_id"] = 0; },
       "review.json: decisions[0].change_id: must be an integer in [1, 2147483647], not 0"},
      {"change_id negative", [](json& d) { d["decisions"][0]["change_id"] = -3; },
       "review.json: decisions[0].change_id: must be an integer in [1, 2147483647], not -3"},
      {"change_id too large", [](json& d) { d["decisions"][0]["change_id"] = 2147483648LL; },
       "review.json: decisions[0].change_id: must be an integer in [1, 2147483647], not "
       "2147483648"},
      {"change_id fractional", [](json& d) { d["decisions"][0]["change_id"] = 1.5; },
       "review.json: decisions[0].change_id: must be an integer in [1, 2147483647], not 1.5"},
      {"change_id a string", [](json& d) { d["decisions"][0]["change_id"] = "1"; },
       "review.json: decisions[0].change_id: must be an integer in [1, 2147483647], not string"},
      {"change_id repeated", [](json& d) { d["decisions"][2]["change_id"] = 2; },
       "review.json: decisions[2].change_id: change 2 has an earlier decision too"},
      {"kind unknown", [](json& d) { d["decisions"][1]["kind"] = "bump"; },
       "review.json: decisions[1].kind: \"bump\" is not a kind of change (\"gain\" or \"loss\")"},
      {"kind missing", [](json& d) { d["decisions"][1].erase("kind"); },
       "review.json: decisions[1].kind: missing key \"kind\""},
      {"center short",
       [](json& d) {
         d["decisions"][0]["center"] = {1, 2};
       },
       "review.json: decisions[0].center: must be an array of 3 numbers"},
      {"center mistyped", [](json& d) { d["decisions"][0]["center"][2] = "deep"; },
       "review.json: decisions[0].center[2]: must be a number, not string"},
      {"depth missing", [](json& d) { d["decisions"][0].erase("depth_m"); },
       "review.json: decisions[0].depth_m: missing key \"depth_m\""},
      {"depth null", [](json& d) { d["decisions"][0]["depth_m"] = nullptr; },
       "review.json: decisions[0].depth_m: must be a number, not null"},
      {"status missing", [](json& d) { d["decisions"][0].erase("status"); },
       "review.json: decisions[0].status: missing key \"status\""},
      {"status unknown", [](json& d) { d["decisions"][0]["status"] = "Confirmed"; },
       "review.json: decisions[0].status: \"Confirmed\" is not a review status (\"pending\", "
       "\"confirmed\" or \"rejected\")"},
      {"note a number", [](json& d) { d["decisions"][0]["note"] = 1; },
       "review.json: decisions[0].note: must be a string, not number"},
      {"inspector an array", [](json& d) { d["decisions"][0]["inspector"] = json::array(); },
       "review.json: decisions[0].inspector: must be a string, not array"},
      {"decided_at local time",
       [](json& d) { d["decisions"][0]["decided_at"] = "2026-05-04 09:15"; },
       "review.json: decisions[0].decided_at: \"2026-05-04 09:15\" is not a UTC time "
       "\"YYYY-MM-DDTHH:MM:SSZ\""},
      {"decided_at impossible",
       [](json& d) { d["decisions"][1]["decided_at"] = "2026-02-30T10:00:00Z"; },
       "review.json: decisions[1].decided_at: \"2026-02-30T10:00:00Z\" is not a UTC time "
       "\"YYYY-MM-DDTHH:MM:SSZ\""},
      {"severity unknown", [](json& d) { d["decisions"][0]["severity"] = "urgent"; },
       "review.json: decisions[0].severity: \"urgent\" is not a severity (\"none\", \"low\", "
       "\"medium\", \"high\" or \"critical\")"},
      {"severity a number", [](json& d) { d["decisions"][0]["severity"] = 3; },
       "review.json: decisions[0].severity: must be a string, not number"},
      {"action a bool", [](json& d) { d["decisions"][0]["action"] = true; },
       "review.json: decisions[0].action: must be a string, not boolean"},
      {"deadline with time",
       [](json& d) { d["decisions"][0]["deadline"] = "2026-06-01T00:00:00Z"; },
       "review.json: decisions[0].deadline: \"2026-06-01T00:00:00Z\" is not a date "
       "\"YYYY-MM-DD\""},
      {"orphaned an object", [](json& d) { d["orphaned"] = json::object(); },
       "review.json: orphaned: must be an array"},
      {"orphan bad kind", [](json& d) { d["orphaned"][0]["kind"] = "none"; },
       "review.json: orphaned[0].kind: \"none\" is not a kind of change (\"gain\" or \"loss\")"},
      {"orphan bad centre", [](json& d) { d["orphaned"][0]["center"] = 5; },
       "review.json: orphaned[0].center: must be an array of 3 numbers"},
  };
  for (const Rejection& c : cases) {
    json doc = reviewToJson(sampleDoc());
    c.mutate(doc);
    try {
      (void)parseReview(doc.dump(), "review.json");
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), c.message) << c.name;
    }
  }
}

TEST(ReviewFile, RefusesTextThatIsNotJson) {
  const std::string text = reviewText(reviewToJson(sampleDoc()));
  try {
    (void)parseReview(text.substr(0, 60), "cut.json");
    ADD_FAILURE() << "cut file accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "cut.json: byte 61: not valid JSON")) << e.what();
  }
  std::string huge = text;
  huge.replace(huge.find("80.5"), 4, "1e999");
  try {
    (void)parseReview(huge, "review.json");
    ADD_FAILURE() << "1e999 accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "review.json: not valid JSON")) << e.what();
  }
}

TEST(ReviewFile, WriterRefusesWhatTheReaderWouldRefuse) {
  const auto refused = [](const ReviewDocument& doc) -> std::string {
    try {
      (void)reviewToJson(doc);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  ReviewDocument d = sampleDoc();
  d.decisions[1].center.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused(d), "reviewToJson: decisions[1].center[1]: must be finite");
  d = sampleDoc();
  d.decisions[0].review.decided_at = "yesterday";
  EXPECT_EQ(refused(d),
            "reviewToJson: decisions[0].decided_at: \"yesterday\" is not a UTC time "
            "\"YYYY-MM-DDTHH:MM:SSZ\"");
  d = sampleDoc();
  d.decisions[2].change_id = 1;  // sorted first: the repeat is the second record
  EXPECT_EQ(refused(d),
            "reviewToJson: decisions[1].change_id: change 1 has an earlier decision too");
  d = sampleDoc();
  d.orphaned[0].change_id = 0;
  EXPECT_EQ(refused(d),
            "reviewToJson: orphaned[0].change_id: must be an integer in [1, 2147483647], not 0");
  EXPECT_THROW((void)makeReviewDocument(sampleParameters(), sampleChanges(), {}),
               std::invalid_argument);
  EXPECT_THROW((void)makeReviewDocument(json::array(), {}, {}), std::invalid_argument);
}

TEST(ReviewFile, MissingFileIsAnInputErrorNamingIt) {
  test::TempDir dir;
  try {
    (void)loadReview(dir / "review.json");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "review.json")) << e.what();
  }
  EXPECT_EQ(reviewPathFor("/data/inspection/changes.json"),
            std::filesystem::path("/data/inspection/review.json"));
}

// ---- carry-over to a re-run of the detection ----

TEST(ReviewCarryOver, SameSetCarriesEveryDecision) {
  const ReviewDocument doc = parseReview(reviewText(reviewToJson(sampleDoc())), "review.json");
  const CarryOverResult r = carryOverReviews(doc, sampleParameters(), sampleChanges());
  EXPECT_TRUE(r.parameters_match);
  EXPECT_TRUE(r.differences.empty());
  ASSERT_EQ(r.reviews.size(), 4u);
  const std::vector<ChangeReview> expected = sampleReviews();
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(r.reviews[i], expected[i]) << i;
  ASSERT_EQ(r.carried.size(), 3u);
  EXPECT_EQ(r.carried[0].from_id, 1);
  EXPECT_EQ(r.carried[0].to_id, 1);
  EXPECT_EQ(r.carried[0].distance_m, 0);
  EXPECT_EQ(r.carried[2].from_id, 4);
  EXPECT_EQ(r.carried[2].to_id, 4);
  // The earlier orphan (a loss at 80.5 m) still finds nothing.
  ASSERT_EQ(r.orphaned.size(), 1u);
  EXPECT_EQ(r.orphaned[0].center, Eigen::Vector3d(5, 5, -80.5));
}

TEST(ReviewCarryOver, CentresMovedFiveCentimetresAndRenumberedStillCarry) {
  std::vector<DetectedChange> rerun = sampleChanges();
  const Eigen::Vector3d shift(0.03, -0.03, 0.0265);  // |shift| = 0.05 m
  for (DetectedChange& c : rerun) {
    c.box.center += shift;
    c.id += 10;  // a new change above them all would renumber them
  }
  const CarryOverResult r = carryOverReviews(sampleDoc(), sampleParameters(), rerun);
  ASSERT_EQ(r.carried.size(), 3u);
  for (const CarriedReview& c : r.carried) {
    EXPECT_EQ(c.to_id, c.from_id + 10);
    EXPECT_NEAR(c.distance_m, 0.05, 1e-4);
  }
  EXPECT_EQ(r.reviews[0].status, ReviewStatus::Confirmed);
  EXPECT_EQ(r.reviews[1].status, ReviewStatus::Rejected);
  EXPECT_TRUE(r.reviews[2].isBlank());
  EXPECT_EQ(r.reviews[3].note, "look again next survey");
  EXPECT_EQ(r.orphaned.size(), 1u);  // only the earlier orphan
}

TEST(ReviewCarryOver, ADecisionWhoseChangeIsGoneIsReportedOrphaned) {
  std::vector<DetectedChange> rerun = sampleChanges();
  rerun.erase(rerun.begin() + 1);  // change 2 (rejected) is not found again
  const CarryOverResult r = carryOverReviews(sampleDoc(), sampleParameters(), rerun);
  EXPECT_TRUE(r.parameters_match);
  ASSERT_EQ(r.reviews.size(), 3u);
  EXPECT_EQ(r.reviews[0].status, ReviewStatus::Confirmed);
  EXPECT_TRUE(r.reviews[1].isBlank());
  EXPECT_EQ(r.reviews[2].note, "look again next survey");
  EXPECT_EQ(r.carried.size(), 2u);
  ASSERT_EQ(r.orphaned.size(), 2u);
  EXPECT_EQ(r.orphaned[0].change_id, 2);
  EXPECT_EQ(r.orphaned[0].kind, ChangeKind::Gain);
  EXPECT_EQ(r.orphaned[0].review.note, "cable tray, moved");
  EXPECT_EQ(r.orphaned[1].center, Eigen::Vector3d(5, 5, -80.5));  // the earlier orphan
}

TEST(ReviewCarryOver, DifferentParametersCarryNothingAndSayWhy) {
  json other = sampleParameters();
  other["merge_gap_m"] = 0.3;
  other.erase("voxel_m");
  const CarryOverResult r = carryOverReviews(sampleDoc(), other, sampleChanges());
  EXPECT_FALSE(r.parameters_match);
  EXPECT_TRUE(r.carried.empty());
  ASSERT_EQ(r.reviews.size(), 4u);
  for (const ChangeReview& v : r.reviews)
    EXPECT_TRUE(v.isBlank());
  EXPECT_EQ(r.orphaned.size(), 4u);  // three decisions and the earlier orphan
  ASSERT_EQ(r.differences.size(), 2u);
  EXPECT_EQ(r.differences[0].key, "merge_gap_m");
  EXPECT_EQ(r.differences[0].before, "0.2");
  EXPECT_EQ(r.differences[0].now, "0.3");
  EXPECT_EQ(r.differences[1].key, "voxel_m");
  EXPECT_EQ(r.differences[1].now, "");
  EXPECT_EQ(r.reason,
            "the detection parameters differ (merge_gap_m: 0.2 before, 0.3 now; voxel_m: "
            "0.03333333333333333 before, absent now)");
}

TEST(ReviewCarryOver, MatchesAreOneToOneOfTheSameKindAndNearestFirst) {
  const json params = sampleParameters();
  ReviewDocument doc;
  doc.parameters = params;
  ReviewRecord a;
  a.change_id = 1;
  a.kind = ChangeKind::Loss;
  a.center = {0, 0, -10};
  a.review.status = ReviewStatus::Confirmed;
  ReviewRecord b = a;
  b.change_id = 2;
  b.center = {0.1, 0, -10};
  b.review.status = ReviewStatus::Rejected;
  ReviewRecord g = a;
  g.change_id = 3;
  g.kind = ChangeKind::Gain;
  g.center = {0, 0, -20};
  doc.decisions = {a, b, g};

  // One loss between the two loss decisions, nearer to b; a gain decision over a loss change.
  const std::vector<DetectedChange> rerun = {change(1, ChangeKind::Loss, {0.08, 0, -10}),
                                             change(2, ChangeKind::Loss, {0, 0, -20})};
  const CarryOverResult r = carryOverReviews(doc, params, rerun);
  ASSERT_EQ(r.carried.size(), 1u);
  EXPECT_EQ(r.carried[0].from_id, 2);  // b is 2 cm away, a 8 cm
  EXPECT_EQ(r.reviews[0].status, ReviewStatus::Rejected);
  EXPECT_TRUE(r.reviews[1].isBlank());  // a gain decision never lands on a loss
  ASSERT_EQ(r.orphaned.size(), 2u);
  EXPECT_EQ(r.orphaned[0].change_id, 1);
  EXPECT_EQ(r.orphaned[1].change_id, 3);

  // Beyond the tolerance nothing carries; a wider tolerance brings it back.
  const std::vector<DetectedChange> far = {change(1, ChangeKind::Gain, {0, 0.3, -20})};
  EXPECT_TRUE(carryOverReviews(doc, params, far).carried.empty());
  EXPECT_EQ(carryOverReviews(doc, params, far, {0.35}).carried.size(), 1u);
}

TEST(ReviewCarryOver, ParametersReadBackFromChangesJsonKeepTheirFingerprint) {
  ChangeSet set;
  set.limit.registration_source = "measured";
  set.changes = sampleChanges();
  ChangeConfig config;
  config.threshold_m = 0.1 / 3;
  ChangesSources sources;
  sources.extra_parameters = {{"voxel_m", 0.02}};
  const json written = changesToJson(set, config, sources);
  const LoadedChanges loaded = parseChanges(changesText(written), "changes.json");
  EXPECT_EQ(parametersFingerprint(loaded.parameters), parametersFingerprint(written["parameters"]));

  std::vector<ChangeReview> reviews(loaded.set.changes.size());
  reviews[2].status = ReviewStatus::Confirmed;
  const ReviewDocument doc = parseReview(
      reviewText(reviewToJson(makeReviewDocument(loaded.parameters, loaded.set.changes, reviews))),
      "review.json");
  const LoadedChanges again = parseChanges(changesText(written), "changes.json");
  const CarryOverResult r = carryOverReviews(doc, again.parameters, again.set.changes);
  EXPECT_TRUE(r.parameters_match);
  EXPECT_EQ(r.reviews, reviews);
}

}  // namespace
}  // namespace sw
