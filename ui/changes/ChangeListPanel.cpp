#include "ui/changes/ChangeListPanel.h"

#include <QAction>
#include <QCalendarWidget>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFrame>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QResizeEvent>
#include <QSignalBlocker>
#include <QStyle>
#include <QTableView>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/changes/ChangeFilterModel.h"
#include "ui/changes/ChangeListModel.h"
#include "ui/changes/DismissedPanel.h"
#include "ui/changes/ReviewCommand.h"
#include "ui/changes/ReviewStore.h"
#include "ui/changes/TableSelection.h"
#include "ui/settings/NumberFormat.h"

namespace sw::ui {
namespace {

QString fromUtf8(const std::string& s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// The note as one line for the note field.
QString flattened(const std::string& note) {
  QString s = fromUtf8(note);
  s.replace(QLatin1Char('\n'), QLatin1Char(' '));
  return s;
}

constexpr int kSeverityCount = 5;         // Severity::None .. Severity::Critical
constexpr int kDefaultDeadlineDays = 14;  // a deadline switched on starts two weeks ahead
const QString kIsoDate = QStringLiteral("yyyy-MM-dd");

QString nowUtc() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
}

}  // namespace

ChangeListPanel::ChangeListPanel(QWidget* parent) : QWidget(parent) {
  m_model = new ChangeListModel(this);
  m_filter = new ChangeFilterModel(this);
  m_filter->setSourceModel(m_model);
  m_store = new ReviewStore(m_model, this);
  m_undo = new QUndoStack(this);
  m_inspector = qEnvironmentVariable("USER", qEnvironmentVariable("LOGNAME"));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(6);

  auto* bar = new QWidget(this);
  buildFilterBar(bar);
  layout->addWidget(bar);

  m_banner = new QFrame(this);
  m_banner->setObjectName(QStringLiteral("reviewBanner"));
  auto* banner_layout = new QHBoxLayout(m_banner);
  banner_layout->setContentsMargins(8, 4, 4, 4);
  m_banner_text = new QLabel(m_banner);
  m_banner_text->setWordWrap(true);
  m_banner_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_banner_close = new QToolButton(m_banner);
  m_banner_close->setAutoRaise(true);
  m_banner_close->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
  connect(m_banner_close, &QToolButton::clicked, m_banner, &QWidget::hide);
  banner_layout->addWidget(m_banner_text, 1);
  banner_layout->addWidget(m_banner_close, 0, Qt::AlignTop);
  m_banner->hide();
  layout->addWidget(m_banner);

  m_table = new QTableView(this);
  m_table->setModel(m_filter);
  m_table->setSortingEnabled(true);
  m_table->sortByColumn(ChangeListModel::IdColumn, Qt::AscendingOrder);
  // The points' figure is in the displacement's tooltip; the dismissed list shows it as a column.
  m_table->setColumnHidden(ChangeListModel::PointsColumn, true);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setAlternatingRowColors(true);
  m_table->setWordWrap(false);
  m_table->setTextElideMode(Qt::ElideRight);
  m_table->verticalHeader()->hide();
  m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 8);
  m_table->horizontalHeader()->setHighlightSections(false);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_count = new QLabel(this);
  m_count->setObjectName(QStringLiteral("countLabel"));
  // The table with its count, and the decision box below it or, in a wide panel (docked along
  // the bottom of the window), beside it, so that the table keeps its height.
  auto* list = new QVBoxLayout;
  list->setSpacing(6);
  list->addWidget(m_table, 1);
  list->addWidget(m_count);
  m_dismissed = new DismissedPanel(this);
  list->addWidget(m_dismissed);
  // The decision box says why a dismissed change shown takes none.
  connect(m_dismissed, &DismissedPanel::dismissedSelected, this, [this] { refreshDecisionBox(); });
  m_body = new QBoxLayout(QBoxLayout::TopToBottom);
  m_body->setSpacing(8);
  m_body->addLayout(list, 1);
  layout->addLayout(m_body, 1);
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { onCurrentRowChanged(current); });

  buildDecisionBox();
  m_body->addWidget(m_decision);

  // The shortcuts live on the table and the decision box only: a letter typed into a filter or
  // the note field is text, never a decision (QLineEdit claims printable keys as it is typed).
  m_confirm = new QAction(this);
  m_confirm->setShortcut(QKeySequence(Qt::Key_C));
  m_confirm->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  m_confirm->setIcon(ChangeListModel::statusIcon(ReviewStatus::Confirmed));
  connect(m_confirm, &QAction::triggered, this, &ChangeListPanel::confirmSelected);
  m_reject = new QAction(this);
  m_reject->setShortcut(QKeySequence(Qt::Key_R));
  m_reject->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  m_reject->setIcon(ChangeListModel::statusIcon(ReviewStatus::Rejected));
  connect(m_reject, &QAction::triggered, this, &ChangeListPanel::rejectSelected);
  for (QWidget* w : {static_cast<QWidget*>(m_table), static_cast<QWidget*>(m_decision)}) {
    w->addAction(m_confirm);
    w->addAction(m_reject);
  }
  m_confirm_button->setDefaultAction(m_confirm);
  m_reject_button->setDefaultAction(m_reject);

  connect(m_model, &ChangeListModel::reviewChanged, this, [this](int id) {
    if (id == m_editing_id) refreshDecisionBox();
    updateCount();
    Q_EMIT reviewChanged(id);
  });
  connect(m_store, &ReviewStore::saveFailed, this,
          [this](const QString& message) { showBanner(message, true); });
  for (const auto signal : {&QAbstractItemModel::rowsInserted, &QAbstractItemModel::rowsRemoved})
    connect(m_filter, signal, this, [this] { updateCount(); });
  connect(m_filter, &QAbstractItemModel::modelReset, this, [this] {
    updateCount();
    fitColumns();  // to the new rows' texts, however they were loaded
  });

  retranslate();
  refreshDecisionBox();
  fitColumns();
}

