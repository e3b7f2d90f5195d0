#pragma once
// The outline colour of a change kind as a QColor: core's kindRgb (core/change/Changes.h), which
// every picture of a change uses.

#include <QColor>

#include "core/change/Changes.h"

namespace sw::ui {

inline QColor changeKindColour(ChangeKind kind) {
  const auto rgb = kindRgb(kind);
  return QColor(rgb[0], rgb[1], rgb[2]);
}

}  // namespace sw::ui
