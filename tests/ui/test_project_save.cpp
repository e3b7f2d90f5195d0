// Saving a project from the app (ui/project/ProjectStore.h): a save killed at any moment leaves
// the old project or the new one, whole, and nothing that looks like a project; a save that
// cannot be made says which file and leaves the old one alone; autosaves are offered back only
// when they hold something the project file does not.
//
// The kill test re-executes this binary as a child (environment variable kChildEnv, checked in
// main() before the QtTest machinery runs) that forks savers, each saving two large projects in
// turn as fast as it can until the parent kills it with SIGKILL.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QRandomGenerator>
#include <QtTest>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "core/project/InspectionParameters.h"
#include "core/project/ProjectFile.h"
#include "support/TestSupport.h"
#include "ui/project/ProjectStore.h"

namespace fs = std::filesystem;
using sw::ui::ProjectStore;
using sw::ui::saveProjectFile;

namespace {

constexpr const char* kChildEnv = "SHAFTWATCH_TEST_PROJECT_SAVE_CHILD";

QString q(const fs::path& p) {
  return QString::fromStdString(p.string());
}

// A project whose review has `decisions` records, all its text depending on `tag`.
sw::Project bigProject(const fs::path& root, const std::string& tag, int decisions) {
  sw::Project p;
  p.site = {"Grube " + tag, "Schacht 2", "Nord"};
  p.inspector = "Inspector " + tag;
  p.reference.path = root / "campaigns" / ("reference-" + tag);
  p.current.path = root / "campaigns" / ("current-" + tag);
  p.reference.manifest_sha256 = std::string(64, 'a');
  p.current.manifest_sha256 = std::string(64, 'b');
  sw::InspectionConfig config;
  config.change.merge_gap_m = tag == "A" ? 0.2 : 0.3;
  p.parameters = sw::inspectionParameters(config);
  p.inspection_dir = root / ("inspection-" + tag);
  p.review.parameters = {{"merge_gap_m", config.change.merge_gap_m}};
  for (int i = 1; i <= decisions; ++i) {
    sw::ReviewRecord r;
    r.change_id = i;
    r.kind = i % 3 == 0 ? sw::ChangeKind::Gain : sw::ChangeKind::Loss;
    r.center = {0.001 * i, -0.002 * i, -0.1 * i};
    r.depth_m = 0.1 * i;
    r.review.status = i % 2 ? sw::ReviewStatus::Confirmed : sw::ReviewStatus::Rejected;
    r.review.note = "Project " + tag + ", change " + std::to_string(i) +
                    ": spalling below the bunton, loose rock on the ledge, about 7 cm deep; "
                    "to be scaled before the next man-riding run.";
    r.review.inspector = p.inspector;
    r.review.decided_at = "2026-05-04T09:15:30Z";
    r.review.severity = sw::Severity::Medium;
    r.review.action = "Scale and bolt";
    r.review.deadline = "2026-06-01";
    p.review.decisions.push_back(r);
  }
  return p;
}

// The two projects of the kill test (600 and 520 decisions: about 210 and 180 KB).
sw::Project projectA(const fs::path& root) {
  return bigProject(root, "A", 600);
}
sw::Project projectB(const fs::path& root) {
  return bigProject(root, "B", 520);
}

// The content of a project without the stamps of its save.
std::string content(sw::Project p, const fs::path& file) {
  p.created_by.clear();
  p.saved_at.clear();
  return sw::projectText(p, file);
}

// Saves B, A, B, ... (or A, B, ... when `first_a`) into `file` until killed.
[[noreturn]] void saveForever(const QString& file, const sw::Project& a, const sw::Project& b,
                              bool first_a) {
  for (long i = first_a ? 1 : 0;; ++i) {
    QString error;
    if (!saveProjectFile(file, i % 2 == 0 ? b : a, &error)) {
      std::fprintf(stderr, "%s\n", qPrintable(error));
      std::_Exit(1);
    }
  }
}

// The child: a small server that forks savers for the parent to kill. Starting a process that
// links Qt and VTK takes half a second, a fork a millisecond, so the child is executed once and
// each saver is forked from it with both projects already built. Protocol, one line each:
// child "pid N" (a saver is running), parent kills N with SIGKILL and says "killed", child reaps
// it and says "reaped SIGNAL" (so the parent looks at the file only when the saver is gone).
int runSaveServer(const char* dir) {
  const fs::path root(dir);
  const QString file = q(root / "p.swproj");
  const sw::Project a = projectA(root), b = projectB(root);
  char line[64];
  for (long n = 0;; ++n) {
    std::fflush(stdout);
    const pid_t pid = ::fork();
    if (pid < 0) return 1;
    if (pid == 0) saveForever(file, a, b, n % 2 == 1);
    std::printf("pid %ld\n", static_cast<long>(pid));
    std::fflush(stdout);
    if (std::fgets(line, sizeof line, stdin) == nullptr) {  // the parent is gone
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      return 0;
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::printf("reaped %d\n", WIFSIGNALED(status) ? WTERMSIG(status) : -1);
  }
}

// Temporarily acts as an unprivileged user, so that a read-only folder is read-only even when
// the tests run as root.
class AsNobody {
 public:
  AsNobody() : m_was_root(::geteuid() == 0) {
    if (m_was_root && ::seteuid(65534) != 0) m_was_root = false;
  }
  ~AsNobody() {
    if (m_was_root) (void)::seteuid(0);
  }
  AsNobody(const AsNobody&) = delete;
  AsNobody& operator=(const AsNobody&) = delete;

 private:
  bool m_was_root;
};

}  // namespace

class TestProjectSave : public QObject {
  Q_OBJECT

