#include "ui/view3d/ChangeBoxes.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <QCoreApplication>
#include <QString>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ui/view3d/ViewColours.h"
#include "ui/view3d/ViewGeometry.h"

namespace sw::ui {
namespace {

QString kindName(ChangeKind kind) {
  return kind == ChangeKind::Gain ? QCoreApplication::translate("sw::ui::ChangeBoxes", "gain")
                                  : QCoreApplication::translate("sw::ui::ChangeBoxes", "loss");
}

QString statusName(ReviewStatus status) {
  switch (status) {
    case ReviewStatus::Confirmed:
      return QCoreApplication::translate("sw::ui::ChangeBoxes", "confirmed");
    case ReviewStatus::Rejected:
      return QCoreApplication::translate("sw::ui::ChangeBoxes", "rejected");
    case ReviewStatus::Pending:
      break;
  }
  return QCoreApplication::translate("sw::ui::ChangeBoxes", "pending");
}

// The 12 edges of a box as pairs of corner indices (corners differ in one bit, boxCorners).
std::vector<std::array<int, 2>> boxEdges() {
  std::vector<std::array<int, 2>> edges;
  for (int k = 0; k < 8; ++k)
    for (int a = 0; a < 3; ++a)
      if (((k >> a) & 1) == 0) edges.push_back({k, k | (1 << a)});
  return edges;
}

vtkSmartPointer<vtkPolyData> facesPolyData(const std::array<Eigen::Vector3d, 8>& c) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const Eigen::Vector3d& p : c)
    points->InsertNextPoint(p.data());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int a = 0; a < 3; ++a) {
    const int u = 1 << ((a + 1) % 3), v = 1 << ((a + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side << a;
      const vtkIdType quad[4] = {base, base | u, base | u | v, base | v};
      polys->InsertNextCell(4, quad);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

// The outline; `dashed` cuts every edge into dashes (OpenGL core profile has no line stipple).
vtkSmartPointer<vtkPolyData> edgesPolyData(const std::array<Eigen::Vector3d, 8>& c, bool dashed) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  double longest = 0;
  for (const auto& e : boxEdges())
    longest = std::max(longest, (c[e[1]] - c[e[0]]).norm());
  const double dash = longest / 12;
  for (const auto& e : boxEdges()) {
    const Eigen::Vector3d a = c[e[0]], b = c[e[1]];
    const double len = (b - a).norm();
    // An odd number of pieces, so that both ends are dashes.
    int pieces = dashed ? std::max(3, 2 * static_cast<int>(std::round(len / dash / 2)) + 1) : 1;
    for (int i = 0; i < pieces; i += 2) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / pieces);
      const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(i + 1) / pieces);
      const vtkIdType ids[2] = {points->InsertNextPoint(p.data()),
                                points->InsertNextPoint(q.data())};
      lines->InsertNextCell(2, ids);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* poly) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

void setInput(vtkActor* actor, vtkPolyData* poly) {
  static_cast<vtkPolyDataMapper*>(actor->GetMapper())->SetInputData(poly);
}

}  // namespace

ChangeBoxes::ChangeBoxes(vtkRenderer* scene, vtkRenderer* overlay)
    : m_scene(scene), m_overlay(overlay) {}

ChangeBoxes::~ChangeBoxes() {
  removeAll();
}

void ChangeBoxes::removeAll() {
  for (const Item& item : m_items) {
    m_scene->RemoveActor(item.faces);
    m_scene->RemoveActor(item.edges);
    m_overlay->RemoveActor(item.ghost);
    m_overlay->RemoveActor(item.label);
  }
  m_items.clear();
}

void ChangeBoxes::setSceneOffset(const Eigen::Vector3d& offset) {
  m_offset = offset;
  rebuild();
}

void ChangeBoxes::setChanges(std::vector<ChangeBox> changes) {
  m_changes = std::move(changes);
  if (find(m_selected) == nullptr) m_selected = 0;
  rebuild();
}

