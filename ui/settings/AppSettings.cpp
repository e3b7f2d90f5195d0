#include "ui/settings/AppSettings.h"

#include <QSettings>
#include <algorithm>
#include <cmath>

#include "core/change/ChangeDetection.h"
#include "core/pipeline/Inspection.h"
#include "core/tsd/Fusion.h"

namespace sw::ui {
namespace {

const QString kVoxel = QStringLiteral("processing/voxel_m");
const QString kTruncation = QStringLiteral("processing/truncation_m");
const QString kThreshold = QStringLiteral("processing/threshold_m");  // absent or empty: LoD
const QString kMinArea = QStringLiteral("processing/min_change_area_m2");
const QString kLanguage = QStringLiteral("ui/language");

std::optional<double> number(const QSettings& settings, const QString& key) {
  const QVariant v = settings.value(key);
  if (!v.isValid() || v.toString().trimmed().isEmpty()) return std::nullopt;
  bool ok = false;
  const double d = v.toString().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(d)) return std::nullopt;
  return d;
}

// "20 mm" for metres shown in millimetres.
QString mm(double metres) {
  return QStringLiteral("%1 mm").arg(metres * 1e3, 0, 'g', 4);
}

bool within(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

}  // namespace

double AppSettings::defaultVoxelM() {
  return VolumeConfig{}.voxel_size_m;
}
double AppSettings::defaultTruncationM() {
  return VolumeConfig{}.truncation_m;
}
std::optional<double> AppSettings::defaultThresholdM() {
  return ChangeConfig{}.threshold_m;
}
double AppSettings::defaultMinChangeAreaM2() {
  return ChangeConfig{}.min_area_m2;
}

AppSettings AppSettings::load(QSettings& settings) {
  AppSettings s;
  if (auto v = number(settings, kVoxel)) s.voxel_m = *v;
  if (auto v = number(settings, kTruncation)) s.truncation_m = *v;
  s.threshold_m = number(settings, kThreshold);
  if (auto v = number(settings, kMinArea)) s.min_change_area_m2 = *v;
  s.language = settings.value(kLanguage, s.language).toString();
  return s.clamped();
}

AppSettings AppSettings::load() {
  QSettings settings;
  return load(settings);
}

void AppSettings::save(QSettings& settings) const {
  settings.setValue(kVoxel, voxel_m);
  settings.setValue(kTruncation, truncation_m);
  // An empty string, not a removed key: the file then shows that the detection limit is used.
  settings.setValue(kThreshold, threshold_m ? QVariant(*threshold_m) : QVariant(QString()));
  settings.setValue(kMinArea, min_change_area_m2);
  settings.setValue(kLanguage, language);
}

void AppSettings::save() const {
  QSettings settings;
  save(settings);
}

QStringList AppSettings::problems() const {
  using L = SettingLimits;
  QStringList out;
  if (!within(voxel_m, L::kMinVoxelM, L::kMaxVoxelM))
    out << tr("Voxel size %1 is outside %2 .. %3.")
               .arg(mm(voxel_m), mm(L::kMinVoxelM), mm(L::kMaxVoxelM));
  if (!within(truncation_m, minTruncationM(), std::max(L::kMaxTruncationM, minTruncationM())))
    out << tr("Truncation %1 is outside %2 (two voxels) .. %3.")
               .arg(mm(truncation_m), mm(minTruncationM()), mm(L::kMaxTruncationM));
  if (threshold_m && !within(*threshold_m, L::kMinThresholdM, L::kMaxThresholdM))
    out << tr("Detection threshold %1 is outside %2 .. %3.")
               .arg(mm(*threshold_m), mm(L::kMinThresholdM), mm(L::kMaxThresholdM));
  if (!within(min_change_area_m2, 0, L::kMaxMinAreaM2))
    out << tr("Minimum change area %1 m² is outside 0 .. %2 m².")
               .arg(min_change_area_m2)
               .arg(L::kMaxMinAreaM2);
  if (!language.isEmpty() && language != QStringLiteral("en") && language != QStringLiteral("de"))
    out << tr("Language \"%1\" is not available (English or German).").arg(language);
  return out;
}

AppSettings AppSettings::clamped() const {
  using L = SettingLimits;
  const AppSettings d;
  AppSettings s = *this;
  auto clamp = [](double v, double lo, double hi, double fallback) {
    return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
  };
  s.voxel_m = clamp(voxel_m, L::kMinVoxelM, L::kMaxVoxelM, d.voxel_m);
  // The default truncation may be too short for a coarse voxel; then two voxels.
  s.truncation_m = clamp(truncation_m, s.minTruncationM(),
                         std::max(L::kMaxTruncationM, s.minTruncationM()), d.truncation_m);
  s.truncation_m = std::max(s.truncation_m, s.minTruncationM());
  if (threshold_m) {
    if (std::isfinite(*threshold_m))
      s.threshold_m = std::clamp(*threshold_m, L::kMinThresholdM, L::kMaxThresholdM);
    else
      s.threshold_m.reset();
  }
  s.min_change_area_m2 = clamp(min_change_area_m2, 0, L::kMaxMinAreaM2, d.min_change_area_m2);
  if (!language.isEmpty() && language != QStringLiteral("en") && language != QStringLiteral("de"))
    s.language.clear();
  return s;
}

VolumeConfig AppSettings::toVolumeConfig() const {
  VolumeConfig v;
  v.voxel_size_m = voxel_m;
  v.truncation_m = truncation_m;
  v.free_space_m = defaultFreeSpaceBand(voxel_m, truncation_m);
  return v;
}

FuseConfig AppSettings::toFuseConfig() const {
  FuseConfig f;
  f.volume = toVolumeConfig();
  return f;
}

ChangeConfig AppSettings::toChangeConfig() const {
  ChangeConfig c;
  c.threshold_m = threshold_m;
  c.min_area_m2 = min_change_area_m2;
  return c;
}

void AppSettings::applyTo(InspectionConfig& config) const {
  config.align.fuse.volume = toVolumeConfig();
  const ChangeConfig c = toChangeConfig();
  config.change.threshold_m = c.threshold_m;
  config.change.min_area_m2 = c.min_area_m2;
}

}  // namespace sw::ui
