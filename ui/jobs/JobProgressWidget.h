#pragma once
// The status-bar view of a JobRunner: what runs ("Fusing the reference: Reading frames"), a
// progress bar, the elapsed time and a Cancel button. When nothing runs it says how the last
// job ended, or "Ready".

#include <QElapsedTimer>
#include <QPointer>
#include <QTimer>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace sw::ui {

class JobRunner;

class JobProgressWidget : public QWidget {
  Q_OBJECT

 public:
  explicit JobProgressWidget(QWidget* parent = nullptr);

  // Follows `runner` (nullptr: none). The runner is not owned.
  void setRunner(JobRunner* runner);

  // For tests and screenshots.
  QString statusText() const;
  int progressPermille() const;  // 0 .. 1000, -1 while the bar is hidden
  bool isCancelEnabled() const;
  QString elapsedText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  enum class State { Ready, Running, Finished, Cancelled, Failed };

  void onStarted(const QString& title);
  void onProgress(const QString& stage, double fraction);
  void onEnded(State state, const QString& title, double seconds);
  void updateElapsed();
  void retranslate();
  void refresh();

  QPointer<JobRunner> m_runner;
  QLabel* m_text = nullptr;
  QProgressBar* m_bar = nullptr;
  QLabel* m_elapsed = nullptr;
  QPushButton* m_cancel = nullptr;
  QTimer m_tick;  // updates the elapsed time once a second
  QElapsedTimer m_clock;

  State m_state = State::Ready;
  QString m_title, m_stage;
  double m_fraction = 0;
  double m_last_seconds = 0;
  bool m_cancel_requested = false;
};

}  // namespace sw::ui
