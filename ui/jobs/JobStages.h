#pragma once
// Core names its progress stages in English ("fusing", "reading frames"). These are the ones
// the app shows, listed here so that lupdate offers them for translation.

#include <QString>

namespace sw::ui {

// The stage as shown to the user: translated when known, first letter upper case.
QString displayStage(const QString& core_stage);

}  // namespace sw::ui
