#include "ui/jobs/JobStages.h"

#include <QCoreApplication>

namespace sw::ui {
namespace {

// The stage strings of core's Progress::update and ProgressCounter calls (grep core for
// "ProgressCounter" and "update(\""). A stage missing here is shown untranslated.
[[maybe_unused]] constexpr const char* kCoreStages[] = {
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "aligning"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "fitting the shaft axis"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "cutting slices"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "writing frames"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "reading frames"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "extracting mesh"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "extracting surface points"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "fusing"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "reading volume"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "writing volume"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "simulating frames"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "reading cloud"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "slicing"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "writing mesh"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "measuring surface noise"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "comparing slices"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "measuring changes"),
    QT_TRANSLATE_NOOP("sw::ui::JobStage", "developed view: displacement"),
};

}  // namespace

QString displayStage(const QString& core_stage) {
  const QByteArray key = core_stage.toUtf8();
  QString shown = QCoreApplication::translate("sw::ui::JobStage", key.constData());
  if (!shown.isEmpty()) shown[0] = shown[0].toUpper();
  return shown;
}

}  // namespace sw::ui
