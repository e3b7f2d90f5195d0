#pragma once
// The processing parameters an inspector may change, and the interface language. Defaults are
// core's (VolumeConfig, ChangeConfig); they persist through QSettings in the groups
// "processing" and "ui", and convert to the core Config structs the pipeline takes.

#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <optional>

class QSettings;

// Only declared: their headers bring TBB, whose tbb::detail::d1::event::emit() collides with
// Qt's `emit` macro in moc'd code that includes Qt first.
namespace sw {
struct ChangeConfig;
struct FuseConfig;
struct InspectionConfig;
struct VolumeConfig;
}  // namespace sw

namespace sw::ui {

// What the settings dialog accepts. Voxels finer than 5 mm take more memory than a desktop has
// for a whole shaft, coarser than 20 cm miss the changes the tool is for; a truncation below two
// voxels leaves holes in the fused surface (METHOD.md, TSD volume).
struct SettingLimits {
  static constexpr double kMinVoxelM = 0.005;
  static constexpr double kMaxVoxelM = 0.20;
  static constexpr double kMinTruncationVoxels = 2;
  static constexpr double kMaxTruncationM = 0.5;
  static constexpr double kMinThresholdM = 0.001;
  static constexpr double kMaxThresholdM = 0.2;
  static constexpr double kMaxMinAreaM2 = 10;
};

struct AppSettings {
  Q_DECLARE_TR_FUNCTIONS(sw::ui::AppSettings)

 public:
  // Core's defaults: VolumeConfig::voxel_size_m, ::truncation_m, ChangeConfig::threshold_m,
  // ::min_area_m2.
  static double defaultVoxelM();
  static double defaultTruncationM();
  static std::optional<double> defaultThresholdM();
  static double defaultMinChangeAreaM2();

  double voxel_m = defaultVoxelM();
  double truncation_m = defaultTruncationM();
  // A fixed detection threshold on the signed-distance difference; empty: the detection limit
  // measured from the data (LoD95).
  std::optional<double> threshold_m = defaultThresholdM();
  double min_change_area_m2 = defaultMinChangeAreaM2();
  QString language;  // "en", "de", or empty for the system's language

  static AppSettings defaults() { return {}; }

  // Values missing from `settings` keep their defaults; values out of range are clamped, and
  // values that are not numbers are replaced by the default.
  static AppSettings load(QSettings& settings);
  static AppSettings load();  // the application's QSettings
  void save(QSettings& settings) const;
  void save() const;

  // Readable problems ("Voxel size 300 mm is outside 5 .. 200 mm."), empty when valid.
  QStringList problems() const;
  bool isValid() const { return problems().isEmpty(); }
  // The nearest valid settings (the truncation is clamped after the voxel size).
  AppSettings clamped() const;

  double minTruncationM() const { return SettingLimits::kMinTruncationVoxels * voxel_m; }

  // The fusion the pipeline runs: voxel size and truncation from here, the free-space band as
  // core derives it from them (defaultFreeSpaceBand), everything else core's default.
  VolumeConfig toVolumeConfig() const;
  FuseConfig toFuseConfig() const;
  ChangeConfig toChangeConfig() const;
  // Sets the fusion volume and the change detection of an inspection; leaves paths, projection
  // and alignment alone.
  void applyTo(InspectionConfig& config) const;

  friend bool operator==(const AppSettings&, const AppSettings&) = default;
};

}  // namespace sw::ui
