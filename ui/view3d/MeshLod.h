#pragma once
// Levels of detail of a shaft surface for the 3D view, built off the GUI thread from plain core
// data (no Qt, no VTK: DESIGN.md, VTK objects are touched only on the GUI thread).
//
// Why this design: the survey122 reference surface (122 m, 2 cm voxels) has 15.5 million
// triangles, and Mesa's llvmpipe on two cores draws about 6 million triangles per CPU second in a
// 1280x800 window (0.7 frames/s for the whole surface, bench/view3d). So the view keeps two levels,
// both cut into horizontal depth bands:
// - coarse: the whole surface decimated by vertex clustering with quadric error placement
//   (Lindstrom 2000, "Out-of-core simplification of large polygonal models"; the method of
//   vtkQuadricClustering, written here on our own arrays so it can run on a worker thread and
//   in one linear pass) to a triangle budget that llvmpipe redraws at >= 20 frames/s;
// - fine: the full-resolution triangles, taken from the mesh when a band is first shown (the
//   mesh is held, not copied: a kilometre of shaft has some 100 million triangles).
// The view shows the coarse bands while the camera moves. Once it stands still, the bands in view
// whose coarse level would show (a cluster spans more than a pixel from the camera) get full
// resolution, those at the slice's depth first, within a triangle budget
// (ShaftView::chooseLevelsOfDetail). Bands switch by visibility, so the GPU buffers of each band
// are uploaded once. Coarse and fine triangles are assigned to bands by their centroid, so each
// level alone covers the surface without cracks; where a fine band meets a coarse one the two
// outlines differ by at most half a cluster.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry/PointCloud.h"
#include "core/tsd/Mesh.h"

namespace sw::ui {

// One band of one level, in the arrays VTK takes: scene frame (world minus the scene offset,
// metres), unit normals into free space, optional per-point displacement (millimetres, NaN where
// the reference did not observe), triangles as vertex index triples (counter-clockwise seen from
// free space, like TriangleMesh).
struct MeshPart {
  std::vector<float> points;   // x y z per vertex
  std::vector<float> normals;  // x y z per vertex
  std::vector<float> displacement_mm;
  std::vector<std::int32_t> triangles;

  std::size_t vertexCount() const { return points.size() / 3; }
  std::size_t triangleCount() const { return triangles.size() / 3; }
  bool empty() const { return triangles.empty(); }
};

struct MeshLodConfig {
  // Subtracted from world coordinates (mine-grid eastings and northings do not fit a float).
  // Keep z at 0, so that scene z is world z and depth is -z.
  Eigen::Vector3d scene_offset = Eigen::Vector3d::Zero();
  // Triangles the coarse level aims at; the cluster size follows from the surface area
  // (about two triangles per cluster cell crossed by the wall).
  std::size_t coarse_triangles = 120'000;
  double min_cluster_m = 0.04;  // never finer than this (a few voxels)
  double band_height_m = 2.0;   // height of a depth band (metres)
};

struct MeshLod {
  Bounds3d bounds;  // scene frame, of all vertices
  // The same without stray bits: x and y between the 1st and 99th percentile of the coarse
  // vertices (a floating speck of noise must not make the slice plane or the ruler stand off).
  Bounds3d robust_bounds;
  double z_top = 0;  // scene z of the top of band 0 (metres)
  double band_height_m = 0;
  double cluster_m = 0;          // edge of a clustering cell used for the coarse level
  std::vector<MeshPart> coarse;  // one per band, band 0 at the top
  // Mean x, y of each band's vertices (scene frame): the shaft axis where the band holds a whole
  // ring of wall; NaN for an empty band.
  std::vector<Eigen::Vector2d> band_centre_xy;
  std::size_t coarse_triangles = 0, fine_triangles = 0;
  bool has_displacement = false;
  double seconds = 0;  // time to build (wall clock)

  std::size_t bandCount() const { return coarse.size(); }
  // The fine level of a band: the full-resolution triangles whose centroid lies in it, made from
  // the mesh on each call (the mesh is held, not copied). Safe to call from any thread.
  std::size_t fineTriangleCount(std::size_t band) const;
  MeshPart fineBand(std::size_t band) const;
  // The band holding a scene z, clamped to the bands.
  int bandAt(double z) const;
  // Scene z range of a band.
  double bandTop(int band) const { return z_top - band * band_height_m; }
  double bandBottom(int band) const { return z_top - (band + 1) * band_height_m; }

 private:
  friend MeshLod buildMeshLod(std::shared_ptr<const TriangleMesh>,
                              std::shared_ptr<const std::vector<float>>, const MeshLodConfig&);
  std::shared_ptr<const TriangleMesh> m_mesh;
  std::shared_ptr<const std::vector<float>> m_displacement;  // null without displacement
  // Added to a mesh vertex (relative to the mesh origin) to place it in the scene frame.
  Eigen::Vector3f m_mesh_to_scene = Eigen::Vector3f::Zero();
  std::vector<std::uint32_t> m_fine_order;  // the mesh's triangles by band (counting sort)
  std::vector<std::size_t> m_fine_start;    // band b's are m_fine_order[m_fine_start[b] ..]
};

// `displacement_m` is null, empty or holds one value per mesh vertex (metres, NaN unknown).
// The result holds on to both (the fine level is made from them). Throws std::invalid_argument
// when the sizes do not match or there is no mesh. An empty mesh gives an empty MeshLod.
MeshLod buildMeshLod(std::shared_ptr<const TriangleMesh> mesh,
                     std::shared_ptr<const std::vector<float>> displacement_m,
                     const MeshLodConfig& config = {});

}  // namespace sw::ui