void ChangeListPanel::buildFilterBar(QWidget* bar) {
  // No separate labels: the combo items and the spin box prefix say what they filter. Two rows
  // (kind, status, severity; score and the note search) in a panel docked narrow (about 480 px),
  // one in a wide one (arrange()).
  auto* rows = new QVBoxLayout(bar);
  rows->setContentsMargins(0, 0, 0, 0);
  rows->setSpacing(4);
  m_filter_row1 = new QHBoxLayout;
  m_filter_row2 = new QHBoxLayout;
  for (QHBoxLayout* row : {m_filter_row1, m_filter_row2}) {
    row->setSpacing(6);
    rows->addLayout(row);
  }
  m_kind_combo = new QComboBox(bar);
  m_status_combo = new QComboBox(bar);
  m_severity_filter = new QComboBox(bar);
  m_score_spin = new QDoubleSpinBox(bar);
  m_score_spin->setRange(0, 1);
  m_score_spin->setSingleStep(0.05);
  m_score_spin->setDecimals(2);
  m_note_filter = new QLineEdit(bar);
  m_note_filter->setClearButtonEnabled(true);
  m_note_filter->setMinimumWidth(110);
  m_kind_combo->setObjectName(QStringLiteral("kindFilter"));
  m_status_combo->setObjectName(QStringLiteral("statusFilter"));
  m_severity_filter->setObjectName(QStringLiteral("severityFilter"));
  m_score_spin->setObjectName(QStringLiteral("scoreFilter"));
  m_note_filter->setObjectName(QStringLiteral("noteFilter"));
  // Items are filled (and refilled in another language) by retranslate(); the index is the
  // filter: 0 all, then the enum values in order.
  for (int i = 0; i < 3; ++i)
    m_kind_combo->addItem(QString());
  for (int i = 0; i < 4; ++i)
    m_status_combo->addItem(QString());
  m_severity_filter->addItem(QString());
  for (int i = 0; i < kSeverityCount; ++i)
    m_severity_filter->addItem(ChangeListModel::severityIcon(static_cast<Severity>(i)), QString());
  m_kind_combo->setItemIcon(1, ChangeListModel::kindIcon(ChangeKind::Gain));
  m_kind_combo->setItemIcon(2, ChangeListModel::kindIcon(ChangeKind::Loss));
  m_status_combo->setItemIcon(1, ChangeListModel::statusIcon(ReviewStatus::Pending));
  m_status_combo->setItemIcon(2, ChangeListModel::statusIcon(ReviewStatus::Confirmed));
  m_status_combo->setItemIcon(3, ChangeListModel::statusIcon(ReviewStatus::Rejected));
  for (QComboBox* c : {m_kind_combo, m_status_combo, m_severity_filter})
    c->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  m_filter_row1->addWidget(m_kind_combo, 1);
  m_filter_row1->addWidget(m_status_combo, 1);
  m_filter_row1->addWidget(m_severity_filter, 1);
  placeFilters(false);
  const auto apply = [this] { applyFilters(); };
  connect(m_kind_combo, &QComboBox::currentIndexChanged, this, apply);
  connect(m_status_combo, &QComboBox::currentIndexChanged, this, apply);
  connect(m_severity_filter, &QComboBox::currentIndexChanged, this, apply);
  connect(m_score_spin, &QDoubleSpinBox::valueChanged, this, apply);
  connect(m_note_filter, &QLineEdit::textChanged, this, apply);
}

