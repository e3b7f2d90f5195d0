#include "support/ChangeScorer.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <tuple>

#include "core/change/ChangesFile.h"
#include "core/util/Statistics.h"

namespace sw::test {
namespace {

bool boxContains(const Box3& box, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector3d q = box.axes * (p - box.center);
  return (q.cwiseAbs().array() <= (0.5 * box.extent.array() + margin)).all();
}

struct Candidate {
  bool optional;
  double distance_m;
  std::size_t detection, truth;
};

__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

std::string point(const Eigen::Vector3d& p) {
  return format("(%8.3f, %8.3f, %8.3f)", p.x(), p.y(), p.z());
}

}  // namespace

ChangeFilter issueFilter() {
  ChangeFilter f;
  f.min_footprint_m = 0.3;
  f.min_depth_m = 0.03;
  return f;
}

double truthFootprint(const sim::TruthChange& truth) {
  Eigen::Vector3d e = truth.ref_box.extent;
  std::sort(e.data(), e.data() + 3);
  return e[1];
}

bool isRequired(const sim::TruthChange& truth, const ChangeFilter& filter) {
  return truthFootprint(truth) >= filter.min_footprint_m - filter.footprint_slack_m &&
         truth.max_displacement_m >= filter.min_depth_m;
}

ScoreReport scoreChanges(const std::vector<DetectedChange>& detections,
                         const std::vector<sim::TruthChange>& truth, const ChangeFilter& filter,
                         double match_margin_m) {
  ScoreReport r;
  r.detections = detections;
  r.truth = truth;
  for (const sim::TruthChange& t : truth)
    r.required.push_back(isRequired(t, filter));

  std::vector<Candidate> candidates;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const Box3& db = detections[d].box;
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const sim::OrientedBox& tb = truth[t].ref_box;
      if (tb.contains(db.center, match_margin_m) || boxContains(db, tb.center, match_margin_m))
        candidates.push_back({!r.required[t], (db.center - tb.center).norm(), d, t});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.optional, a.distance_m, a.detection, a.truth) <
           std::tie(b.optional, b.distance_m, b.detection, b.truth);
  });

  std::vector<bool> detection_used(detections.size()), truth_used(truth.size());
  std::vector<double> center_errors, displacement_errors;
  for (const Candidate& c : candidates) {
    if (detection_used[c.detection] || truth_used[c.truth]) continue;
    detection_used[c.detection] = truth_used[c.truth] = true;
    const DetectedChange& d = detections[c.detection];
    const sim::TruthChange& t = truth[c.truth];
    MatchedPair m;
    m.detection = c.detection;
    m.truth = c.truth;
    m.required = !c.optional;
    m.kind_correct = toString(d.kind) == t.kind;
    m.center_error_m = c.distance_m;
    m.displacement_error_m = std::abs(d.max_displacement_m - t.max_displacement_m);
    r.matches.push_back(m);
    if (!m.required) {
      ++r.optional_matched;
      continue;
    }
    ++r.tp;
    r.kind_correct += m.kind_correct ? 1 : 0;
    center_errors.push_back(m.center_error_m);
    displacement_errors.push_back(m.displacement_error_m);
  }
  for (std::size_t d = 0; d < detections.size(); ++d)
    if (!detection_used[d]) r.unmatched_detections.push_back(d);
  for (std::size_t t = 0; t < truth.size(); ++t)
    if (!truth_used[t]) (r.required[t] ? r.missed_truth : r.unmatched_optional).push_back(t);
  r.fp = r.unmatched_detections.size();
  r.fn = r.missed_truth.size();

  const auto ratio = [](std::size_t num, std::size_t den) {
    return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
  };
  r.precision = ratio(r.tp, r.tp + r.fp);
  r.recall = ratio(r.tp, r.tp + r.fn);
  r.f1 = r.precision + r.recall == 0 ? 0.0 : 2 * r.precision * r.recall / (r.precision + r.recall);
  r.kind_accuracy = ratio(r.kind_correct, r.tp);
  r.median_center_error_m = median(center_errors);
  r.median_displacement_error_m = median(displacement_errors);
  for (double e : center_errors)
    r.max_center_error_m = std::max(r.max_center_error_m, e);
  for (double e : displacement_errors)
    r.max_displacement_error_m = std::max(r.max_displacement_error_m, e);
  return r;
}

ScoreReport scoreFiles(const std::filesystem::path& changes_json,
                       const std::filesystem::path& truth_json, const ChangeFilter& filter) {
  return scoreChanges(loadChanges(changes_json).set.changes, sim::loadTruth(truth_json).changes,
                      filter);
}

std::string describe(const ScoreReport& r) {
  std::string out = format(
      "precision %.3f  recall %.3f  F1 %.3f  (TP %zu, FP %zu, FN %zu; %zu matched "
      "optional)\n",
      r.precision, r.recall, r.f1, r.tp, r.fp, r.fn, r.optional_matched);
  out += format(
      "kind correct %zu of %zu (%.3f); centre error median %.3f m, max %.3f m; "
      "displacement error median %.4f m, max %.4f m\n",
      r.kind_correct, r.tp, r.kind_accuracy, r.median_center_error_m, r.max_center_error_m,
      r.median_displacement_error_m, r.max_displacement_error_m);
  out +=
      "truth  kind type            centre in ref world (m)       footprint    depth  req  "
      "det  kind  centre err  disp err\n";
  for (std::size_t t = 0; t < r.truth.size(); ++t) {
    const sim::TruthChange& tc = r.truth[t];
    out += format("%5zu  %-4s %-15s %s  %7.3f  %7.3f  %-3s  ", t, tc.kind.c_str(),
                  tc.type.empty() ? "-" : tc.type.c_str(), point(tc.ref_box.center).c_str(),
                  truthFootprint(tc), tc.max_displacement_m, r.required[t] ? "yes" : "no");
    const auto m = std::find_if(r.matches.begin(), r.matches.end(),
                                [&](const MatchedPair& p) { return p.truth == t; });
    if (m == r.matches.end()) {
      out += r.required[t] ? "MISSED\n" : "-\n";
      continue;
    }
    out += format("%3d  %-4s  %10.3f  %8.4f\n", r.detections[m->detection].id,
                  m->kind_correct ? "ok" : "WRONG", m->center_error_m, m->displacement_error_m);
  }
  if (!r.unmatched_detections.empty()) {
    out +=
        "false positives:\n  det  kind centre in ref world (m)         extent (m)             "
        "max disp  score\n";
    for (std::size_t d : r.unmatched_detections) {
      const DetectedChange& c = r.detections[d];
      out += format("  %3d  %-4s %s  %5.2f x %5.2f x %5.2f  %8.4f  %5.2f\n", c.id, toString(c.kind),
                    point(c.box.center).c_str(), c.box.extent.x(), c.box.extent.y(),
                    c.box.extent.z(), c.max_displacement_m, c.score);
    }
  }
  return out;
}

}  // namespace sw::test