void ChangeBoxes::rebuild() {
  removeAll();
  m_items.resize(m_changes.size());
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    build(i);
}

Box3 ChangeBoxes::sceneBox(const ChangeBox& change) const {
  Box3 b = change.box;
  b.center -= m_offset;
  return b;
}

void ChangeBoxes::build(std::size_t index) {
  Item& item = m_items[index];
  const auto corners = boxCorners(sceneBox(m_changes[index]));
  item.faces = actorFor(facesPolyData(corners));
  item.faces->PickableOn();
  item.edges = actorFor(edgesPolyData(corners, false));
  item.edges->PickableOff();
  item.ghost = actorFor(edgesPolyData(corners, false));
  item.ghost->PickableOff();
  item.label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  item.label->PickableOff();
  // Opaque plates drawn in the opaque pass: the translucent pass blends order-independently,
  // which washes the glyphs out over a light wall.
  item.label->ForceOpaqueOn();
  // The label hangs above the middle of the box's top.
  double top_z = -std::numeric_limits<double>::infinity();
  for (const auto& p : corners)
    top_z = std::max(top_z, p.z());
  Eigen::Vector3d top = sceneBox(m_changes[index]).center;
  top.z() = top_z;
  item.label->SetPosition(top.data());
  // Left-justified from a little left of the middle: the text runs away from the depth ruler,
  // which stands left of the shaft.
  item.label->SetDisplayOffset(-10, 12);
  vtkTextProperty* text = item.label->GetTextProperty();
  text->SetFontFamilyToArial();
  text->SetJustificationToLeft();
  text->SetVerticalJustificationToBottom();
  m_scene->AddActor(item.faces);
  m_scene->AddActor(item.edges);
  m_overlay->AddActor(item.ghost);
  m_overlay->AddActor(item.label);
  style(index);
}