void ChangeListPanel::placeFilters(bool one_row) {
  // The combos stretch alike in their row; the note search takes what the second row leaves.
  QHBoxLayout* second = one_row ? m_filter_row1 : m_filter_row2;
  m_filter_row1->removeWidget(m_score_spin);
  m_filter_row1->removeWidget(m_note_filter);
  m_filter_row2->removeWidget(m_score_spin);
  m_filter_row2->removeWidget(m_note_filter);
  for (QComboBox* c : {m_kind_combo, m_status_combo, m_severity_filter})
    m_filter_row1->setStretchFactor(c, one_row ? 0 : 1);
  second->addWidget(m_score_spin, one_row ? 0 : 1);
  second->addWidget(m_note_filter, 2);
}

void ChangeListPanel::arrange() {
  // Thresholds on the panel's width (logical pixels): one row of filters needs about 700, the
  // decision box beside the table leaves the table enough room from about 1000.
  const bool one_row = width() >= 760;
  const bool beside = width() >= 1000;
  if (one_row != m_filters_in_one_row) {
    m_filters_in_one_row = one_row;
    placeFilters(one_row);
  }
  if (beside != m_decision_beside) {
    m_decision_beside = beside;
    m_body->setDirection(beside ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
    if (beside) {
      m_decision->setFixedWidth(440);
    } else {
      m_decision->setMinimumWidth(0);
      m_decision->setMaximumWidth(QWIDGETSIZE_MAX);
    }
  }
}

void ChangeListPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrange();
}