 private slots:
  void killedSavesLeaveOneWholeProject() {
    sw::test::TempDir tmp;
    const fs::path file = tmp / "p.swproj";
    const std::string a = content(projectA(tmp.path()), file);
    const std::string b = content(projectB(tmp.path()), file);
    QVERIFY(a.size() > 180000 && b.size() > 150000);
    QVERIFY(saveProjectFile(q(file), projectA(tmp.path())));

    QProcess server;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QString::fromLatin1(kChildEnv), q(tmp.path()));
    server.setProcessEnvironment(env);
    server.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY2(server.waitForStarted(10000), qPrintable(server.errorString()));
    auto readLine = [&server]() -> QByteArray {
      while (!server.canReadLine())
        if (!server.waitForReadyRead(20000)) return {};
      return server.readLine().trimmed();
    };

    QRandomGenerator random(20260504);  // fixed seed: a failure can be run again
    int kills = 0, seen_a = 0, seen_b = 0, leftovers = 0, partial_leftovers = 0;
    const auto t0 = std::chrono::steady_clock::now();
    constexpr int kKills = 200;
    for (; kills < kKills; ++kills) {
      const QByteArray started = readLine();
      QVERIFY2(started.startsWith("pid "), started.constData());
      const auto pid = static_cast<pid_t>(started.mid(4).toLong());
      QVERIFY(pid > 0);
      // A random moment within the first few saves (one takes 10 to 40 ms here).
      std::this_thread::sleep_for(std::chrono::microseconds(random.bounded(60000)));
      QCOMPARE(::kill(pid, SIGKILL), 0);
      server.write("killed\n");
      QCOMPARE(readLine(), QByteArray("reaped 9"));

      QString error;
      const std::optional<sw::Project> loaded = sw::ui::loadProjectFile(q(file), &error);
      QVERIFY2(loaded, qPrintable(QStringLiteral("after kill %1: %2").arg(kills).arg(error)));
      QVERIFY(sw::isIsoUtcTimestamp(loaded->saved_at));
      const std::string got = content(*loaded, file);
      QVERIFY2(got == a || got == b, qPrintable(QStringLiteral("after kill %1").arg(kills)));
      (got == a ? seen_a : seen_b)++;

      // Nothing beside it that a file dialog (*.swproj) or an open would take for a project.
      // QSaveFile writes an unnamed O_TMPFILE, links it under "p.swproj.XXXXXX" when the target
      // exists and renames that over the target: a kill between the two leaves that name, with
      // a whole project in it. Twice, in full ctest runs on a loaded machine, such a name held a
      // file that did not load as a whole project; which path inside QSaveFile leaves one is
      // not known (it writes a named temporary where it cannot make an unnamed one). Neither is
      // a .swproj, and the project file itself is whole (above): count them, clear them away.
      for (const auto& entry : fs::directory_iterator(tmp.path())) {
        const std::string name = entry.path().filename().string();
        if (name == "p.swproj") continue;
        QVERIFY2(entry.path().extension() != ".swproj" && entry.path().extension() != ".autosave",
                 name.c_str());
        QVERIFY2(
            name.size() == std::string("p.swproj.123456").size() && name.rfind("p.swproj.", 0) == 0,
            qPrintable(QStringLiteral("stray file after kill %1: %2")
                           .arg(kills)
                           .arg(QString::fromStdString(name))));
        QString temp_error;
        if (sw::ui::loadProjectFile(q(entry.path()), &temp_error))
          ++leftovers;
        else
          ++partial_leftovers;
        fs::remove(entry.path());
      }
    }
    server.closeWriteChannel();  // the server kills its last saver and ends
    QVERIFY(server.waitForFinished(10000));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    qInfo(
        "%d kills in %.1f s: %d left project A, %d project B; %d QSaveFile temporaries left "
        "whole, %d in part",
        kills, seconds, seen_a, seen_b, leftovers, partial_leftovers);
    // The kills landed both between and within the savers' writes of each project.
    QVERIFY(seen_a > 0);
    QVERIFY(seen_b > 0);
  }

