#pragma once
// The detected changes in the 3D view: one oriented box per change, drawn as translucent faces
// and an outline, coloured by kind (the 2D pictures' kind colours, ViewColours.h) and styled by
// review status: pending in the kind colour, confirmed bolder and more opaque, rejected thin,
// dashed and grey (as are dismissed changes). The selected box has a thick yellow outline and a
// label with its id, kind, status and depth; the others are labelled with their id. Outlines and
// labels are repeated in the overlay renderer, faintly, so a box behind the wall still shows where
// it is. GUI thread.

#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <vector>

#include "core/change/Changes.h"
#include "core/change/Review.h"
#include "core/geometry/PointCloud.h"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkProp;
class vtkRenderer;

namespace sw::ui {

// A change as the 3D view shows it. `box` is in the world frame (the reference campaign's).
// A change that the check against the campaigns' points dismissed is drawn grey and dashed
// whatever its status, with minus its number in changes.json's "dismissed" as its id, so that
// the ids of both kinds stay distinct.
struct ChangeBox {
  int id = 0;
  ChangeKind kind = ChangeKind::Gain;
  ReviewStatus status = ReviewStatus::Pending;
  Box3 box;
  bool dismissed = false;
};

class ChangeBoxes {
 public:
  ChangeBoxes(vtkRenderer* scene, vtkRenderer* overlay);
  ~ChangeBoxes();
  ChangeBoxes(const ChangeBoxes&) = delete;
  ChangeBoxes& operator=(const ChangeBoxes&) = delete;

  // World minus scene offset gives the scene frame the actors live in. Rebuilds the boxes.
  void setSceneOffset(const Eigen::Vector3d& offset);
  void setChanges(std::vector<ChangeBox> changes);
  // False when there is no change with that id.
  bool setStatus(int id, ReviewStatus status);
  // 0 (or an unknown id) selects none.
  void select(int id);
  int selected() const { return m_selected; }
  void setVisible(bool visible);
  // The translucent faces (the outlines stay). Hidden while the camera moves: translucent
  // geometry costs an order-independent translucency pass over the whole frame, ~13 ms on
  // llvmpipe at 1280x800.
  void setFacesVisible(bool visible);

  const std::vector<ChangeBox>& changes() const { return m_changes; }
  const ChangeBox* find(int id) const;
  // The box in the scene frame.
  Box3 sceneBox(const ChangeBox& change) const;
  // Scene-frame bounds of all boxes (empty without changes).
  Bounds3d bounds() const;
  // The actors a picker may hit (the faces), and the change a picked actor belongs to (0: none).
  std::vector<vtkProp*> pickableProps() const;
  int idOf(vtkProp* prop) const;

 private:
  struct Item {
    vtkSmartPointer<vtkActor> faces, edges, ghost;
    vtkSmartPointer<vtkBillboardTextActor3D> label;
  };
  void rebuild();
  void build(std::size_t index);
  void style(std::size_t index);
  void removeAll();

  vtkRenderer* m_scene;
  vtkRenderer* m_overlay;
  Eigen::Vector3d m_offset = Eigen::Vector3d::Zero();
  std::vector<ChangeBox> m_changes;
  std::vector<Item> m_items;
  int m_selected = 0;
  bool m_visible = true;
  bool m_faces = true;
};

}  // namespace sw::ui