void ChangeListPanel::buildDecisionBox() {
  m_decision = new QGroupBox(this);
  auto* grid = new QGridLayout(m_decision);
  grid->setContentsMargins(8, 6, 8, 8);
  grid->setHorizontalSpacing(8);
  grid->setVerticalSpacing(6);
  m_title = new QLabel(m_decision);
  QFont bold = m_title->font();
  bold.setBold(true);
  m_title->setFont(bold);
  m_confirm_button = new QToolButton(m_decision);
  m_reject_button = new QToolButton(m_decision);
  for (QToolButton* b : {m_confirm_button, m_reject_button})
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_who = new QLabel(m_decision);
  m_who->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_who->setWordWrap(true);  // wraps rather than widening a narrow dock
  m_title->setWordWrap(true);
  m_note_label = new QLabel(m_decision);
  m_note_edit = new QLineEdit(m_decision);
  m_note_edit->setObjectName(QStringLiteral("noteEdit"));
  m_who->setObjectName(QStringLiteral("decidedBy"));
  m_note_edit->setClearButtonEnabled(true);
  m_note_label->setBuddy(m_note_edit);
  // Committed when the inspector presses Enter or leaves the field: one undo step per edit.
  connect(m_note_edit, &QLineEdit::editingFinished, this, &ChangeListPanel::commitNote);

  m_severity_label = new QLabel(m_decision);
  m_severity_combo = new QComboBox(m_decision);
  m_severity_combo->setObjectName(QStringLiteral("severityEdit"));
  for (int i = 0; i < kSeverityCount; ++i)
    m_severity_combo->addItem(ChangeListModel::severityIcon(static_cast<Severity>(i)), QString());
  m_severity_combo->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  m_severity_label->setBuddy(m_severity_combo);
  // activated: the inspector's choice only, not the box following the selection.
  connect(m_severity_combo, &QComboBox::activated, this, &ChangeListPanel::commitSeverity);

  m_deadline_check = new QCheckBox(m_decision);
  m_deadline_check->setObjectName(QStringLiteral("deadlineCheck"));
  m_deadline_edit = new QDateEdit(m_decision);
  m_deadline_edit->setObjectName(QStringLiteral("deadlineEdit"));
  m_deadline_edit->setDisplayFormat(kIsoDate);
  m_deadline_edit->setCalendarPopup(true);
  // Typed dates arrive on Enter or when the field is left, as one edit, not one per digit.
  m_deadline_edit->setKeyboardTracking(false);
  m_deadline_edit->setDate(QDate::currentDate().addDays(kDefaultDeadlineDays));
  connect(m_deadline_check, &QCheckBox::clicked, this, [this](bool on) {
    m_deadline_edit->setEnabled(on);
    commitDeadline();
    if (on) m_deadline_edit->setFocus();
  });
  connect(m_deadline_edit, &QDateEdit::editingFinished, this, &ChangeListPanel::commitDeadline);
  // A day picked in the calendar is an edit of its own; queued, so that the date edit has taken
  // the day before it is read.
  connect(m_deadline_edit->calendarWidget(), &QCalendarWidget::clicked, this,
          &ChangeListPanel::commitDeadline, Qt::QueuedConnection);
  connect(m_deadline_edit->calendarWidget(), &QCalendarWidget::activated, this,
          &ChangeListPanel::commitDeadline, Qt::QueuedConnection);

  m_action_label = new QLabel(m_decision);
  m_action_edit = new QLineEdit(m_decision);
  m_action_edit->setObjectName(QStringLiteral("actionEdit"));
  m_action_edit->setClearButtonEnabled(true);
  m_action_label->setBuddy(m_action_edit);
  connect(m_action_edit, &QLineEdit::editingFinished, this, &ChangeListPanel::commitAction);

  auto* buttons = new QHBoxLayout;
  buttons->setSpacing(6);
  buttons->addWidget(m_confirm_button);
  buttons->addWidget(m_reject_button);
  buttons->addSpacing(8);
  buttons->addWidget(m_who, 1);
  auto* assessment = new QHBoxLayout;
  assessment->setSpacing(6);
  assessment->addWidget(m_severity_combo);
  assessment->addSpacing(16);
  assessment->addWidget(m_deadline_check);
  assessment->addWidget(m_deadline_edit);
  assessment->addStretch(1);
  grid->addWidget(m_title, 0, 0, 1, 2);
  grid->addLayout(buttons, 1, 0, 1, 2);
  grid->addWidget(m_severity_label, 2, 0);
  grid->addLayout(assessment, 2, 1);
  grid->addWidget(m_action_label, 3, 0);
  grid->addWidget(m_action_edit, 3, 1);
  grid->addWidget(m_note_label, 4, 0);
  grid->addWidget(m_note_edit, 4, 1);
  grid->setColumnStretch(1, 1);
  grid->setRowStretch(5, 1);  // beside a tall table the fields stay at the top
}

