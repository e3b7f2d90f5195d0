#include "ui/Application.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QPixmap>
#include <QTimer>

#include "ui/MainWindow.h"

namespace sw::ui {

int runApplication(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("ShaftWatch"));
  QApplication::setOrganizationName(QStringLiteral("ShaftWatch"));
  QApplication::setApplicationVersion(QStringLiteral(SHAFTWATCH_VERSION));

  QCommandLineParser parser;
  parser.setApplicationDescription(QObject::tr("ShaftWatch: change detection in mine shafts"));
  parser.addPositionalArgument(QStringLiteral("reference"), QObject::tr("Reference campaign"));
  parser.addPositionalArgument(QStringLiteral("current"), QObject::tr("Current campaign"));
  // For documentation and tests: save a picture of the window once it is shown, then quit.
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QObject::tr("Save the window to FILE and quit."),
                                      QStringLiteral("FILE"));
  parser.addOption(screenshot);
  parser.process(app);

  MainWindow window;
  const QStringList args = parser.positionalArguments();
  if (!args.isEmpty()) window.openCampaign(args.at(0), true);
  if (args.size() > 1) window.openCampaign(args.at(1), false);
  window.show();
  if (parser.isSet(screenshot)) {
    const QString file = parser.value(screenshot);
    QTimer::singleShot(500, &window, [&window, file] {
      const bool saved = window.grab().save(file);
      QApplication::exit(saved ? 0 : 1);
    });
  }
  return QApplication::exec();
}

}  // namespace sw::ui
