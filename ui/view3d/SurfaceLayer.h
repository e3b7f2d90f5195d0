#pragma once
// One shaft surface in the 3D view (the reference or the current mesh): the actors of its depth
// bands at both levels of detail (MeshLod.h), switched by visibility. GUI thread only.

#include <vtkSmartPointer.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "ui/view3d/MeshLod.h"

class vtkActor;
class vtkLookupTable;
class vtkRenderer;

namespace sw::ui {

class SurfaceLayer {
 public:
  SurfaceLayer(vtkRenderer* renderer, vtkLookupTable* displacement_colours);
  ~SurfaceLayer();
  SurfaceLayer(const SurfaceLayer&) = delete;
  SurfaceLayer& operator=(const SurfaceLayer&) = delete;

  // Replaces the surface; the coarse bands become actors at once, the fine ones when first shown.
  void setLod(std::shared_ptr<const MeshLod> lod);
  void clear();
  const MeshLod* lod() const { return m_lod.get(); }
  bool empty() const { return m_lod == nullptr || m_lod->fine_triangles == 0; }

  void setVisible(bool visible);
  // Rock colour, or the displacement colour scale (when the LOD has displacement).
  void setDisplacementColouring(bool on);

  // While the camera moves: the coarse level everywhere.
  void showCoarse();
  // Full resolution in the bands where `fine[band]` is true, coarse elsewhere. Fine bands are
  // built when first shown and kept while their triangles stay within `keep_triangles`; beyond,
  // the longest unused ones are dropped (rebuilding one takes a few milliseconds).
  void showLevels(const std::vector<bool>& fine, std::size_t keep_triangles);
  // Every band at full resolution.
  void showFine();
  // Fine bands chosen but not built yet (they are built kFineTrianglesPerFrame at a time): call
  // the show function again after the next frame.
  bool hasPendingFine() const { return m_pending; }
  static constexpr std::size_t kFineTrianglesPerFrame = 150'000;
  // Triangles drawn with the current choice (when visible).
  std::size_t drawnTriangles() const;

 private:
  struct Band {
    vtkSmartPointer<vtkActor> coarse, fine;
    unsigned long last_used = 0;  // selection count when the fine actor was last shown
  };
  void apply();
  vtkSmartPointer<vtkActor> makeActor(const MeshPart& part) const;
  void applyAppearance(vtkActor* actor) const;
  bool singleLevel() const;

  vtkRenderer* m_renderer;
  vtkLookupTable* m_lut;
  std::shared_ptr<const MeshLod> m_lod;
  std::vector<Band> m_bands;
  bool m_visible = true;
  bool m_displacement = false;
  std::vector<bool> m_fine;  // per band: full resolution shown
  bool m_pending = false;
  unsigned long m_selections = 0;
};

}  // namespace sw::ui