void ChangeListPanel::retranslate() {
  m_kind_combo->setItemText(0, tr("All kinds"));
  m_kind_combo->setToolTip(tr("Show gains, losses or both"));
  m_kind_combo->setItemText(1, ChangeListModel::kindName(ChangeKind::Gain));
  m_kind_combo->setItemText(2, ChangeListModel::kindName(ChangeKind::Loss));
  m_status_combo->setItemText(0, tr("Any status"));
  m_status_combo->setToolTip(tr("Show the changes with this decision"));
  m_status_combo->setItemText(1, ChangeListModel::statusName(ReviewStatus::Pending));
  m_status_combo->setItemText(2, ChangeListModel::statusName(ReviewStatus::Confirmed));
  m_status_combo->setItemText(3, ChangeListModel::statusName(ReviewStatus::Rejected));
  m_severity_filter->setItemText(0, tr("Any severity"));
  m_severity_filter->setToolTip(tr("Show the changes of this severity"));
  for (int i = 0; i < kSeverityCount; ++i) {
    const QString name = ChangeListModel::severityName(static_cast<Severity>(i));
    m_severity_filter->setItemText(i + 1, name);
    m_severity_combo->setItemText(i, name);
  }
  m_score_spin->setPrefix(tr("Score ≥ "));
  m_score_spin->setToolTip(tr("Hide changes that stand less far above the detection limit"));
  m_note_filter->setPlaceholderText(tr("Search notes"));
  m_decision->setTitle(tr("Decision"));
  m_confirm->setText(tr("Confirm (C)"));
  m_confirm->setToolTip(tr("Confirm the selected change as a finding (C)"));
  m_reject->setText(tr("Reject (R)"));
  m_reject->setToolTip(tr("Reject the selected change: not a real change of the wall (R)"));
  m_note_label->setText(tr("&Note:"));
  m_note_edit->setPlaceholderText(tr("What was seen; Enter saves the note"));
  m_severity_label->setText(tr("Severi&ty:"));
  m_severity_combo->setToolTip(tr("How urgent the finding is"));
  m_deadline_check->setText(tr("Dead&line:"));
  m_deadline_check->setToolTip(tr("Set a date by which the action is to be done"));
  m_deadline_edit->setToolTip(tr("By when the action is to be done (year-month-day)"));
  m_action_label->setText(tr("&Action:"));
  m_action_edit->setPlaceholderText(tr("What is to be done; Enter saves it"));
  m_banner_close->setToolTip(tr("Hide this message"));
  m_model->retranslate();
  refreshDecisionBox();
  updateCount();
  fitColumns();  // the column texts changed length
}

void ChangeListPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

bool ChangeListPanel::openChanges(const QString& changes_json,
                                  const ReviewDocument* project_review) {
  commitPendingEdits();
  QString error;
  const bool opened = project_review != nullptr
                          ? m_store->openWithReview(changes_json, *project_review, &error)
                          : m_store->open(changes_json, &error);
  if (!opened) {
    m_error = error;
    showBanner(tr("Cannot open the changes: %1").arg(error), true);
    return false;
  }
  m_error.clear();
  m_undo->clear();  // the commands name changes of the previous list
  m_current_id = 0;
  m_editing_id = 0;
  m_dismissed->setChanges(m_store->dismissed());
  const ReviewLoadReport& report = m_store->loadReport();
  if (report.isWarning())
    showBanner(report.message, false);
  else
    m_banner->hide();
  refreshDecisionBox();
  fitColumns();
  updateCount();
  return true;
}

void ChangeListPanel::clearChanges() {
  commitPendingEdits();
  m_store->close();
  m_dismissed->setChanges({});
  m_error.clear();
  m_undo->clear();
  m_current_id = 0;
  m_editing_id = 0;
  m_banner->hide();
  refreshDecisionBox();
  updateCount();
}

QString ChangeListPanel::bannerText() const {
  return m_banner->isHidden() ? QString() : m_banner_text->text();
}

void ChangeListPanel::showBanner(const QString& text, bool error) {
  // Dark text on a pale tint: readable in light and dark desktop themes alike.
  m_banner->setStyleSheet(
      error ? QStringLiteral("#reviewBanner { background: #fbe3e1; border: 1px solid #d0605a; "
                             "border-radius: 3px; } QLabel { color: #5a1410; }")
            : QStringLiteral("#reviewBanner { background: #fff3d1; border: 1px solid #d9a520; "
                             "border-radius: 3px; } QLabel { color: #4a3600; }"));
  m_banner_text->setText(text);
  m_banner->show();
}

int ChangeListPanel::selectedChangeId() const {
  return selectedChangeIdIn(m_table);
}

bool ChangeListPanel::selectChange(int change_id) {
  const int source_row = m_model->rowOfChange(change_id);
  if (source_row < 0) return false;
  QModelIndex index = m_filter->mapFromSource(m_model->index(source_row, 0));
  if (!index.isValid()) {
    clearFilterControls();
    index = m_filter->mapFromSource(m_model->index(source_row, 0));
  }
  m_selecting_from_outside = true;
  selectRowOf(m_table, index);
  m_selecting_from_outside = false;
  return true;
}

void ChangeListPanel::clearSelection() {
  m_selecting_from_outside = true;
  m_table->selectionModel()->clear();
  m_selecting_from_outside = false;
  refreshDecisionBox();
}

