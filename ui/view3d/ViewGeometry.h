#pragma once
// Small geometry helpers of the 3D view: world (scene frame) to display pixels with a renderer's
// camera, and framing a box with a camera.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "core/change/Changes.h"
#include "core/geometry/PointCloud.h"

class vtkCamera;
class vtkRenderer;

namespace sw::ui {

// Projects scene points to display pixels of a renderer (VTK's convention: origin at the bottom
// left of the render window, device pixels). Captures the camera once; cheap per point.
class Projector {
 public:
  explicit Projector(vtkRenderer* renderer);
  // nullopt for a point behind the camera.
  std::optional<Eigen::Vector2d> toDisplay(const Eigen::Vector3d& p_scene) const;
  // Within the renderer's viewport, grown by `margin_px`.
  bool inViewport(const Eigen::Vector2d& display, double margin_px = 0) const;

 private:
  Eigen::Matrix4d m_world_to_ndc = Eigen::Matrix4d::Identity();
  Eigen::Vector2d m_origin = Eigen::Vector2d::Zero();  // viewport's lower left corner, pixels
  Eigen::Vector2d m_size = Eigen::Vector2d::Ones();    // viewport size, pixels
};

// The 8 corners of an oriented box.
std::array<Eigen::Vector3d, 8> boxCorners(const Box3& box);

// Places `camera` on the side `to_camera` (unit vector from the target towards the camera) of
// `focal`, with `view_up`, at the distance at which every point of `points` is inside the view
// with `margin` (0.1: 10 % on each side). The view angle and the viewport's aspect are the
// camera's and the renderer's. Returns the distance.
double frameCamera(vtkRenderer* renderer, const Eigen::Vector3d& focal,
                   const Eigen::Vector3d& to_camera, const Eigen::Vector3d& view_up,
                   const std::array<Eigen::Vector3d, 8>& points, double margin);

std::array<Eigen::Vector3d, 8> boundsCorners(const Bounds3d& b);

}  // namespace sw::ui
