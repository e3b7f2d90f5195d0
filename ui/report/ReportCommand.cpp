// clang-format off
// Core first: the volume headers reach TBB, which declares a function `emit` (Qt's macro).
#include "core/report/ReportData.h"
// clang-format on
#include "ui/report/ReportCommand.h"

#include <sys/stat.h>
#include <unistd.h>

#include <QGuiApplication>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/cli/Args.h"
#include "core/pipeline/Inspection.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"
#include "ui/report/ReportExport.h"
#include "ui/settings/Translation.h"

namespace sw::ui {
namespace fs = std::filesystem;

namespace {

// The report draws with QPainter, whose fonts need a QGuiApplication; with no display the
// offscreen platform serves (TOOLCHAIN.md item 6).
std::unique_ptr<QGuiApplication> ensureGuiApplication() {
  if (QCoreApplication::instance() != nullptr) return nullptr;
  if (std::getenv("QT_QPA_PLATFORM") == nullptr) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  // Without a login session (cron, ssh, a container) there is no XDG_RUNTIME_DIR, and Qt warns
  // on stderr before making /tmp/runtime-USER itself. A private folder of our own, made as Qt
  // would make it (owner only), keeps the command's output to what it has to say.
  if (std::getenv("XDG_RUNTIME_DIR") == nullptr) {
    const std::string dir = "/tmp/shaftwatch-runtime-" + std::to_string(::getuid());
    struct stat st {};
    if ((::mkdir(dir.c_str(), 0700) == 0 || errno == EEXIST) && ::lstat(dir.c_str(), &st) == 0 &&
        S_ISDIR(st.st_mode) && st.st_uid == ::getuid() && (st.st_mode & 0077) == 0)
      setenv("XDG_RUNTIME_DIR", dir.c_str(), 1);
  }
  static int argc = 1;
  static char name[] = "shaftwatch";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QGuiApplication>(argc, argv);
}

ReportData loadReportData(const fs::path& input) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError(displayName(input), "no such file or directory");
  if (fs::is_directory(input, ec)) {
    if (!isInspectionDirectory(input) && !fs::is_regular_file(input / "changes.json", ec))
      throw InputError(displayName(input),
                       "is neither a project file (.swproj) nor an inspect output folder (it has "
                       "no inspect.json or changes.json)");
    return makeReportDataFromInspection(input);
  }
  return makeReportData(loadProject(input), input);
}

}  // namespace

int runReportCommand(const std::vector<std::string>& args, Progress& progress) {
  const cli::Args a(args,
                    {{"--out", "PDF", "the report to write"},
                     {"--csv", "CSV", "also write the findings as CSV"},
                     {"--json", "JSON", "also write the findings as JSON"},
                     {"--language", "CODE", "the report's language: en (the default) or de"}},
                    1, 1);
  const fs::path out = a.required("--out");
  cli::checkOutputFile("--out", out);
  const std::optional<std::string> csv = a.value("--csv"), json = a.value("--json");
  const std::string language = a.value("--language").value_or("en");
  const QStringList languages = availableLanguages();
  if (language != "en" && !languages.contains(QString::fromStdString(language)))
    throw UsageError("--language: no translation for \"" + language +
                     "\" (available: " + languages.join(QStringLiteral(", ")).toStdString() + ")");
  if (csv) cli::checkOutputFile("--csv", *csv);
  if (json) cli::checkOutputFile("--json", *json);

  progress.update("report: reading the inspection", 0);
  const ReportData data = loadReportData(a.positional()[0]);
  const auto app = ensureGuiApplication();
  if (language != "en")
    installTextTranslation(*QCoreApplication::instance(), QString::fromStdString(language));
  ReportExportRequest request;
  request.pdf = out;
  if (csv) request.csv = *csv;
  if (json) request.json = *json;
  const int pages = writeReport(data, request, progress);

  const ReportCounts& n = data.counts;
  std::printf("report: %d pages -> %s\n", pages, out.string().c_str());
  std::printf("changes: %d (%d confirmed, %d rejected, %d pending)%s\n", n.gain + n.loss,
              n.confirmed, n.rejected, n.pending,
              data.has_decisions ? "" : "; an inspection folder: no decisions recorded");
  if (csv) std::printf("findings CSV -> %s\n", csv->c_str());
  if (json) std::printf("findings JSON -> %s\n", json->c_str());
  for (const std::string& w : data.warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("fingerprint: %s\n", data.fingerprint.c_str());
  return 0;
}

}  // namespace sw::ui
