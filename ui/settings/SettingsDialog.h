#pragma once
// Edits AppSettings: fusion (voxel size, truncation), change detection (the measured detection
// limit or a fixed threshold, the smallest change reported) and the interface language.
// Lengths are shown in millimetres, areas in m². The dialog itself changes nothing until the
// caller takes settings() after accept(); editSettings() does the whole round (load, edit, save,
// switch the language at once).

#include <QDialog>

#include "ui/settings/AppSettings.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;

namespace sw::ui {

class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SettingsDialog(const AppSettings& settings, QWidget* parent = nullptr);

  AppSettings settings() const;
  void setSettings(const AppSettings& settings);
  // What the "Restore defaults" button does: core's defaults in every field.
  void restoreDefaults();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void updateDependentFields();

  QGroupBox* m_fusion_group = nullptr;
  QGroupBox* m_change_group = nullptr;
  QGroupBox* m_ui_group = nullptr;
  QLabel* m_voxel_label = nullptr;
  QLabel* m_truncation_label = nullptr;
  QLabel* m_threshold_label = nullptr;
  QLabel* m_min_area_label = nullptr;
  QLabel* m_language_label = nullptr;
  QLabel* m_truncation_voxels = nullptr;  // "= 3.0 voxels"
  QLabel* m_min_area_hint = nullptr;      // "about 14 × 14 cm"
  QLabel* m_language_note = nullptr;
  QLabel* m_rerun_note = nullptr;
  QDoubleSpinBox* m_voxel = nullptr;       // mm
  QDoubleSpinBox* m_truncation = nullptr;  // mm
  QCheckBox* m_use_detection_limit = nullptr;
  QDoubleSpinBox* m_threshold = nullptr;  // mm
  QDoubleSpinBox* m_min_area = nullptr;   // m²
  QComboBox* m_language = nullptr;
  QDialogButtonBox* m_buttons = nullptr;
};

// Loads the application's settings, shows the dialog, and on OK saves them and installs the
// chosen language. Returns whether the user pressed OK.
bool editSettings(QWidget* parent);

}  // namespace sw::ui
