// Before any Qt header: ChangesFile.h reaches TBB, whose profiling.h declares a function `emit`,
// which Qt's `emit` macro would break.
// clang-format off
#include "core/change/ChangesFile.h"
#include "ui/changes/ReviewStore.h"
// clang-format on

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <filesystem>

#include "core/util/Error.h"
#include "ui/changes/ChangeListModel.h"
#include "ui/settings/NumberFormat.h"

namespace sw::ui {
namespace {

QString fromUtf8(const std::string& s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

std::filesystem::path toPath(const QString& s) {
  return std::filesystem::path(s.toStdString());
}

// DIR/review.<why>-<UTC time>.json beside `review`, a name that does not exist yet.
QString asideName(const QString& review, const QString& why) {
  const QFileInfo info(review);
  const QString stamp =
      QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd'T'HHmmss'Z'"));
  QString path;
  for (int n = 1;; ++n) {
    path = info.dir().filePath(
        QStringLiteral("review.%1-%2%3.json")
            .arg(why, stamp, n == 1 ? QString() : QStringLiteral("-%1").arg(n)));
    if (!QFileInfo::exists(path)) return path;
  }
}

QString listOrphans(const std::vector<ReviewRecord>& orphans) {
  constexpr std::size_t kListed = 5;
  QStringList items;
  for (std::size_t i = 0; i < orphans.size() && i < kListed; ++i) {
    const ReviewRecord& r = orphans[i];
    items << ReviewStore::tr("change %1 (%2 at %3 m, %4)")
                 .arg(r.change_id)
                 .arg(ChangeListModel::kindWord(r.kind))
                 .arg(localNumber(r.depth_m, 2))
                 .arg(ChangeListModel::statusWord(r.review.status));
  }
  if (orphans.size() > kListed)
    items << ReviewStore::tr("%n more", nullptr, static_cast<int>(orphans.size() - kListed));
  return items.join(QStringLiteral("; "));
}

QString listDifferences(const std::vector<ParameterDifference>& diffs) {
  constexpr std::size_t kListed = 3;
  QStringList items;
  for (std::size_t i = 0; i < diffs.size() && i < kListed; ++i) {
    const ParameterDifference& d = diffs[i];
    const QString absent = ReviewStore::tr("not set");
    items << ReviewStore::tr("%1 was %2, now %3")
                 .arg(fromUtf8(d.key), d.before.empty() ? absent : fromUtf8(d.before),
                      d.now.empty() ? absent : fromUtf8(d.now));
  }
  if (diffs.size() > kListed)
    items << ReviewStore::tr("%n more", nullptr, static_cast<int>(diffs.size() - kListed));
  return items.join(QStringLiteral("; "));
}

}  // namespace

ReviewStore::ReviewStore(ChangeListModel* model, QObject* parent)
    : QObject(parent), m_model(model) {
  connect(m_model, &ChangeListModel::reviewChanged, this, &ReviewStore::onReviewChanged);
}

bool ReviewStore::open(const QString& changes_json, QString* error) {
  const QString review_path = QString::fromStdString(reviewPathFor(toPath(changes_json)).string());
  if (!QFileInfo::exists(review_path))
    return load(changes_json, review_path, nullptr, {}, QStringLiteral("review.json"), error);
  try {
    const ReviewDocument previous = loadReview(toPath(review_path));
    return load(changes_json, review_path, &previous, {}, QStringLiteral("review.json"), error);
  } catch (const std::exception& e) {
    return load(changes_json, review_path, nullptr, QString::fromUtf8(e.what()),
                QStringLiteral("review.json"), error);
  }
}

bool ReviewStore::openWithReview(const QString& changes_json, const ReviewDocument& previous,
                                 QString* error) {
  return load(changes_json, QString(), &previous, {}, tr("the project"), error);
}

bool ReviewStore::load(const QString& changes_json, const QString& review_path,
                       const ReviewDocument* previous, const QString& previous_error,
                       const QString& source, QString* error) {
  LoadedChanges changes;
  try {
    changes = loadChanges(toPath(changes_json));
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromUtf8(e.what());
    return false;
  }
  // Set aside only where there is a file to keep: a project keeps its own history in its saves.
  const bool has_file = !review_path.isEmpty();

  ReviewLoadReport report;
  std::vector<ChangeReview> reviews(changes.set.changes.size());
  std::vector<ReviewRecord> orphaned;
  if (previous != nullptr) {
    CarryOverResult carried = carryOverReviews(*previous, changes.parameters, changes.set.changes);
    reviews = std::move(carried.reviews);
    report.restored = static_cast<int>(carried.carried.size());
    if (carried.parameters_match) {
      orphaned = std::move(carried.orphaned);
      report.orphaned = static_cast<int>(orphaned.size());
    } else if (!carried.orphaned.empty()) {
      report.set_aside = static_cast<int>(carried.orphaned.size());
      if (has_file) {
        report.kept_as = asideName(review_path, QStringLiteral("other-parameters"));
        report.message =
            tr("%n decision(s) in review.json were made on a detection with other parameters "
               "(%1), so none is shown. The file is kept as %2 when you make the first "
               "decision.",
               nullptr, report.set_aside)
                .arg(listDifferences(carried.differences), QFileInfo(report.kept_as).fileName());
      } else {
        // Kept as orphans, so that saving the project does not drop them.
        orphaned = std::move(carried.orphaned);
        report.message =
            tr("%n decision(s) in %2 were made on a detection with other parameters (%1), so "
               "none is shown. They stay in %2.",
               nullptr, report.set_aside)
                .arg(listDifferences(carried.differences), source);
      }
    }
  } else if (!previous_error.isEmpty()) {
    report.unreadable = true;
    report.kept_as = asideName(review_path, QStringLiteral("unreadable"));
    report.message = tr("The earlier decisions cannot be read: %1. The file is kept as %2 when "
                        "you make the first decision.")
                         .arg(previous_error, QFileInfo(report.kept_as).fileName());
  }
  if (report.orphaned > 0)
    report.message = tr("%n earlier decision(s) match no change of this detection: %1. They stay "
                        "in %2.",
                        nullptr, report.orphaned)
                         .arg(listOrphans(orphaned), source);
  else if (report.message.isEmpty() && report.restored > 0)
    report.message = tr("%n decision(s) restored from %1.", nullptr, report.restored).arg(source);

  m_changes_path = changes_json;
  m_review_path = review_path;
  m_parameters = std::move(changes.parameters);
  m_orphaned = std::move(orphaned);
  m_dismissed = std::move(changes.set.dismissed);
  m_report = report;
  m_model->setChanges(std::move(changes.set.changes), std::move(reviews));
  return true;
}

void ReviewStore::close() {
  m_changes_path.clear();
  m_review_path.clear();
  m_parameters = nlohmann::json::object();
  m_orphaned.clear();
  m_dismissed.clear();
  m_report = {};
  m_model->setChanges({}, {});
}

void ReviewStore::detachFromFile() {
  m_review_path.clear();
  m_report.kept_as.clear();
}

ReviewDocument ReviewStore::document() const {
  return makeReviewDocument(m_parameters, m_model->changes(), m_model->reviews(), m_orphaned);
}

bool ReviewStore::save(QString* error) {
  const auto fail = [&](const QString& message) {
    if (error != nullptr) *error = message;
    Q_EMIT saveFailed(message);
    return false;
  };
  if (!isOpen()) return fail(tr("No changes are open, so there are no decisions to save."));
  if (belongsToProject()) return true;  // the main window saves the project
  // The old file first goes aside, so that decisions made elsewhere are never overwritten.
  if (!m_report.kept_as.isEmpty() && QFileInfo::exists(m_review_path)) {
    if (!QFile::copy(m_review_path, m_report.kept_as))
      return fail(tr("Cannot keep the earlier decisions: %1 cannot be copied to %2.")
                      .arg(m_review_path, m_report.kept_as));
    m_report.kept_as.clear();
  }
  try {
    saveReview(toPath(m_review_path), document());
  } catch (const std::exception& e) {
    return fail(
        tr("Cannot save the decisions to %1: %2").arg(m_review_path, QString::fromUtf8(e.what())));
  }
  Q_EMIT saved(m_review_path);
  return true;
}

void ReviewStore::onReviewChanged() {
  if (m_autosave && isOpen()) save();
}

}  // namespace sw::ui
