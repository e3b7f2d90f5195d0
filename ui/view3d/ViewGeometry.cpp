#include "ui/view3d/ViewGeometry.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace sw::ui {

Projector::Projector(vtkRenderer* renderer) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = renderer->GetTiledAspectRatio();
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m_world_to_ndc(r, c) = m->GetElement(r, c);
  const int* size = renderer->GetSize();
  const int* origin = renderer->GetOrigin();
  m_origin = Eigen::Vector2d(origin[0], origin[1]);
  m_size = Eigen::Vector2d(std::max(1, size[0]), std::max(1, size[1]));
}

std::optional<Eigen::Vector2d> Projector::toDisplay(const Eigen::Vector3d& p) const {
  const Eigen::Vector4d h = m_world_to_ndc * p.homogeneous();
  if (!(h.w() > 1e-9)) return std::nullopt;
  const Eigen::Vector2d ndc = h.head<2>() / h.w();
  return m_origin + (ndc.array() + 1.0).matrix().cwiseProduct(0.5 * m_size);
}

bool Projector::inViewport(const Eigen::Vector2d& d, double margin) const {
  return d.x() >= m_origin.x() - margin && d.y() >= m_origin.y() - margin &&
         d.x() <= m_origin.x() + m_size.x() + margin && d.y() <= m_origin.y() + m_size.y() + margin;
}

std::array<Eigen::Vector3d, 8> boxCorners(const Box3& box) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d p = box.center;
    for (int a = 0; a < 3; ++a)
      p += (((k >> a) & 1) != 0 ? 0.5 : -0.5) * box.extent[a] * box.axes.row(a).transpose();
    corners[static_cast<std::size_t>(k)] = p;
  }
  return corners;
}

std::array<Eigen::Vector3d, 8> boundsCorners(const Bounds3d& b) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[static_cast<std::size_t>(k)] =
        Eigen::Vector3d(((k & 1) != 0 ? b.max : b.min).x(), ((k & 2) != 0 ? b.max : b.min).y(),
                        ((k & 4) != 0 ? b.max : b.min).z());
  return corners;
}

double frameCamera(vtkRenderer* renderer, const Eigen::Vector3d& focal,
                   const Eigen::Vector3d& to_camera, const Eigen::Vector3d& view_up,
                   const std::array<Eigen::Vector3d, 8>& points, double margin) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const Eigen::Vector3d back = to_camera.normalized();  // from the focal point to the camera
  // Camera axes: right, up (view up made orthogonal to the view direction), back.
  Eigen::Vector3d up = (view_up - view_up.dot(back) * back);
  if (up.norm() < 1e-9) up = back.unitOrthogonal();
  up.normalize();
  const Eigen::Vector3d right = up.cross(back);
  const double half_v = 0.5 * camera->GetViewAngle() * std::numbers::pi / 180.0;
  const double tan_v = std::tan(half_v) / (1.0 + 2.0 * margin);
  const double tan_h = tan_v * std::max(0.1, renderer->GetTiledAspectRatio());
  // A point p (relative to the focal point) is in view from distance D when
  // |p.up| <= (D - p.back) tan_v and |p.right| <= (D - p.back) tan_h.
  double distance = 0;
  for (const Eigen::Vector3d& corner : points) {
    const Eigen::Vector3d p = corner - focal;
    distance = std::max(distance, p.dot(back) + std::abs(p.dot(up)) / tan_v);
    distance = std::max(distance, p.dot(back) + std::abs(p.dot(right)) / tan_h);
  }
  distance = std::max(distance, 1e-3);
  const Eigen::Vector3d position = focal + distance * back;
  camera->SetFocalPoint(focal.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  return distance;
}

}  // namespace sw::ui
