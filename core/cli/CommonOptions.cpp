#include "core/cli/CommonOptions.h"

#include "core/util/Error.h"

namespace sw::cli {

PointsProjection projectionOption(const Args& a) {
  const auto p = a.value("--projection");
  if (!p || *p == "cube-map") return PointsProjection::CubeMap;
  if (*p == "cylindrical") return PointsProjection::Cylindrical;
  throw UsageError("--projection must be cube-map or cylindrical, not " + quotedToken(*p));
}

}  // namespace sw::cli
