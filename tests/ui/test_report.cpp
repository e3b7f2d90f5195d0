// The inspection report (ui/report, core/report) on a short simulated shaft with one bulge (the
// inspector confirms it) and one spall (rejected, with a reason): every PDF page has content,
// pdftotext shows the findings table with the right ids and depths, the fingerprint and the
// page numbers, a folder report says every change is pending, the findings exports are
// byte-identical across runs, and the fingerprint follows the decisions.
//
// Set SHAFTWATCH_REPORT_DEMO_OUT=DIR to also render the report of the finished demo inspection
// (out/demo/inspection, with a few decisions made here) into DIR/demo-report.pdf: that is how
// docs/screenshots/report-page-*.png are made (docs/report.md).
// clang-format off
// Core first: the volume headers reach TBB, which declares a function `emit` (Qt's macro).
#include "core/change/ChangesFile.h"
#include "core/change/ReviewFile.h"
#include "core/pipeline/Inspection.h"
#include "core/project/ProjectFile.h"
#include "core/report/Findings.h"
#include "core/report/ReportData.h"
#include "core/report/ReportPatches.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/util/Sha256.h"
// clang-format on

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "support/TestSupport.h"
#include "ui/report/ReportFigures.h"
#include "ui/report/ReportPdf.h"

namespace {

namespace fs = std::filesystem;
using sw::ChangeKind;
using sw::ReviewStatus;

QString qpath(const fs::path& p) {
  return QString::fromStdString(p.string());
}

// Runs a poppler tool; fails the test when it does not exit 0.
QByteArray runTool(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
    qWarning("%s failed: %s", qPrintable(program), p.readAllStandardError().constData());
  return p.readAllStandardOutput();
}

QString pdfText(const fs::path& pdf) {
  return QString::fromUtf8(runTool(QStringLiteral("pdftotext"),
                                   {QStringLiteral("-layout"), qpath(pdf), QStringLiteral("-")}));
}

// Fraction of pixels of a page that are not white (at 40 dpi).
std::vector<double> pageInk(const fs::path& pdf, const fs::path& dir) {
  runTool(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("40"),
                                       QStringLiteral("-png"), qpath(pdf), qpath(dir / "page")});
  QStringList pages = QDir(qpath(dir)).entryList({QStringLiteral("page-*.png")}, QDir::Files);
  pages.sort();
  std::vector<double> out;
  for (const QString& name : pages) {
    const QImage img(QDir(qpath(dir)).filePath(name));
    std::size_t ink = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x)
        if (qGray(img.pixel(x, y)) < 235) ++ink;
    out.push_back(static_cast<double>(ink) / (img.width() * img.height()));
  }
  return out;
}

// The decisions of the test: the bulge confirmed, the spall rejected.
sw::ReviewDocument decisions(const sw::LoadedChanges& loaded, const std::string& spall_note) {
  std::vector<sw::ChangeReview> reviews(loaded.set.changes.size());
  for (std::size_t i = 0; i < reviews.size(); ++i) {
    sw::ChangeReview& r = reviews[i];
    r.inspector = "A. Steiger";
    r.decided_at = "2026-05-06T09:1" + std::to_string(i) + ":00Z";
    if (loaded.set.changes[i].kind == ChangeKind::Gain) {
      r.status = ReviewStatus::Confirmed;
      r.severity = sw::Severity::High;
      r.action = "Scale the loose rock and re-survey";
      r.deadline = "2026-05-20";
      r.note =
          "Bulge of the wall behind the north-west bunton; the lining has cracked over about a "
          "metre and water runs down the crack. Check again after the next blast.";
    } else {
      r.status = ReviewStatus::Rejected;
      r.note = spall_note;
    }
  }
  return sw::makeReviewDocument(loaded.parameters, loaded.set.changes, reviews);
}

sw::Project projectFor(const fs::path& campaigns, const fs::path& inspection,
                       const sw::ReviewDocument& review) {
  sw::Project p;
  p.site = {"Test mine", "Shaft 3", "cage compartment north"};
  p.inspector = "A. Steiger";
  p.reference = {campaigns / "reference",
                 sw::sha256HexOfFile(campaigns / "reference" / "campaign.json")};
  p.current = {campaigns / "current", sw::sha256HexOfFile(campaigns / "current" / "campaign.json")};
  p.inspection_dir = inspection;
  p.review = review;
  return p;
}

}  // namespace