void ChangeListPanel::applyFilters() {
  const int kind = m_kind_combo->currentIndex();
  m_filter->setKindFilter(kind <= 0 ? std::nullopt
                                    : std::optional<ChangeKind>(static_cast<ChangeKind>(kind - 1)));
  const int status = m_status_combo->currentIndex();
  m_filter->setStatusFilter(
      status <= 0 ? std::nullopt
                  : std::optional<ReviewStatus>(static_cast<ReviewStatus>(status - 1)));
  const int severity = m_severity_filter->currentIndex();
  m_filter->setSeverityFilter(
      severity <= 0 ? std::nullopt : std::optional<Severity>(static_cast<Severity>(severity - 1)));
  m_filter->setMinimumScore(m_score_spin->value());
  m_filter->setNoteFilter(m_note_filter->text().trimmed());
  updateCount();
}

void ChangeListPanel::clearFilterControls() {
  {
    const QSignalBlocker b1(m_kind_combo), b2(m_status_combo), b3(m_score_spin), b4(m_note_filter),
        b5(m_severity_filter);
    m_kind_combo->setCurrentIndex(0);
    m_status_combo->setCurrentIndex(0);
    m_severity_filter->setCurrentIndex(0);
    m_score_spin->setValue(0);
    m_note_filter->clear();
  }
  applyFilters();
}

void ChangeListPanel::fitColumns() {
  m_table->resizeColumnsToContents();
  // Room for the widest status and kind however the decisions change later (the contents at
  // load time may all be "Pending"); bold, as a confirmed status is drawn.
  QFont bold = m_table->font();
  bold.setBold(true);
  const QFontMetrics fm(bold);
  const int icon = m_table->style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, m_table);
  const int padding = icon + 4 * m_table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin) + 16;
  int status = 0, kind = 0, severity = 0;
  for (const ReviewStatus s :
       {ReviewStatus::Pending, ReviewStatus::Confirmed, ReviewStatus::Rejected})
    status = std::max(status, fm.horizontalAdvance(ChangeListModel::statusName(s)));
  for (const ChangeKind k : {ChangeKind::Gain, ChangeKind::Loss})
    kind = std::max(kind, fm.horizontalAdvance(ChangeListModel::kindName(k)));
  for (const Severity v : {Severity::Low, Severity::Medium, Severity::High, Severity::Critical})
    severity = std::max(severity, fm.horizontalAdvance(ChangeListModel::severityName(v)));
  // A date in bold (overdue), whatever the digits.
  const int date = fm.horizontalAdvance(QStringLiteral("0000-00-00")) + 16;
  QHeaderView* header = m_table->horizontalHeader();
  const auto at_least = [header](int column, int width) {
    header->resizeSection(column, std::max(header->sectionSize(column), width));
  };
  at_least(ChangeListModel::StatusColumn, status + padding);
  at_least(ChangeListModel::KindColumn, kind + padding);
  at_least(ChangeListModel::SeverityColumn, severity + padding);
  at_least(ChangeListModel::DeadlineColumn, date);
  // The action and the note are free text: a long one is elided (its tooltip holds it all)
  // rather than pushing the note out of view.
  // Room for a short action ("scale the wall") from the start, at most 26 characters.
  const int header_width =
      fm.horizontalAdvance(
          m_model->headerData(ChangeListModel::ActionColumn, Qt::Horizontal).toString()) +
      24;
  const int least = std::max(header_width, 18 * fm.averageCharWidth());
  header->resizeSection(ChangeListModel::ActionColumn,
                        std::clamp(header->sectionSize(ChangeListModel::ActionColumn), least,
                                   std::max(least, 26 * fm.averageCharWidth())));
}

void ChangeListPanel::updateCount() {
  const int total = m_model->rowCount();
  int count[3] = {0, 0, 0};  // by ReviewStatus
  for (const ChangeReview& r : m_model->reviews())
    ++count[static_cast<int>(r.status)];
  const QString shown = m_filter->rowCount() == total
                            ? tr("%n change(s)", nullptr, total)
                            : tr("%1 of %n shown", nullptr, total).arg(m_filter->rowCount());
  m_count->setText(total == 0 ? tr("No changes")
                              : tr("%1: %2 confirmed, %3 rejected, %4 pending")
                                    .arg(shown)
                                    .arg(count[static_cast<int>(ReviewStatus::Confirmed)])
                                    .arg(count[static_cast<int>(ReviewStatus::Rejected)])
                                    .arg(count[static_cast<int>(ReviewStatus::Pending)]));
}

