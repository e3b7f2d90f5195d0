#include "ui/log/LogPanel.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QEvent>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextCursor>
#include <QVBoxLayout>
#include <mutex>
#include <vector>

#include "ui/log/ScopedLogSink.h"

namespace sw::ui {

// Messages from the sink wait here for the GUI thread. One queued call drains a whole batch, so
// a burst from a parallel loop costs one event, not one per line.
struct LogPanel::Inbox {
  std::mutex mutex;
  std::vector<LogEntry> pending;
  bool scheduled = false;
  std::size_t cap = kDefaultMaxLines;
};

namespace {

// Readable on the light and the dark Fusion palette alike.
QColor levelColour(LogLevel level, const QPalette& palette) {
  switch (level) {
    case LogLevel::Debug:
      return palette.color(QPalette::PlaceholderText);
    case LogLevel::Info:
      return palette.color(QPalette::Text);
    case LogLevel::Warning:
      return QColor(0xb3, 0x59, 0x00);
    case LogLevel::Error:
      return QColor(0xc0, 0x10, 0x20);
  }
  return palette.color(QPalette::Text);
}

}  // namespace

LogPanel::LogPanel(QWidget* parent) : QWidget(parent), m_inbox(std::make_shared<Inbox>()) {
  m_filter_label = new QLabel(this);
  m_filter = new QComboBox(this);
  m_filter->setObjectName(QStringLiteral("logLevel"));
  for (LogLevel level : {LogLevel::Debug, LogLevel::Info, LogLevel::Warning, LogLevel::Error})
    m_filter->addItem(QString(), static_cast<int>(level));
  m_filter->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  m_filter_label->setBuddy(m_filter);
  m_copy = new QPushButton(this);
  m_copy->setObjectName(QStringLiteral("logCopy"));
  m_clear = new QPushButton(this);
  m_clear->setObjectName(QStringLiteral("logClear"));
  m_text = new QPlainTextEdit(this);
  m_text->setObjectName(QStringLiteral("logText"));
  m_text->setReadOnly(true);
  m_text->setUndoRedoEnabled(false);
  m_text->setLineWrapMode(QPlainTextEdit::NoWrap);
  m_text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  m_text->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);

  auto* bar = new QHBoxLayout;
  bar->addWidget(m_filter_label);
  bar->addWidget(m_filter);
  bar->addStretch(1);
  bar->addWidget(m_copy);
  bar->addWidget(m_clear);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addLayout(bar);
  layout->addWidget(m_text, 1);

  m_filter->setCurrentIndex(m_filter->findData(static_cast<int>(m_min_level)));
  connect(m_filter, &QComboBox::currentIndexChanged, this, [this](int index) {
    setMinimumLevel(static_cast<LogLevel>(m_filter->itemData(index).toInt()));
  });
  connect(m_copy, &QPushButton::clicked, this, &LogPanel::copyToClipboard);
  connect(m_clear, &QPushButton::clicked, this, &LogPanel::clear);
  retranslate();

  // The sink runs on whatever thread logs, under core's log mutex. It only touches the inbox
  // and posts an event: `this` is alive while the sink is installed (~LogPanel removes it first,
  // and no call is in progress once setLogSink has returned).
  m_sink = std::make_unique<ScopedLogSink>([inbox = m_inbox, panel = this](
                                               LogLevel level, std::string_view message) {
    LogEntry entry{QDateTime::currentDateTime(), level,
                   QString::fromUtf8(message.data(), static_cast<qsizetype>(message.size()))};
    bool post = false;
    {
      const std::lock_guard lock(inbox->mutex);
      inbox->pending.push_back(std::move(entry));
      if (inbox->pending.size() > inbox->cap)
        inbox->pending.erase(inbox->pending.begin(),
                             inbox->pending.begin() +
                                 static_cast<std::ptrdiff_t>(inbox->pending.size() - inbox->cap));
      post = !inbox->scheduled;
      inbox->scheduled = true;
    }
    if (post)
      QMetaObject::invokeMethod(
          panel, [panel] { panel->drainInbox(); }, Qt::QueuedConnection);
  });
}

LogPanel::~LogPanel() {
  m_sink.reset();  // the previous sink is back before any member goes
}

void LogPanel::drainInbox() {
  std::vector<LogEntry> batch;
  {
    const std::lock_guard lock(m_inbox->mutex);
    batch.swap(m_inbox->pending);
    m_inbox->scheduled = false;
  }
  QScrollBar* scroll = m_text->verticalScrollBar();
  const bool at_bottom = scroll->value() >= scroll->maximum() - 2;
  for (LogEntry& e : batch) {
    m_entries.push_back(std::move(e));
    showEntry(m_entries.back());
  }
  trim();
  if (at_bottom) scroll->setValue(scroll->maximum());
}

