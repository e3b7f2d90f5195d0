#pragma once
// Loads a changes.json into a ChangeListModel together with the decisions of the review.json
// beside it (core/change/ReviewFile.h), and saves the decisions back as they are made.
//
// With a project open (.swproj), the decisions belong to the project instead: openWithReview()
// takes them from the project's ReviewDocument, review.json is neither read nor written, and
// the main window puts document() back into the project when it saves.
//
// Nothing the inspector decided is lost silently: decisions that match no change stay in
// review.json (as "orphaned") and are reported; a review.json that cannot be read, or that was
// made with other detection parameters, is copied aside before the first save replaces it.
// The files are small (a few hundred changes load in milliseconds), so this runs on the GUI
// thread.

#include <QObject>
#include <QString>
#include <vector>

#include "core/change/ReviewFile.h"

namespace sw::ui {

class ChangeListModel;

// What open() found, for the inspector.
struct ReviewLoadReport {
  int restored = 0;         // decisions carried over to a change
  int orphaned = 0;         // decisions that found no change (kept in review.json)
  int set_aside = 0;        // decisions not applied: other parameters (kept in `kept_as`)
  bool unreadable = false;  // review.json could not be read (kept in `kept_as`)
  QString kept_as;          // where the old review.json is copied before the first save
  QString message;          // translated; empty when there is nothing to tell
  bool isWarning() const { return orphaned > 0 || set_aside > 0 || unreadable; }
};

class ReviewStore : public QObject {
  Q_OBJECT

 public:
  // `model` is not owned and must outlive the store.
  explicit ReviewStore(ChangeListModel* model, QObject* parent = nullptr);

  // Loads `changes_json` into the model with the decisions of review.json beside it carried
  // over (carryOverReviews). On failure returns false with a message naming the file and the
  // problem in *error, and leaves the model and the store as they were.
  bool open(const QString& changes_json, QString* error = nullptr);
  // The same with the decisions of `previous` (a project's) carried over instead of review.json;
  // the store then belongs to the project: reviewPath() is empty and save() writes nothing.
  bool openWithReview(const QString& changes_json, const ReviewDocument& previous,
                      QString* error = nullptr);
  // Empties the model and forgets the files (a project without an inspection yet).
  void close();
  // From now on the decisions belong to a project (one was made of what is open): review.json
  // stays as it is, and the undo history of the list is kept.
  void detachFromFile();
  bool isOpen() const { return !m_changes_path.isEmpty(); }
  // Whether the decisions come from (and go to) a project rather than review.json.
  bool belongsToProject() const { return isOpen() && m_review_path.isEmpty(); }
  // The decisions as they are now, with the orphans kept, for a project or review.json.
  ReviewDocument document() const;
  QString changesPath() const { return m_changes_path; }
  QString reviewPath() const { return m_review_path; }
  const ReviewLoadReport& loadReport() const { return m_report; }
  const std::vector<ReviewRecord>& orphaned() const { return m_orphaned; }
  // The changes of the volumes that the check against the campaigns' points dismissed (not in
  // the model: they take no decision).
  const std::vector<DetectedChange>& dismissed() const { return m_dismissed; }

  // Writes review.json now (atomically). On failure returns false with the message in *error
  // and emits saveFailed. For a project's store it does nothing and returns true.
  bool save(QString* error = nullptr);
  // On (the default): every change of a decision in the model is saved at once.
  void setAutoSave(bool on) { m_autosave = on; }
  bool autoSave() const { return m_autosave; }

 signals:
  void saved(const QString& review_path);
  void saveFailed(const QString& message);

 private:
  void onReviewChanged();
  // open() and openWithReview(): `previous` is null when there is nothing to carry over;
  // `source` names where it came from in the messages ("review.json", "the project").
  bool load(const QString& changes_json, const QString& review_path, const ReviewDocument* previous,
            const QString& previous_error, const QString& source, QString* error);

  ChangeListModel* m_model;
  QString m_changes_path;
  QString m_review_path;
  nlohmann::json m_parameters;
  std::vector<ReviewRecord> m_orphaned;
  std::vector<DetectedChange> m_dismissed;
  ReviewLoadReport m_report;
  bool m_autosave = true;
};

}  // namespace sw::ui