void ChangeBoxes::style(std::size_t index) {
  const ChangeBox& change = m_changes[index];
  Item& item = m_items[index];
  const bool selected = change.id == m_selected;
  // A dismissed change looks like a rejected one, dashed even when selected.
  const ReviewStatus status = change.dismissed ? ReviewStatus::Rejected : change.status;
  const auto corners = boxCorners(sceneBox(change));
  const bool dashed = change.dismissed || (status == ReviewStatus::Rejected && !selected);
  setInput(item.edges, edgesPolyData(corners, dashed));
  setInput(item.ghost, edgesPolyData(corners, dashed));

  auto kind_rgb = colours::unit(colours::boxColour(change.kind, status));
  auto sel_rgb = colours::unit(colours::kSelected);
  auto edge_rgb = selected ? sel_rgb : kind_rgb;

  vtkProperty* faces = item.faces->GetProperty();
  faces->SetColor(kind_rgb.data());
  // Faint faces: the outline says where the box is, and the wall inside it (its displacement
  // colours) must stay readable.
  double face_opacity = 0.1;
  double width = 2.5;
  if (status == ReviewStatus::Confirmed) {
    face_opacity = 0.18;
    width = 4;
  } else if (status == ReviewStatus::Rejected) {
    face_opacity = 0.04;
    width = 1.5;
  }
  if (selected) {
    face_opacity = std::max(face_opacity, 0.14);
    width = 5;
  }
  faces->SetOpacity(face_opacity);
  vtkProperty* edges = item.edges->GetProperty();
  edges->SetColor(edge_rgb.data());
  edges->SetLineWidth(static_cast<float>(width));
  // The ghost looks faint by its colour, half way to the rock's, not by translucency: translucent
  // geometry in the overlay layer sends it through the order-independent translucency pass,
  // which then hides the 2D legend drawn in the same layer.
  vtkProperty* ghost = item.ghost->GetProperty();
  const auto rock = colours::unit(colours::kRock);
  const double keep = selected ? 0.75 : status == ReviewStatus::Rejected ? 0.3 : 0.55;
  double ghost_rgb[3];
  for (int k = 0; k < 3; ++k)
    ghost_rgb[k] = keep * edge_rgb[static_cast<std::size_t>(k)] +
                   (1 - keep) * rock[static_cast<std::size_t>(k)];
  ghost->SetColor(ghost_rgb);
  ghost->SetLineWidth(selected ? 2.5f : 1.5f);
  ghost->SetOpacity(1.0);

  vtkTextProperty* text = item.label->GetTextProperty();
  QString label = change.dismissed ? QStringLiteral("D%1").arg(-change.id)
                                   : QStringLiteral("#%1").arg(change.id);
  if (selected) {
    const double depth = -change.box.center.z();
    label = change.dismissed
                ? QCoreApplication::translate("sw::ui::ChangeBoxes", "D%1  %2, dismissed, %3 m")
                      .arg(-change.id)
                      .arg(kindName(change.kind))
                      .arg(depth, 0, 'f', 2)
                : QCoreApplication::translate("sw::ui::ChangeBoxes", "#%1  %2, %3, %4 m")
                      .arg(change.id)
                      .arg(kindName(change.kind), statusName(status))
                      .arg(depth, 0, 'f', 2);
    text->SetColor(0.05, 0.05, 0.05);
    text->SetBackgroundColor(sel_rgb.data());
    text->SetBackgroundOpacity(1.0);
    text->SetFontSize(15);
    text->SetBold(true);
  } else {
    if (status == ReviewStatus::Rejected)
      text->SetColor(0.1, 0.1, 0.1);  // dark on the light grey plate
    else
      text->SetColor(1, 1, 1);
    text->SetBackgroundColor(kind_rgb.data());
    text->SetBackgroundOpacity(1.0);
    text->SetFontSize(13);
    text->SetBold(status == ReviewStatus::Confirmed);
  }
  item.label->SetInput(label.toUtf8().constData());

  const int shown = m_visible ? 1 : 0;
  item.faces->SetVisibility(m_faces ? shown : 0);
  item.edges->SetVisibility(shown);
  item.ghost->SetVisibility(shown);
  item.label->SetVisibility(shown);
}

bool ChangeBoxes::setStatus(int id, ReviewStatus status) {
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    if (m_changes[i].id == id) {
      m_changes[i].status = status;
      style(i);
      return true;
    }
  return false;
}

void ChangeBoxes::select(int id) {
  if (find(id) == nullptr) id = 0;
  const int previous = m_selected;
  m_selected = id;
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    if (m_changes[i].id == previous || m_changes[i].id == id) style(i);
}

void ChangeBoxes::setVisible(bool visible) {
  m_visible = visible;
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    style(i);
}

void ChangeBoxes::setFacesVisible(bool visible) {
  m_faces = visible;
  for (const Item& item : m_items)
    item.faces->SetVisibility(m_visible && m_faces ? 1 : 0);
}

const ChangeBox* ChangeBoxes::find(int id) const {
  if (id == 0) return nullptr;
  for (const ChangeBox& c : m_changes)
    if (c.id == id) return &c;
  return nullptr;
}

Bounds3d ChangeBoxes::bounds() const {
  Bounds3d b;
  for (const ChangeBox& c : m_changes)
    for (const Eigen::Vector3d& p : boxCorners(sceneBox(c)))
      b.extend(p);
  return b;
}

std::vector<vtkProp*> ChangeBoxes::pickableProps() const {
  std::vector<vtkProp*> props;
  for (const Item& item : m_items)
    props.push_back(item.faces);
  return props;
}

int ChangeBoxes::idOf(vtkProp* prop) const {
  for (std::size_t i = 0; i < m_items.size(); ++i)
    if (m_items[i].faces.GetPointer() == prop) return m_changes[i].id;
  return 0;
}

}  // namespace sw::ui