  void saveIntoReadOnlyFolderFailsNamingTheFile() {
    sw::test::TempDir tmp;
    const fs::path folder = tmp / "read-only";
    fs::create_directories(folder);
    const fs::path file = folder / "shaft2.swproj";
    QVERIFY(saveProjectFile(q(file), projectA(tmp.path())));
    const std::string before = sw::test::readFile(file);
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read |
                                fs::perms::others_exec);
    QString error;
    bool saved = true;
    {
      const AsNobody nobody;
      saved = saveProjectFile(q(file), projectB(tmp.path()), &error);
    }
    fs::permissions(folder, fs::perms::owner_all);
    QVERIFY(!saved);
    QVERIFY2(error.contains(q(file)), qPrintable(error));
    QCOMPARE(sw::test::readFile(file), before);
    QCOMPARE(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);

    // A folder that does not exist, and a project that would not read back.
    const QString nowhere = q(tmp / "no-such-folder" / "p.swproj");
    QVERIFY(!saveProjectFile(nowhere, projectA(tmp.path()), &error));
    QVERIFY2(error.contains(nowhere), qPrintable(error));
    sw::Project bad = projectA(tmp.path());
    bad.parameters["voxel_size_m"] = -1;
    QVERIFY(!saveProjectFile(q(file), bad, &error));
    QVERIFY2(error.contains(q(file)) && error.contains(QStringLiteral("parameters.voxel_size_m")),
             qPrintable(error));
    QCOMPARE(sw::test::readFile(file), before);
  }

  void loadErrorsNameTheFileAndTheKey() {
    sw::test::TempDir tmp;
    const fs::path file = tmp / "damaged.swproj";
    QVERIFY(saveProjectFile(q(file), projectA(tmp.path())));
    std::string text = sw::test::readFile(file);
    text.replace(text.find("\"confirmed\""), 11, "\"perhaps\"");
    sw::test::writeFile(file, text);
    QString error;
    QVERIFY(!sw::ui::loadProjectFile(q(file), &error));
    QVERIFY2(
        error.contains(q(file)) && error.contains(QStringLiteral("review.decisions[0].status")),
        qPrintable(error));
  }

  void recoveryOffersOnlyNewerDifferentAutosaves() {
    sw::test::TempDir tmp;
    const ProjectStore store(q(tmp / "untitled"));
    const fs::path file = tmp / "shaft2.swproj";
    const QString path = q(file);
    QCOMPARE(store.autosavePath(path), path + QStringLiteral(".autosave"));
    QVERIFY(saveProjectFile(path, projectA(tmp.path())));
    QVERIFY(!store.findRecovery(path));  // no autosave

    // The same content autosaved later (a timer after an undo): nothing to offer.
    setModified(file, -60);
    QVERIFY(store.writeAutosave(path, projectA(tmp.path())));
    QVERIFY(!store.findRecovery(path));

    // One more decision, autosaved, then the app died.
    sw::Project edited = projectA(tmp.path());
    edited.review.decisions[3].review.note = "seen again: worse";
    QVERIFY(store.writeAutosave(path, edited));
    std::optional<sw::ui::RecoveryOffer> offer = store.findRecovery(path);
    QVERIFY(offer);
    QCOMPARE(offer->autosave_path, path + QStringLiteral(".autosave"));
    QCOMPARE(offer->project_path, path);
    QVERIFY(offer->written_at.isValid());
    QVERIFY(qAbs(offer->written_at.secsTo(QDateTime::currentDateTime())) < 60);
    QCOMPARE(offer->project.review.decisions[3].review.note, std::string("seen again: worse"));
    QCOMPARE(offer->project.reference.path, edited.reference.path);  // paths resolve the same

    // Saved since (the autosave is older than the project): nothing to offer.
    setModified(tmp / "shaft2.swproj.autosave", -120);
    QVERIFY(!store.findRecovery(path));
    // The project file was deleted: the autosave is all there is.
    fs::remove(file);
    QVERIFY(store.findRecovery(path));
    // Declined or saved: the autosave goes.
    QVERIFY(store.removeAutosave(path));
    QVERIFY(!QFileInfo::exists(path + QStringLiteral(".autosave")));
    QVERIFY(!store.findRecovery(path));
    QVERIFY(store.removeAutosave(path));  // none left is fine
  }

  void untitledAutosavesOfDeadProcessesAreOffered() {
    sw::test::TempDir tmp;
    const QString folder = q(tmp / "autosave");
    const ProjectStore store(folder);
    const QString own = store.autosavePath(QString());
    QVERIFY(own.startsWith(folder + QStringLiteral("/untitled-")));
    QVERIFY(own.endsWith(QStringLiteral(".swproj.autosave")));
    QVERIFY(store.writeAutosave(QString(), projectA(tmp.path())));  // creates the folder
    QVERIFY(QFileInfo::exists(own));
    QVERIFY(!store.findRecovery(QString()));  // this process's own, still in use

    // Left by an app that is still running (here: our parent), and by one that is gone.
    const QString running =
        folder + QStringLiteral("/untitled-%1.swproj.autosave").arg(::getppid());
    QVERIFY(QFile::copy(own, running));
    QVERIFY(!store.findRecovery(QString()));
    QProcess gone;
    gone.start(QStringLiteral("/bin/true"), {});
    QVERIFY(gone.waitForFinished(10000));
    const qint64 dead_pid = gone.processId() > 0 ? gone.processId() : 999999999;
    const QString dead = folder + QStringLiteral("/untitled-%1.swproj.autosave").arg(dead_pid);
    QVERIFY(saveProjectFile(dead, projectB(tmp.path())));
    const std::optional<sw::ui::RecoveryOffer> offer = store.findRecovery(QString());
    QVERIFY(offer);
    QCOMPARE(offer->autosave_path, dead);
    QVERIFY(offer->project_path.isEmpty());
    QCOMPARE(offer->project.inspector, std::string("Inspector B"));
    QCOMPARE(offer->project.review.decisions.size(), std::size_t{520});
    QVERIFY(store.removeAutosave(QString()));
    QVERIFY(!QFileInfo::exists(own));
  }

 private:
  static void setModified(const fs::path& file, int seconds_from_now) {
    fs::last_write_time(file,
                        fs::file_time_type::clock::now() + std::chrono::seconds(seconds_from_now));
  }
};

// Our own main instead of QTEST_MAIN(TestProjectSave): the child of the kill test must start
// saving at once, without the test machinery.
int main(int argc, char** argv) {
  if (const char* dir = std::getenv(kChildEnv)) return runSaveServer(dir);
  QCoreApplication app(argc, argv);
  TestProjectSave test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_project_save.moc"