void LogPanel::append(LogLevel level, const QString& text, const QDateTime& time) {
  m_entries.push_back({time.isValid() ? time : QDateTime::currentDateTime(), level, text});
  showEntry(m_entries.back());
  trim();
  m_text->verticalScrollBar()->setValue(m_text->verticalScrollBar()->maximum());
}

QString LogPanel::format(const LogEntry& e) const {
  QString prefix;
  switch (e.level) {
    case LogLevel::Debug:
      prefix = tr("Debug: ");
      break;
    case LogLevel::Info:
      break;
    case LogLevel::Warning:
      prefix = tr("Warning: ");
      break;
    case LogLevel::Error:
      prefix = tr("Error: ");
      break;
  }
  QString text = e.text;
  // A line break inside the entry, not a new block: one entry is one block.
  text.replace(QLatin1Char('\n'), QChar(QChar::LineSeparator));
  return e.time.toString(QStringLiteral("HH:mm:ss")) + QStringLiteral("  ") + prefix + text;
}

void LogPanel::showEntry(const LogEntry& e) {
  if (e.level < m_min_level) return;
  QTextCharFormat format;
  format.setForeground(levelColour(e.level, palette()));
  QTextCursor cursor(m_text->document());
  cursor.movePosition(QTextCursor::End);
  if (!m_text->document()->isEmpty()) cursor.insertBlock();
  cursor.insertText(this->format(e), format);
}

void LogPanel::removeFirstShown() {
  QTextDocument* doc = m_text->document();
  QTextCursor cursor(doc);
  cursor.movePosition(QTextCursor::Start);
  if (doc->blockCount() > 1) {
    cursor.movePosition(QTextCursor::NextBlock, QTextCursor::KeepAnchor);
  } else {
    cursor.movePosition(QTextCursor::End, QTextCursor::KeepAnchor);
  }
  cursor.removeSelectedText();
}

void LogPanel::trim() {
  while (static_cast<int>(m_entries.size()) > m_max_lines) {
    // The oldest entry is the first block when the filter shows it.
    if (m_entries.front().level >= m_min_level) removeFirstShown();
    m_entries.pop_front();
  }
}

void LogPanel::rebuild() {
  m_text->clear();
  QTextCursor cursor(m_text->document());
  cursor.beginEditBlock();
  for (const LogEntry& e : m_entries)
    showEntry(e);
  cursor.endEditBlock();
  m_text->verticalScrollBar()->setValue(m_text->verticalScrollBar()->maximum());
}

void LogPanel::setMinimumLevel(LogLevel level) {
  if (level == m_min_level) return;
  m_min_level = level;
  const int index = m_filter->findData(static_cast<int>(level));
  if (index != m_filter->currentIndex()) m_filter->setCurrentIndex(index);
  rebuild();
}

void LogPanel::setMaxLines(int lines) {
  m_max_lines = std::max(1, lines);
  {
    const std::lock_guard lock(m_inbox->mutex);
    m_inbox->cap = static_cast<std::size_t>(m_max_lines);
  }
  trim();
}

int LogPanel::visibleLineCount() const {
  return m_text->document()->isEmpty() ? 0 : m_text->document()->blockCount();
}

QString LogPanel::visibleText() const {
  QString text = m_text->toPlainText();
  text.replace(QChar(QChar::LineSeparator), QLatin1Char('\n'));
  return text;
}

void LogPanel::clear() {
  m_entries.clear();
  m_text->clear();
}

void LogPanel::copyToClipboard() const {
  QString text = m_text->textCursor().selectedText();
  if (text.isEmpty()) {
    text = visibleText();
  } else {
    text.replace(QChar(QChar::ParagraphSeparator), QLatin1Char('\n'));
    text.replace(QChar(QChar::LineSeparator), QLatin1Char('\n'));
  }
  QApplication::clipboard()->setText(text);
}

void LogPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  // The level colours follow the palette.
  if (event->type() == QEvent::PaletteChange) rebuild();
  QWidget::changeEvent(event);
}

void LogPanel::retranslate() {
  m_filter_label->setText(tr("&Show:"));
  m_filter->setItemText(0, tr("Everything (debug)"));
  m_filter->setItemText(1, tr("Information"));
  m_filter->setItemText(2, tr("Warnings and errors"));
  m_filter->setItemText(3, tr("Errors only"));
  m_filter->setToolTip(tr("The least important messages to show. Hidden messages are kept."));
  m_copy->setText(tr("Copy"));
  m_copy->setToolTip(tr("Copy the selected lines, or all shown lines, to the clipboard"));
  m_clear->setText(tr("Clear"));
  m_clear->setToolTip(tr("Remove all messages from the panel"));
  rebuild();  // the level words are translated too
}

}  // namespace sw::ui