class TestReport : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<sw::test::TempDir> m_dir;
  sw::LoadedChanges m_changes;
  fs::path inspection() const { return *m_dir / "inspection"; }
  fs::path sim() const { return *m_dir / "sim"; }
  sw::Project project(const std::string& spall_note = "Cable tray moved between the surveys") {
    return projectFor(sim(), inspection(), decisions(m_changes, spall_note));
  }
  const sw::DetectedChange& changeOf(ChangeKind kind) const {
    for (const sw::DetectedChange& c : m_changes.set.changes)
      if (c.kind == kind) return c;
    qFatal("no change of that kind");
  }

 private slots:
  // 6 m of the demo shaft: a 0.8 m bulge of 10 cm at 2.5 m, bearing 200 deg, and a 0.6 m spall
  // of 8 cm at 4 m, bearing 60 deg.
  void initTestCase() {
    m_dir = std::make_unique<sw::test::TempDir>();
    sw::sim::SimConfig c = sw::sim::presetConfig("demo", 1);
    c.shaft_length_m = 6;
    sw::sim::ChangeSpec bulge;
    bulge.depth_m = 2.5;
    bulge.bearing_deg = 200;
    bulge.width_m = bulge.height_m = 0.8;
    bulge.displacement_m = 0.1;
    sw::sim::ChangeSpec spall;
    spall.type = sw::sim::ChangeType::Spall;
    spall.depth_m = 4;
    spall.bearing_deg = 60;
    spall.width_m = spall.height_m = 0.6;
    spall.displacement_m = 0.08;
    c.changes = {bulge, spall};
    sw::sim::simulate(c, sim());
    sw::InspectionConfig ic;
    ic.reference = sim() / "reference";
    ic.current = sim() / "current";
    ic.out_dir = inspection();
    sw::runInspection(ic);
    m_changes = sw::loadChanges(inspection() / "changes.json");
    QCOMPARE(m_changes.set.changes.size(), std::size_t{2});
    QVERIFY(changeOf(ChangeKind::Gain).depth_m > 2.2 && changeOf(ChangeKind::Gain).depth_m < 2.8);
    QVERIFY(changeOf(ChangeKind::Loss).depth_m > 3.7 && changeOf(ChangeKind::Loss).depth_m < 4.3);
  }

  void gathersTheProject() {
    const sw::ReportData d = sw::makeReportData(project(), *m_dir / "test.swproj");
    QVERIFY(d.has_decisions);
    QCOMPARE(d.findings.size(), std::size_t{2});
    QCOMPARE(d.counts.confirmed, 1);
    QCOMPARE(d.counts.rejected, 1);
    QCOMPARE(d.counts.pending, 0);
    QCOMPARE(d.counts.gain, 1);
    QCOMPARE(d.counts.severity[static_cast<std::size_t>(sw::Severity::High)], 1);
    QVERIFY(d.unmatched_decisions.empty());
    QVERIFY2(d.warnings.empty(), d.warnings.empty() ? "" : d.warnings[0].c_str());
    QCOMPARE(d.reference.frames, std::size_t{11});
    QVERIFY(!d.reference.name.empty());
    QVERIFY(d.alignment.present);
    QCOMPARE(d.alignment.frames.size(), std::size_t{11});
    // Frames go down the shaft; the correction and residual are plausible figures.
    QVERIFY(d.alignment.frames.back().depth_m > d.alignment.frames.front().depth_m + 4);
    QVERIFY(d.alignment.median_rms_m > 0.001 && d.alignment.median_rms_m < 0.02);
    for (const sw::ReportFinding& f : d.findings) {
      QVERIFY(fs::exists(f.cross_section));
      QVERIFY(fs::exists(f.slice_reference));
      QVERIFY(f.length_m >= f.width_m && f.width_m > 0.1);
    }
    QVERIFY(d.changes.has_detection_limit);
    QCOMPARE(d.fingerprint.size(), std::size_t{64});
  }

  // The project as saved and loaded again (.swproj) gives the report the same data.
  void aSavedProjectGivesTheSameReport() {
    const fs::path file = *m_dir / "saved.swproj";
    sw::saveProject(file, project());
    const sw::ReportData saved = sw::makeReportData(sw::loadProject(file), file);
    const sw::ReportData memory = sw::makeReportData(project(), file);
    QCOMPARE(saved.fingerprint, memory.fingerprint);
    QCOMPARE(sw::findingsJson(saved), sw::findingsJson(memory));
    QCOMPARE(saved.counts.confirmed, 1);
  }

  void everyPageHasContentAndTheTableReads() {
    const sw::Project p = project();
    const sw::ReportData d = sw::makeReportData(p, *m_dir / "test.swproj");
    const std::vector<sw::ChangePatch> patches =
        sw::sampleChangePatches(d, {changeOf(ChangeKind::Gain).id});
    QCOMPARE(patches.size(), std::size_t{1});
    QVERIFY(!patches[0].grid.empty());
    const fs::path pdf = *m_dir / "report.pdf";
    const int pages = sw::ui::ReportPdf(d, patches).write(qpath(pdf));
    QVERIFY2(pages >= 5, qPrintable(QString::number(pages)));

    const fs::path png = *m_dir / "pages";
    fs::create_directories(png);
    const std::vector<double> ink = pageInk(pdf, png);
    QCOMPARE(static_cast<int>(ink.size()), pages);
    for (std::size_t i = 0; i < ink.size(); ++i)
      QVERIFY2(ink[i] > 0.01,
               qPrintable(QStringLiteral("page %1 is nearly blank: %2").arg(i + 1).arg(ink[i])));

    const QString text = pdfText(pdf);
    // The findings table: id, depth (2 decimals) and bearing (1 decimal) on one line.
    for (const sw::DetectedChange& c : m_changes.set.changes) {
      const QRegularExpression row(
          QStringLiteral("^\\s*%1\\s+%2\\s+%3\\s+%4")
              .arg(c.id)
              .arg(QString::number(c.depth_m, 'f', 2), QString::number(c.bearing_deg, 'f', 1),
                   QString::fromLatin1(sw::toString(c.kind))),
          QRegularExpression::MultilineOption);
      QVERIFY2(row.match(text).hasMatch(), qPrintable(row.pattern() + QStringLiteral("\n") + text));
    }
    QVERIFY(text.contains(QString::fromStdString(d.fingerprint)));
    QVERIFY(text.contains(QStringLiteral("Page 1 of %1").arg(pages)));
    QVERIFY(text.contains(QStringLiteral("Page %1 of %1").arg(pages)));
    QVERIFY(text.contains(
        QStringLiteral("Fingerprint %1").arg(QString::fromStdString(d.fingerprint.substr(0, 12)))));
    QVERIFY(text.contains(QStringLiteral("Cable tray moved between the surveys")));
    QVERIFY(text.contains(QStringLiteral("Scale the loose rock")));
    QVERIFY(text.contains(QStringLiteral("Test mine")));
    QVERIFY(text.contains(QStringLiteral("cage compartment north")));
    QVERIFY(text.contains(QStringLiteral("Change %1: gain").arg(changeOf(ChangeKind::Gain).id)));
    QVERIFY(!text.contains(QStringLiteral("Change %1: loss").arg(changeOf(ChangeKind::Loss).id)));
    QVERIFY(text.contains(QStringLiteral("Registration quality")));
    QVERIFY(text.contains(QStringLiteral("8.0 mm")) || text.contains(QStringLiteral("LoD95")));
    // A rule that is off by default says so, not "0".
    QVERIFY2(text.contains(QRegularExpression(QStringLiteral("Weight ratio\\s+off"))),
             qPrintable(text));

    // Words as they are spelt: no ligature glyphs (U+FB00 .. U+FB06, "ﬁ" for "fi") that a search
    // for "confirmed" would miss.
    for (char16_t lig = 0xFB00; lig <= 0xFB06; ++lig)
      QVERIFY2(!text.contains(QChar(lig)), qPrintable(QString(QChar(lig))));
    QVERIFY(text.contains(QStringLiteral("confirmed")));
    QVERIFY(text.contains(QStringLiteral("Sign-off")));
    // Counts in words, never "change(s)".
    QVERIFY2(!text.contains(QStringLiteral("(s)")), qPrintable(text));
    // The footer holds the whole site beside the fingerprint and page (nothing elided).
    QVERIFY(text.contains(QRegularExpression(
        QStringLiteral("Test mine, Shaft 3, cage compartment north\\s+·\\s+Inspection report"))));
    QVERIFY(!text.contains(QChar(0x2026)));
    // The developed view of the whole wall, and the confirmed change on one page with all its
    // figures.
    const QStringList pageTexts = text.split(QLatin1Char('\f'));
    QCOMPARE(static_cast<int>(pageTexts.size()) - 1, pages);  // a form feed ends every page
    QVERIFY(text.contains(QStringLiteral("Location of the changes")));
    const QString heading = QStringLiteral("Change %1: gain").arg(changeOf(ChangeKind::Gain).id);
    const auto sheet = std::find_if(pageTexts.begin(), pageTexts.end(),
                                    [&](const QString& t) { return t.contains(heading); });
    QVERIFY(sheet != pageTexts.end());
    for (const char* caption : {"Cross-section at the change", "Developed view", "oblique view",
                                "Reference survey: the slice", "Current survey (aligned)"})
      QVERIFY2(sheet->contains(QString::fromLatin1(caption)), caption);
    // Decision times read as UTC.
    QVERIFY(text.contains(QStringLiteral("2026-05-06 09:1")));
    QVERIFY(text.contains(QStringLiteral(" UTC")));
  }

  // Plot axes: round steps near the asked number of ticks, and no empty step for data that just
  // crosses a tick (the vertical drift at -0.3 cm beside the horizontal up to 77 cm once gave an
  // axis from -20).
  void plotAxesHaveNoEmptySteps() {
    const sw::ui::AxisRange a = sw::ui::axisRange(-0.3, 77, 5);
    QCOMPARE(a.step, 20.0);
    QCOMPARE(a.hi, 80.0);
    QVERIFY2(a.lo < -0.3 && a.lo > -5, qPrintable(QString::number(a.lo)));
    const sw::ui::AxisRange r = sw::ui::axisRange(0, 1.01, 5);
    QVERIFY2(std::abs(r.step - 0.2) < 1e-12, qPrintable(QString::number(r.step)));
    QCOMPARE(r.lo, 0.0);
    QVERIFY(r.hi >= 1.01 && r.hi <= 1.2 + 1e-9);
    const sw::ui::AxisRange m = sw::ui::axisRange(0, 8.5, 5);
    QCOMPARE(m.step, 2.0);
    QCOMPARE(m.hi, 10.0);
  }

  void aFolderReportSaysEveryChangeIsPending() {
    const sw::ReportData d = sw::makeReportDataFromInspection(inspection());
    QVERIFY(!d.has_decisions);
    QCOMPARE(d.counts.pending, 2);
    QCOMPARE(d.counts.confirmed, 0);
    // The campaigns are found from the paths in changes.json (absolute here).
    QCOMPARE(d.reference.frames, std::size_t{11});
    QCOMPARE(d.reference.manifest_sha256,
             sw::sha256HexOfFile(sim() / "reference" / "campaign.json"));
    const fs::path pdf = *m_dir / "folder.pdf";
    const int pages = sw::ui::ReportPdf(d, {}).write(qpath(pdf));
    QVERIFY(pages >= 3);
    const QString text = pdfText(pdf);
    QVERIFY(text.contains(QStringLiteral("every")));
    QVERIFY(text.contains(QRegularExpression(QStringLiteral("every\\s+change\\s+is\\s+pending"))));
    QCOMPARE(text.count(QRegularExpression(QStringLiteral("\\bpending\\b"))) >= 3, true);
    const std::string json = sw::findingsJson(d);
    QVERIFY(json.find("\"decisions_recorded\": false") != std::string::npos);
  }

  void exportsAreReproducible() {
    const sw::ReportData a = sw::makeReportData(project(), *m_dir / "test.swproj");
    const sw::ReportData b = sw::makeReportData(project(), *m_dir / "test.swproj");
    QCOMPARE(a.fingerprint, b.fingerprint);
    QCOMPARE(sw::findingsJson(a), sw::findingsJson(b));
    QCOMPARE(sw::findingsCsv(a), sw::findingsCsv(b));
    // Saved files are the same bytes too.
    sw::saveFindingsJson(*m_dir / "a.json", a);
    sw::saveFindingsJson(*m_dir / "b.json", b);
    QCOMPARE(sw::test::readFile(*m_dir / "a.json"), sw::test::readFile(*m_dir / "b.json"));

    const nlohmann::json j = nlohmann::json::parse(sw::findingsJson(a));
    QCOMPARE(j["format"].get<std::string>(), std::string("shaftwatch-findings"));
    QCOMPARE(j["version"].get<int>(), 1);
    QCOMPARE(j["fingerprint"].get<std::string>(), a.fingerprint);
    QCOMPARE(j["findings"].size(), std::size_t{2});
    QCOMPARE(j["counts"]["confirmed"].get<int>(), 1);
    const sw::DetectedChange& gain = changeOf(ChangeKind::Gain);
    for (const nlohmann::json& f : j["findings"]) {
      if (f["id"].get<int>() != gain.id) continue;
      QCOMPARE(f["status"].get<std::string>(), std::string("confirmed"));
      QCOMPARE(f["severity"].get<std::string>(), std::string("high"));
      QCOMPARE(f["depth_m"].get<double>(), std::round(gain.depth_m * 1000) / 1000);
      QCOMPARE(f["deadline"].get<std::string>(), std::string("2026-05-20"));
    }

    // CSV: the header row, CRLF, the note with its comma quoted, '.' decimals.
    const std::string csv = sw::findingsCsv(a);
    QVERIFY(csv.rfind("id,depth_m,bearing_deg,kind,status,severity,length_m,width_m,area_m2,", 0) ==
            0);
    QVERIFY(csv.find("\r\n") != std::string::npos);
    // The note holds no comma, quote or line break: it stays unquoted.
    QVERIFY(csv.find(",Bulge of the wall behind the north-west bunton; the lining has cracked "
                     "over about a metre and water runs down the crack. Check again after the "
                     "next blast.,A. Steiger,") != std::string::npos);
    QVERIFY(csv.find(",Scale the loose rock and re-survey,2026-05-20,") != std::string::npos);
    const std::string depth = sw::fixedNumber(gain.depth_m, 3);
    QVERIFY(csv.find("\r\n" + std::to_string(gain.id) + "," + depth + ",") != std::string::npos);
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), 3L);
  }

  void csvQuotesFieldsThatNeedIt() {
    const sw::ReportData d =
        sw::makeReportData(project("Not a change: \"ghost\", cable, tray\nmoved"), {});
    const std::string csv = sw::findingsCsv(d);
    QVERIFY(csv.find(",\"Not a change: \"\"ghost\"\", cable, tray\nmoved\",") != std::string::npos);
    QCOMPARE(sw::fixedNumber(-0.0001, 3), std::string("0.000"));
    QCOMPARE(sw::fixedNumber(2.1385, 2), std::string("2.14"));
  }

  void theFingerprintFollowsTheDecisions() {
    const sw::ReportData a = sw::makeReportData(project(), {});
    const sw::ReportData b = sw::makeReportData(project("Moved cable tray"), {});
    QVERIFY(a.fingerprint != b.fingerprint);
    sw::Project p = project();
    p.review.decisions[0].review.severity = sw::Severity::Critical;
    QVERIFY(sw::makeReportData(p, {}).fingerprint != a.fingerprint);
    p = project();
    p.parameters["voxel_size_m"] = 0.03;
    QVERIFY(sw::makeReportData(p, {}).fingerprint != a.fingerprint);
    // The recipe of docs/report.md: SHA-256 of the canonical text from the parts.
    const sw::Project q = project();
    const std::string text = sw::reportFingerprintText(
        sw::sha256HexOfFile(sim() / "reference" / "campaign.json"),
        sw::sha256HexOfFile(sim() / "current" / "campaign.json"),
        sw::sha256HexOfFile(inspection() / "changes.json"), q.parameters, q.review.decisions);
    QCOMPARE(text, a.fingerprint_text);
    QCOMPARE(sw::sha256Hex(text), a.fingerprint);
    QVERIFY(text.rfind("shaftwatch-report-fingerprint 1\nreference_manifest_sha256 ", 0) == 0);
  }

  void theFiguresShowTheChange() {
    const sw::ReportData d = sw::makeReportData(project(), {});
    const sw::DetectedChange& gain = changeOf(ChangeKind::Gain);
    const std::vector<sw::ChangePatch> patches = sw::sampleChangePatches(d, {gain.id});
    QCOMPARE(patches.size(), std::size_t{1});
    const sw::ChangePatch& p = patches[0];
    // The footprint holds the change's centre; the window is at least kMinViewSide_m.
    QVERIFY(p.bearing_min_deg <= gain.bearing_deg && gain.bearing_deg <= p.bearing_max_deg);
    QVERIFY(p.z_min < gain.box.center.z() && gain.box.center.z() < p.z_max);
    QVERIFY(p.view_z_max - p.view_z_min >= sw::kMinViewSide_m - 1e-9);
    const QLocale c = QLocale::c();
    // Square, and as tall and narrow as the report's right column.
    for (const QImage& img : {sw::ui::renderDevelopedCrop(p, gain, QSize(700, 660), c),
                              sw::ui::renderObliqueView(p, gain, QSize(700, 660), c),
                              sw::ui::renderDevelopedCrop(p, gain, QSize(373, 560), c),
                              sw::ui::renderObliqueView(p, gain, QSize(373, 440), c)}) {
      std::size_t kind = 0, red = 0;
      for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
          const QColor px = img.pixelColor(x, y);
          // Magenta of a gain's outline (170, 0, 170).
          if (std::abs(px.red() - 170) < 20 && px.green() < 30 && std::abs(px.blue() - 170) < 20)
            ++kind;
          // Red of a gain's displacement (RdBu's red end, shaded or not).
          if (px.red() > 120 && px.green() < 90 && px.blue() < 90) ++red;
        }
      QVERIFY2(kind > 100, qPrintable(QString::number(kind)));
      QVERIFY2(red > 300, qPrintable(QString::number(red)));
    }
  }

  // Not a check: renders the demo report for docs/screenshots when asked (see the top).
  void demoReport() {
    const QByteArray out = qgetenv("SHAFTWATCH_REPORT_DEMO_OUT");
    const fs::path demo = fs::path(SHAFTWATCH_SOURCE_DIR) / "out" / "demo";
    if (out.isEmpty() || !fs::exists(demo / "inspection" / "changes.json"))
      QSKIP("set SHAFTWATCH_REPORT_DEMO_OUT to render the demo report");
    const sw::LoadedChanges loaded = sw::loadChanges(demo / "inspection" / "changes.json");
    std::vector<sw::ChangeReview> reviews(loaded.set.changes.size());
    const auto decide = [&](int id, ReviewStatus s, sw::Severity sev, std::string action,
                            std::string deadline, std::string note) {
      for (std::size_t i = 0; i < reviews.size(); ++i)
        if (loaded.set.changes[i].id == id)
          reviews[i] = {s,
                        std::move(note),
                        "A. Steiger",
                        "2026-05-06T10:0" + std::to_string(id) + ":00Z",
                        sev,
                        std::move(action),
                        std::move(deadline)};
    };
    decide(1, ReviewStatus::Rejected, sw::Severity::None, "", "",
           "Wet patch on the lining: the surface reflected poorly in May, no loss of rock.");
    decide(2, ReviewStatus::Confirmed, sw::Severity::Medium, "Inspect the bunton fixing",
           "2026-06-01",
           "New pipe bracket on the east bunton; not recorded in the installation register.");
    decide(3, ReviewStatus::Confirmed, sw::Severity::High, "Scale the wall and re-survey",
           "2026-05-15",
           "Bulge of the wall over about a metre; the lining has cracked and water runs down the "
           "crack. Check again after the next blast.");
    decide(5, ReviewStatus::Rejected, sw::Severity::None, "", "",
           "Cable tray moved during the maintenance shift of 12 April.");
    decide(6, ReviewStatus::Confirmed, sw::Severity::Critical,
           "Close the shaft to people; "
           "secure the wall",
           "2026-05-07", "Spalling of 15 cm below the 18 m station. Loose slabs above it.");
    sw::Project p;
    p.site = {"Simulated mine", "Demo shaft", "cage compartment"};
    p.inspector = "A. Steiger";
    p.reference = {demo / "reference", sw::sha256HexOfFile(demo / "reference" / "campaign.json")};
    p.current = {demo / "current", sw::sha256HexOfFile(demo / "current" / "campaign.json")};
    p.inspection_dir = demo / "inspection";
    p.review = sw::makeReviewDocument(loaded.parameters, loaded.set.changes, reviews);
    const sw::ReportData d = sw::makeReportData(p, demo / "demo.swproj");
    std::vector<int> confirmed;
    for (const sw::ReportFinding& f : d.findings)
      if (f.review.status == ReviewStatus::Confirmed) confirmed.push_back(f.change.id);
    const fs::path dir(out.toStdString());
    fs::create_directories(dir);
    QElapsedTimer t;
    t.start();
    const std::vector<sw::ChangePatch> patches = sw::sampleChangePatches(d, confirmed);
    const qint64 sampled = t.elapsed();
    const int pages = sw::ui::ReportPdf(d, patches).write(qpath(dir / "demo-report.pdf"));
    qInfo("demo report: %d pages, patches %lld ms, PDF %lld ms, fingerprint %s", pages, sampled,
          t.elapsed() - sampled, d.fingerprint.c_str());
    sw::saveFindingsCsv(dir / "demo-findings.csv", d);
    sw::saveFindingsJson(dir / "demo-findings.json", d);
  }

  void cleanupTestCase() { m_dir.reset(); }
};

QTEST_MAIN(TestReport)
#include "test_report.moc"
