#include "ui/view3d/SurfaceLayer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>

#include <algorithm>
#include <cstring>

#include "ui/view3d/ViewColours.h"

namespace sw::ui {
namespace {

constexpr const char* kDisplacementArray = "displacement_mm";

vtkSmartPointer<vtkFloatArray> floatArray(const std::vector<float>& values, int components,
                                          const char* name) {
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(
      static_cast<vtkIdType>(values.size() / static_cast<std::size_t>(components)));
  if (!values.empty()) std::memcpy(a->GetPointer(0), values.data(), values.size() * sizeof(float));
  if (name != nullptr) a->SetName(name);
  return a;
}

vtkSmartPointer<vtkPolyData> toPolyData(const MeshPart& part) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(floatArray(part.points, 3, nullptr));
  const auto n = static_cast<vtkIdType>(part.triangleCount());
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(n + 1);
  for (vtkIdType i = 0; i <= n; ++i)
    offsets->SetValue(i, static_cast<std::int32_t>(3 * i));
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(part.triangles.size()));
  if (!part.triangles.empty())
    std::memcpy(connectivity->GetPointer(0), part.triangles.data(),
                part.triangles.size() * sizeof(std::int32_t));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  poly->GetPointData()->SetNormals(floatArray(part.normals, 3, "normals"));
  if (!part.displacement_mm.empty())
    poly->GetPointData()->AddArray(floatArray(part.displacement_mm, 1, kDisplacementArray));
  return poly;
}

}  // namespace

SurfaceLayer::SurfaceLayer(vtkRenderer* renderer, vtkLookupTable* displacement_colours)
    : m_renderer(renderer), m_lut(displacement_colours) {}

SurfaceLayer::~SurfaceLayer() {
  clear();
}

void SurfaceLayer::clear() {
  for (Band& b : m_bands) {
    if (b.coarse) m_renderer->RemoveActor(b.coarse);
    if (b.fine) m_renderer->RemoveActor(b.fine);
  }
  m_bands.clear();
  m_lod.reset();
  m_fine.clear();
}

bool SurfaceLayer::singleLevel() const {
  return m_lod != nullptr && m_lod->coarse_triangles == m_lod->fine_triangles;
}

vtkSmartPointer<vtkActor> SurfaceLayer::makeActor(const MeshPart& part) const {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(toPolyData(part));
  // The data never changes once built: skip the pipeline checks on every frame.
  mapper->StaticOn();
  mapper->SetLookupTable(m_lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(kDisplacementArray);
  mapper->SetColorModeToMapScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();  // picking is for the change boxes only
  applyAppearance(actor);
  m_renderer->AddActor(actor);
  return actor;
}

void SurfaceLayer::applyAppearance(vtkActor* actor) const {
  const bool colours = m_displacement && m_lod != nullptr && m_lod->has_displacement;
  actor->GetMapper()->SetScalarVisibility(colours ? 1 : 0);
  vtkProperty* p = actor->GetProperty();
  auto rock = colours::unit(colours::kRock);
  p->SetColor(rock.data());
  // A shaft is a long tube seen from inside or outside: both faces are lit (the renderer's
  // two-sided lighting, no culling). A slight specular gives the wall's relief away. The colour
  // scale gets more ambient light, so its colours stay close to the legend's.
  p->BackfaceCullingOff();
  p->SetInterpolationToGouraud();
  p->SetAmbient(colours ? 0.35 : 0.25);
  p->SetDiffuse(colours ? 0.7 : 0.75);
  p->SetSpecular(colours ? 0.05 : 0.12);
  p->SetSpecularPower(25);
}

void SurfaceLayer::setLod(std::shared_ptr<const MeshLod> lod) {
  clear();
  m_lod = std::move(lod);
  if (m_lod == nullptr) return;
  m_bands.resize(m_lod->bandCount());
  for (std::size_t b = 0; b < m_bands.size(); ++b) {
    if (m_lod->coarse[b].empty()) continue;
    m_bands[b].coarse = makeActor(m_lod->coarse[b]);
    m_bands[b].coarse->SetVisibility(m_visible ? 1 : 0);
  }
}

void SurfaceLayer::setVisible(bool visible) {
  m_visible = visible;
  apply();
}

void SurfaceLayer::setDisplacementColouring(bool on) {
  m_displacement = on;
  for (Band& b : m_bands) {
    if (b.coarse) applyAppearance(b.coarse);
    if (b.fine) applyAppearance(b.fine);
  }
}

void SurfaceLayer::showCoarse() {
  m_fine.assign(m_bands.size(), false);
  apply();
}

void SurfaceLayer::showFine() {
  m_fine.assign(m_bands.size(), true);
  apply();
}

void SurfaceLayer::showLevels(const std::vector<bool>& fine, std::size_t keep_triangles) {
  m_fine = fine;
  m_fine.resize(m_bands.size(), false);
  ++m_selections;
  apply();
  // Drop fine bands not shown now, longest unused first, while more are kept than allowed.
  std::size_t kept = 0;
  std::vector<std::size_t> idle;
  for (std::size_t i = 0; i < m_bands.size(); ++i) {
    if (!m_bands[i].fine) continue;
    kept += m_lod->fineTriangleCount(i);
    if (!m_fine[i]) idle.push_back(i);
  }
  std::sort(idle.begin(), idle.end(), [this](std::size_t a, std::size_t b) {
    return m_bands[a].last_used < m_bands[b].last_used;
  });
  for (const std::size_t i : idle) {
    if (kept <= keep_triangles) break;
    kept -= m_lod->fineTriangleCount(i);
    m_renderer->RemoveActor(m_bands[i].fine);
    m_bands[i].fine = nullptr;
  }
}

void SurfaceLayer::apply() {
  if (m_lod == nullptr) return;
  m_fine.resize(m_bands.size(), false);
  // Without decimation the coarse actors are the full resolution already.
  const bool single = singleLevel();
  // Fine bands are built (and so uploaded by the next frame) a budget at a time: a whole shaft's
  // worth at once stalls the GUI for most of a second on a software renderer. A band over the
  // budget stays coarse this time; hasPendingFine() tells the view to come back for it.
  std::size_t budget = kFineTrianglesPerFrame;
  m_pending = false;
  for (std::size_t i = 0; i < m_bands.size(); ++i) {
    Band& b = m_bands[i];
    bool fine = m_fine[i] && !single && m_lod->fineTriangleCount(i) > 0;
    if (fine && !b.fine && m_visible) {
      const std::size_t n = m_lod->fineTriangleCount(i);
      if (n <= budget || budget == kFineTrianglesPerFrame) {
        b.fine = makeActor(m_lod->fineBand(i));
        budget -= std::min(budget, n);
      } else {
        fine = false;
        m_pending = true;
      }
    }
    if (fine && b.fine) b.last_used = m_selections;
    if (b.fine) b.fine->SetVisibility(fine && m_visible ? 1 : 0);
    if (b.coarse) b.coarse->SetVisibility(!fine && m_visible ? 1 : 0);
  }
}

std::size_t SurfaceLayer::drawnTriangles() const {
  if (m_lod == nullptr || !m_visible) return 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < m_bands.size(); ++i) {
    const Band& b = m_bands[i];
    if (b.coarse && b.coarse->GetVisibility() != 0) n += m_lod->coarse[i].triangleCount();
    if (b.fine && b.fine->GetVisibility() != 0) n += m_lod->fineTriangleCount(i);
  }
  return n;
}

}  // namespace sw::ui
