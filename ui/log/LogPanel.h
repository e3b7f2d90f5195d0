#pragma once
// The log panel: what core and the jobs report (sw::log), newest at the bottom, with time
// stamps; warnings orange, errors red. A level filter hides the chatter, and the text can be
// copied for a support request.
//
// The panel installs a log sink for its lifetime (ScopedLogSink) and puts the previous one back
// when it is destroyed. The sink may be called from any thread: messages are queued and shown
// on the GUI thread in batches, at most maxLines() of them are kept.

#include <QDateTime>
#include <QWidget>
#include <deque>
#include <memory>

#include "core/util/Log.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace sw::ui {

class ScopedLogSink;

struct LogEntry {
  QDateTime time;
  LogLevel level = LogLevel::Info;
  QString text;
};

class LogPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kDefaultMaxLines = 10000;

  explicit LogPanel(QWidget* parent = nullptr);
  ~LogPanel() override;

  // Adds a message on the GUI thread (the sink does this for sw::log from any thread).
  void append(LogLevel level, const QString& text, const QDateTime& time = QDateTime());

  // Lines below this level are kept but not shown (default Info: debug is hidden).
  void setMinimumLevel(LogLevel level);
  LogLevel minimumLevel() const { return m_min_level; }
  // The oldest lines go beyond this many.
  void setMaxLines(int lines);
  int maxLines() const { return m_max_lines; }

  int lineCount() const { return static_cast<int>(m_entries.size()); }  // kept
  int visibleLineCount() const;                                         // shown by the filter
  QString visibleText() const;
  const std::deque<LogEntry>& entries() const { return m_entries; }

  void clear();
  // The selection, or everything shown when nothing is selected.
  void copyToClipboard() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Inbox;

  void drainInbox();
  void rebuild();
  void showEntry(const LogEntry& entry);
  void removeFirstShown();
  void trim();
  void retranslate();
  QString format(const LogEntry& entry) const;

  std::shared_ptr<Inbox> m_inbox;
  std::unique_ptr<ScopedLogSink> m_sink;
  std::deque<LogEntry> m_entries;
  LogLevel m_min_level = LogLevel::Info;
  int m_max_lines = kDefaultMaxLines;

  QLabel* m_filter_label = nullptr;
  QComboBox* m_filter = nullptr;
  QPushButton* m_copy = nullptr;
  QPushButton* m_clear = nullptr;
  QPlainTextEdit* m_text = nullptr;
};

}  // namespace sw::ui
