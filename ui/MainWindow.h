#pragma once
// The main window. For now it holds the pair of campaigns (reference, current) and describes
// what is loaded; the 3D view, slice viewer and change list arrive with issue 6.

#include <QMainWindow>
#include <optional>

#include "core/campaign/Campaign.h"

class QLabel;
class QPlainTextEdit;

namespace sw::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  // Loads a campaign directory; shows a dialog naming the file and the problem on failure.
  bool openCampaign(const QString& directory, bool as_reference);

 private:
  void chooseCampaign(bool as_reference);
  void refresh();

  std::optional<Campaign> m_reference;
  std::optional<Campaign> m_current;
  QPlainTextEdit* m_description = nullptr;
  QLabel* m_status = nullptr;
};

}  // namespace sw::ui
