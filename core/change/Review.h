#pragma once
// The inspector's decision on a detected change. Plain types shared by the change list, the 3D
// view (box colours) and, later, the project file and the report.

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

}  // namespace sw
