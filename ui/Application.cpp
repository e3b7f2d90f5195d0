#include "ui/Application.h"

#include <QApplication>
#include <QStringList>

#include "ui/MainWindow.h"

namespace sw::ui {

int runApplication(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("ShaftWatch"));
  QApplication::setOrganizationName(QStringLiteral("ShaftWatch"));
  QApplication::setApplicationVersion(QStringLiteral(SHAFTWATCH_VERSION));
  MainWindow window;
  // Optional positional arguments: REFERENCE [CURRENT] campaign directories.
  const QStringList args = QApplication::arguments().mid(1);
  if (!args.isEmpty()) window.openCampaign(args.at(0), true);
  if (args.size() > 1) window.openCampaign(args.at(1), false);
  window.show();
  return QApplication::exec();
}

}  // namespace sw::ui