void ChangeListPanel::onCurrentRowChanged(const QModelIndex& current) {
  commitPendingEdits();  // what was typed for the previous change stays with it
  const int id = current.isValid() ? current.data(ChangeListModel::ChangeIdRole).toInt() : 0;
  m_editing_id = id;
  refreshDecisionBox();
  if (id == m_current_id) return;
  m_current_id = id;
  if (id != 0 && !m_selecting_from_outside) Q_EMIT changeSelected(id);
}

void ChangeListPanel::refreshDecisionBox() {
  const int row = m_editing_id == 0 ? -1 : m_model->rowOfChange(m_editing_id);
  const bool has = row >= 0;
  m_confirm->setEnabled(has);
  m_reject->setEnabled(has);
  for (QWidget* w : std::initializer_list<QWidget*>{m_note_edit, m_action_edit, m_severity_combo,
                                                    m_deadline_check})
    w->setEnabled(has);
  // Filled without signals: showing a review is no edit of it.
  const QSignalBlocker b1(m_severity_combo), b2(m_deadline_check), b3(m_deadline_edit);
  if (!has) {
    m_title->setText(m_dismissed->selectedId() != 0
                         ? tr("A dismissed change takes no decision: it is not counted as a "
                              "change")
                     : m_model->rowCount() == 0 ? tr("No changes loaded")
                                                : tr("Select a change in the list to review it"));
    m_who->clear();
    m_note_shown.clear();
    m_note_edit->clear();
    m_action_shown.clear();
    m_action_edit->clear();
    m_severity_combo->setCurrentIndex(0);
    m_deadline_check->setChecked(false);
    m_deadline_edit->setEnabled(false);
    return;
  }
  const DetectedChange& c = m_model->change(row);
  const ChangeReview& r = m_model->review(row);
  m_title->setText(tr("Change %1: %2 at %3 m, bearing %4°")
                       .arg(c.id)
                       .arg(ChangeListModel::kindWord(c.kind))
                       .arg(localNumber(c.depth_m, 2))
                       .arg(static_cast<int>(std::lround(c.bearing_deg)) % 360));
  m_who->setText(ChangeListModel::decisionSummary(r));
  m_note_shown = flattened(r.note);
  if (m_note_edit->text() != m_note_shown) m_note_edit->setText(m_note_shown);
  m_action_shown = flattened(r.action);
  if (m_action_edit->text() != m_action_shown) m_action_edit->setText(m_action_shown);
  m_severity_combo->setCurrentIndex(static_cast<int>(r.severity));
  const QDate deadline = QDate::fromString(fromUtf8(r.deadline), Qt::ISODate);
  m_deadline_check->setChecked(deadline.isValid());
  m_deadline_edit->setEnabled(deadline.isValid());
  // Without a deadline the field offers two weeks from today, ready for the check box.
  m_deadline_edit->setDate(deadline.isValid() ? deadline
                                              : QDate::currentDate().addDays(kDefaultDeadlineDays));
}

void ChangeListPanel::pushReview(int change_id, const ChangeReview& after, const QString& text) {
  const int row = m_model->rowOfChange(change_id);
  if (row < 0 || m_model->review(row) == after) return;
  m_undo->push(new ReviewCommand(m_model, change_id, m_model->review(row), after, text));
}

