#pragma once
// The inspector's decision on a detected change. Plain types shared by the change list, the 3D
// view (box colours) and, later, the project file and the report (issue 7: status, severity,
// action and deadline, note, inspector and time of the decision). review.json stores them
// (core/change/ReviewFile.h, docs/review-format.md).

#include <optional>
#include <string>
#include <string_view>

namespace sw {

enum class ReviewStatus { Pending, Confirmed, Rejected };

constexpr std::string_view toString(ReviewStatus status) {
  switch (status) {
    case ReviewStatus::Confirmed:
      return "confirmed";
    case ReviewStatus::Rejected:
      return "rejected";
    case ReviewStatus::Pending:
      break;
  }
  return "pending";
}

// "pending", "confirmed" or "rejected"; nullopt for anything else (case matters).
constexpr std::optional<ReviewStatus> parseReviewStatus(std::string_view s) {
  for (const ReviewStatus v :
       {ReviewStatus::Pending, ReviewStatus::Confirmed, ReviewStatus::Rejected})
    if (s == toString(v)) return v;
  return std::nullopt;
}

// How urgent a confirmed finding is. `None`: not assessed yet.
enum class Severity { None, Low, Medium, High, Critical };

constexpr std::string_view toString(Severity severity) {
  switch (severity) {
    case Severity::Low:
      return "low";
    case Severity::Medium:
      return "medium";
    case Severity::High:
      return "high";
    case Severity::Critical:
      return "critical";
    case Severity::None:
      break;
  }
  return "none";
}

// "none", "low", "medium", "high" or "critical"; nullopt for anything else.
constexpr std::optional<Severity> parseSeverity(std::string_view s) {
  for (const Severity v :
       {Severity::None, Severity::Low, Severity::Medium, Severity::High, Severity::Critical})
    if (s == toString(v)) return v;
  return std::nullopt;
}

struct ChangeReview {
  ReviewStatus status = ReviewStatus::Pending;
  std::string note;       // the inspector's words, UTF-8, may span lines
  std::string inspector;  // who made the last edit of this record
  // When the last edit was made: ISO 8601 UTC "YYYY-MM-DDTHH:MM:SSZ", "" before any edit.
  std::string decided_at;
  Severity severity = Severity::None;
  std::string action;    // what is to be done about it
  std::string deadline;  // by when: ISO 8601 date "YYYY-MM-DD", "" for none

  // A default record (pending, nothing written) carries no decision: review.json leaves it out.
  bool isBlank() const { return *this == ChangeReview{}; }
  bool operator==(const ChangeReview&) const = default;
};

namespace review_detail {
constexpr bool digits(std::string_view s, std::size_t from, std::size_t n, int& value) {
  value = 0;
  for (std::size_t i = from; i < from + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    value = value * 10 + (s[i] - '0');
  }
  return true;
}
}  // namespace review_detail

// A calendar date "YYYY-MM-DD" (Gregorian, years 0000 to 9999), as in a deadline.
constexpr bool isIsoDate(std::string_view s) {
  using review_detail::digits;
  int y = 0, m = 0, d = 0;
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return false;
  if (!digits(s, 0, 4, y) || !digits(s, 5, 2, m) || !digits(s, 8, 2, d)) return false;
  if (m < 1 || m > 12 || d < 1) return false;
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return d <= kDays[m - 1] + (m == 2 && leap ? 1 : 0);
}

// A UTC time "YYYY-MM-DDTHH:MM:SSZ" (seconds 00 to 59; no fractions, no offsets), as in
// ChangeReview::decided_at.
constexpr bool isIsoUtcTimestamp(std::string_view s) {
  using review_detail::digits;
  int h = 0, min = 0, sec = 0;
  if (s.size() != 20 || s[10] != 'T' || s[13] != ':' || s[16] != ':' || s[19] != 'Z') return false;
  if (!isIsoDate(s.substr(0, 10))) return false;
  if (!digits(s, 11, 2, h) || !digits(s, 14, 2, min) || !digits(s, 17, 2, sec)) return false;
  return h < 24 && min < 60 && sec < 60;
}

}  // namespace sw