void ChangeListPanel::decide(ReviewStatus status) {
  commitPendingEdits();
  const int id = selectedChangeId();
  const int row = m_model->rowOfChange(id);
  if (row < 0 || m_model->review(row).status == status) return;
  ChangeReview after = m_model->review(row);
  after.status = status;
  after.inspector = m_inspector.toStdString();
  after.decided_at = nowUtc().toStdString();
  const int proxy_row = m_table->selectionModel()->currentIndex().row();
  pushReview(id, after,
             status == ReviewStatus::Confirmed ? tr("Confirm change %1").arg(id)
                                               : tr("Reject change %1").arg(id));
  // With a status filter the decided change leaves the list: go on with the one that took its
  // place, as in a to-do list.
  if (!m_table->selectionModel()->currentIndex().isValid() && m_filter->rowCount() > 0)
    m_table->selectionModel()->setCurrentIndex(
        m_filter->index(std::min(proxy_row, m_filter->rowCount() - 1), 0),
        QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void ChangeListPanel::confirmSelected() {
  decide(ReviewStatus::Confirmed);
}

void ChangeListPanel::rejectSelected() {
  decide(ReviewStatus::Rejected);
}

void ChangeListPanel::setNoteOfSelected(const QString& note) {
  const int row = m_model->rowOfChange(selectedChangeId());
  if (row < 0) return;
  m_editing_id = m_model->change(row).id;
  m_note_edit->setText(note);
  commitNote();
}

void ChangeListPanel::setSeverityOfSelected(Severity severity) {
  const int row = m_model->rowOfChange(selectedChangeId());
  if (row < 0) return;
  m_editing_id = m_model->change(row).id;
  m_severity_combo->setCurrentIndex(static_cast<int>(severity));
  commitSeverity();
}

void ChangeListPanel::setActionOfSelected(const QString& action) {
  const int row = m_model->rowOfChange(selectedChangeId());
  if (row < 0) return;
  m_editing_id = m_model->change(row).id;
  m_action_edit->setText(action);
  commitAction();
}

void ChangeListPanel::setDeadlineOfSelected(const QString& deadline) {
  const int row = m_model->rowOfChange(selectedChangeId());
  const QDate date = QDate::fromString(deadline, Qt::ISODate);
  if (row < 0 || (!deadline.isEmpty() && !date.isValid())) return;
  m_editing_id = m_model->change(row).id;
  {
    const QSignalBlocker b1(m_deadline_check), b2(m_deadline_edit);
    m_deadline_check->setChecked(date.isValid());
    m_deadline_edit->setEnabled(date.isValid());
    if (date.isValid()) m_deadline_edit->setDate(date);
  }
  commitDeadline();
}

void ChangeListPanel::commitPendingEdits() {
  commitNote();
  commitAction();
  commitDeadline();
}

void ChangeListPanel::commitEdit(ChangeReview after, const QString& text) {
  const int row = m_model->rowOfChange(m_editing_id);
  if (row < 0 || m_model->review(row) == after) return;
  after.inspector = m_inspector.toStdString();
  after.decided_at = nowUtc().toStdString();
  pushReview(m_editing_id, after, text);
}

void ChangeListPanel::commitNote() {
  if (m_editing_id == 0 || m_note_edit->text() == m_note_shown) return;
  const int row = m_model->rowOfChange(m_editing_id);
  if (row < 0) return;
  m_note_shown = m_note_edit->text();
  ChangeReview after = m_model->review(row);
  after.note = m_note_shown.trimmed().toStdString();
  commitEdit(after, tr("Edit the note of change %1").arg(m_editing_id));
}

void ChangeListPanel::commitAction() {
  if (m_editing_id == 0 || m_action_edit->text() == m_action_shown) return;
  const int row = m_model->rowOfChange(m_editing_id);
  if (row < 0) return;
  m_action_shown = m_action_edit->text();
  ChangeReview after = m_model->review(row);
  after.action = m_action_shown.trimmed().toStdString();
  commitEdit(after, tr("Edit the action of change %1").arg(m_editing_id));
}

void ChangeListPanel::commitSeverity() {
  const int row = m_editing_id == 0 ? -1 : m_model->rowOfChange(m_editing_id);
  const int index = m_severity_combo->currentIndex();
  if (row < 0 || index < 0 || index >= kSeverityCount) return;
  ChangeReview after = m_model->review(row);
  after.severity = static_cast<Severity>(index);
  commitEdit(after, tr("Set the severity of change %1").arg(m_editing_id));
}

void ChangeListPanel::commitDeadline() {
  const int row = m_editing_id == 0 ? -1 : m_model->rowOfChange(m_editing_id);
  if (row < 0) return;
  ChangeReview after = m_model->review(row);
  after.deadline = m_deadline_check->isChecked()
                       ? m_deadline_edit->date().toString(kIsoDate).toStdString()
                       : std::string();
  commitEdit(after, after.deadline.empty()
                        ? tr("Remove the deadline of change %1").arg(m_editing_id)
                        : tr("Set the deadline of change %1").arg(m_editing_id));
}

}  // namespace sw::ui
