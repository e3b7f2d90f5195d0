#include "ui/view3d/MeshLod.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace sw::ui {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

// A surface in the scene frame, as the band splitter takes it.
struct SceneSurface {
  std::span<const Eigen::Vector3f> points;
  std::span<const Eigen::Vector3f> normals;
  std::span<const float> displacement_mm;  // empty or one per point
  std::span<const Triangle> triangles;
};

int bandOf(double z, double z_top, double band_height, int band_count) {
  const int b = static_cast<int>(std::floor((z_top - z) / band_height));
  return std::clamp(b, 0, band_count - 1);
}

// The triangles of a surface sorted into depth bands by centroid (a counting sort, so each
// band keeps the surface's order): band b's are order[start[b]] .. order[start[b + 1] - 1].
struct BandOrder {
  std::vector<std::uint32_t> order;
  std::vector<std::size_t> start;
};
template <typename PointOf>
BandOrder sortIntoBands(std::span<const Triangle> triangles, PointOf point_of, double z_top,
                        double band_height, int band_count) {
  // The band of each triangle is found twice rather than stored: 4 bytes a triangle less.
  auto band_of = [&](const Triangle& tri) {
    const double z = (double{point_of(tri[0]).z()} + double{point_of(tri[1]).z()} +
                      double{point_of(tri[2]).z()}) /
                     3.0;
    return static_cast<std::size_t>(bandOf(z, z_top, band_height, band_count));
  };
  BandOrder out;
  out.start.assign(static_cast<std::size_t>(band_count) + 1, 0);
  for (const Triangle& tri : triangles)
    ++out.start[band_of(tri) + 1];
  for (std::size_t b = 1; b < out.start.size(); ++b)
    out.start[b] += out.start[b - 1];
  out.order.resize(triangles.size());
  std::vector<std::size_t> fill(out.start.begin(), out.start.end() - 1);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    out.order[fill[band_of(triangles[t])]++] = static_cast<std::uint32_t>(t);
  return out;
}

// One band with its own compact vertex arrays (a band's GPU buffer then holds only its own
// vertices), numbered in the order the band's triangles first use them. `vertex(v, p, n, d)`
// gives vertex v's point, normal and displacement (mm).
template <typename Vertex>
MeshPart compactBand(std::span<const Triangle> triangles, std::span<const std::uint32_t> band,
                     bool with_disp, Vertex vertex) {
  MeshPart part;
  part.triangles.reserve(3 * band.size());
  std::vector<std::uint32_t> touched;
  touched.reserve(band.size());
  // A band's vertices mostly come from a few runs of the mesh's blocks: a dense table over
  // their index range when it is not much larger than the band, else a hash map.
  std::uint32_t lo = std::numeric_limits<std::uint32_t>::max(), hi = 0;
  for (const std::uint32_t t : band)
    for (const std::uint32_t v : triangles[t]) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  auto number = [&](auto&& slot_of) {
    for (const std::uint32_t t : band)
      for (const std::uint32_t v : triangles[t]) {
        std::int32_t& slot = slot_of(v);
        if (slot < 0) {
          slot = static_cast<std::int32_t>(touched.size());
          touched.push_back(v);
        }
        part.triangles.push_back(slot);
      }
  };
  if (!band.empty() && std::size_t{hi - lo} < 8 * band.size()) {
    std::vector<std::int32_t> local(std::size_t{hi - lo} + 1, -1);
    number([&](std::uint32_t v) -> std::int32_t& { return local[v - lo]; });
  } else {
    std::unordered_map<std::uint32_t, std::int32_t> local;
    local.reserve(band.size());
    number(
        [&](std::uint32_t v) -> std::int32_t& { return local.try_emplace(v, -1).first->second; });
  }
  part.points.resize(3 * touched.size());
  part.normals.resize(3 * touched.size());
  if (with_disp) part.displacement_mm.resize(touched.size());
  for (std::size_t i = 0; i < touched.size(); ++i) {
    Eigen::Vector3f p, n;
    float d = 0;
    vertex(touched[i], &p, &n, &d);
    for (int a = 0; a < 3; ++a) {
      part.points[3 * i + static_cast<std::size_t>(a)] = p[a];
      part.normals[3 * i + static_cast<std::size_t>(a)] = n[a];
    }
    if (with_disp) part.displacement_mm[i] = d;
  }
  return part;
}

std::span<const std::uint32_t> bandTriangles(const BandOrder& o, std::size_t b) {
  return std::span<const std::uint32_t>(o.order).subspan(o.start[b], o.start[b + 1] - o.start[b]);
}

// Plane quadric of the triangles around a cluster (Garland and Heckbert 1997): the squared
// distance of x to the planes, area weighted, is x^T A x + 2 b^T x + c.
struct Quadric {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  void addPlane(const Eigen::Vector3d& n, double d, double weight) {
    a.noalias() += weight * n * n.transpose();
    b += weight * d * n;
  }
};

struct Cluster {
  Quadric q;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  double disp_sum = 0;
  std::uint32_t count = 0, disp_count = 0;
};

// The point minimising a cluster's quadric, searched near the members' mean: directions in which
// the quadric is flat (a plane has two, an edge one) keep the mean (Lindstrom 2000, section 4).
Eigen::Vector3f placeCluster(const Cluster& c, double cell) {
  const Eigen::Vector3d mean = c.sum / c.count;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c.q.a);
  const double lmax = eig.eigenvalues().maxCoeff();
  if (!(lmax > 0)) return mean.cast<float>();
  const Eigen::Vector3d r = -(c.q.a * mean + c.q.b);
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const double l = eig.eigenvalues()[k];
    if (l > 1e-3 * lmax) {
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      y += v * (v.dot(r) / l);
    }
  }
  // A point far outside its cell comes from an ill-conditioned quadric (a fold): keep the mean.
  if (!(y.norm() <= cell)) return mean.cast<float>();
  return (mean + y).cast<float>();
}

struct ClusteredSurface {
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<float> displacement_mm;
  std::vector<Triangle> triangles;
  double cell_m = 0;  // the cell size used
};

// Cells of edge c over a box of `size`, per axis and in all.
Eigen::Vector3i gridDims(const Eigen::Vector3d& size, double c) {
  return Eigen::Vector3i((size / c).array().floor().cast<int>() + 1);
}
double gridCells(const Eigen::Vector3d& size, double c) {
  return gridDims(size, c).cast<double>().prod();
}

// `point(v)` is vertex v in the scene frame, `disp_mm(v)` its displacement (NaN unknown); both
// are computed on the fly rather than copied, which for a long shaft is gigabytes.
template <typename PointOf, typename DispOf>
ClusteredSurface clusterVertices(std::size_t vertex_count, PointOf point,
                                 std::span<const Eigen::Vector3f> normals, bool with_disp,
                                 DispOf disp_mm, std::span<const Triangle> tris,
                                 const Bounds3d& box, double cell) {
  // A dense grid of cells over the bounds: a shaft is thin, so this stays small (survey122 at
  // 11 cm: about 4 million cells). Coarser cells when it would not.
  Eigen::Vector3d size = box.max - box.min;
  auto dims = [&](double c) { return gridDims(size, c); };
  while (gridCells(size, cell) > 64e6)
    cell *= 1.25;
  const Eigen::Vector3i d = dims(cell);
  std::vector<std::int32_t> cell_cluster(static_cast<std::size_t>(d.prod()), -1);
  std::vector<std::int32_t> vertex_cluster(vertex_count);
  std::vector<Cluster> clusters;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const Eigen::Vector3f pf = point(v);
    const Eigen::Vector3d p = pf.cast<double>();
    Eigen::Vector3i c = ((p - box.min) / cell).array().floor().cast<int>();
    c = c.cwiseMax(0).cwiseMin(d - Eigen::Vector3i::Ones());
    const std::size_t key = static_cast<std::size_t>(c.x()) +
                            static_cast<std::size_t>(d.x()) *
                                (static_cast<std::size_t>(c.y()) +
                                 static_cast<std::size_t>(d.y()) * static_cast<std::size_t>(c.z()));
    std::int32_t& id = cell_cluster[key];
    if (id < 0) {
      id = static_cast<std::int32_t>(clusters.size());
      clusters.emplace_back();
    }
    vertex_cluster[v] = id;
    Cluster& cl = clusters[static_cast<std::size_t>(id)];
    cl.sum += p;
    cl.normal += normals[v];
    ++cl.count;
    if (with_disp && !std::isnan(disp_mm(v))) {
      cl.disp_sum += static_cast<double>(disp_mm(v));
      ++cl.disp_count;
    }
  }

  std::vector<Triangle> out;
  out.reserve(tris.size() / 8);
  for (const Triangle& t : tris) {
    const Eigen::Vector3f q0 = point(t[0]), q1 = point(t[1]), q2 = point(t[2]);
    const Eigen::Vector3d p0 = q0.cast<double>();
    const Eigen::Vector3d e1 = q1.cast<double>() - p0;
    const Eigen::Vector3d e2 = q2.cast<double>() - p0;
    const Eigen::Vector3d cross = e1.cross(e2);
    const double twice_area = cross.norm();
    std::array<std::uint32_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[static_cast<std::size_t>(k)] =
          static_cast<std::uint32_t>(vertex_cluster[t[static_cast<std::size_t>(k)]]);
    if (twice_area > 0) {
      const Eigen::Vector3d n = cross / twice_area;
      const double dist = -n.dot(p0);
      for (const std::uint32_t id : c)
        clusters[id].q.addPlane(n, dist, 0.5 * twice_area);
    }
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    // Same cyclic order with the smallest index first, so duplicates compare equal.
    const auto first = std::min_element(c.begin(), c.end()) - c.begin();
    std::rotate(c.begin(), c.begin() + first, c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());

  ClusteredSurface s;
  s.points.resize(clusters.size());
  s.normals.resize(clusters.size());
  if (with_disp) s.displacement_mm.resize(clusters.size());
  tbb::parallel_for(std::size_t{0}, clusters.size(), [&](std::size_t i) {
    const Cluster& cl = clusters[i];
    s.points[i] = placeCluster(cl, cell);
    const float len = cl.normal.norm();
    s.normals[i] = len > 0 ? Eigen::Vector3f(cl.normal / len) : Eigen::Vector3f::UnitZ();
    if (with_disp)
      s.displacement_mm[i] = cl.disp_count > 0 ? static_cast<float>(cl.disp_sum / cl.disp_count)
                                               : std::numeric_limits<float>::quiet_NaN();
  });
  s.triangles = std::move(out);
  s.cell_m = cell;
  return s;
}

}  // namespace

int MeshLod::bandAt(double z) const {
  if (coarse.empty()) return 0;
  return bandOf(z, z_top, band_height_m, static_cast<int>(coarse.size()));
}

std::size_t MeshLod::fineTriangleCount(std::size_t band) const {
  return m_fine_start[band + 1] - m_fine_start[band];
}

MeshPart MeshLod::fineBand(std::size_t band) const {
  const std::span<const std::uint32_t> tris(m_fine_order.data() + m_fine_start[band],
                                            fineTriangleCount(band));
  const TriangleMesh& m = *m_mesh;
  const float* disp = m_displacement != nullptr ? m_displacement->data() : nullptr;
  return compactBand(m.triangles, tris, disp != nullptr,
                     [&](std::uint32_t v, Eigen::Vector3f* p, Eigen::Vector3f* n, float* d) {
                       *p = m.vertices[v] + m_mesh_to_scene;
                       *n = m.normals[v];
                       if (disp != nullptr) *d = disp[v] * 1000.0f;
                     });
}

MeshLod buildMeshLod(std::shared_ptr<const TriangleMesh> mesh_ptr,
                     std::shared_ptr<const std::vector<float>> displacement_m,
                     const MeshLodConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  if (mesh_ptr == nullptr) throw std::invalid_argument("no mesh to build levels of detail from");
  const TriangleMesh& mesh = *mesh_ptr;
  if (displacement_m != nullptr && displacement_m->empty()) displacement_m = nullptr;
  if (displacement_m != nullptr && displacement_m->size() != mesh.vertices.size())
    throw std::invalid_argument("displacement has " + std::to_string(displacement_m->size()) +
                                " values for " + std::to_string(mesh.vertices.size()) +
                                " mesh vertices");
  MeshLod lod;
  lod.band_height_m = config.band_height_m;
  lod.has_displacement = displacement_m != nullptr;
  lod.m_fine_start.assign(1, 0);
  if (mesh.empty()) {
    lod.has_displacement = false;
    return lod;
  }

  // Scene frame: the vertices are relative to the mesh origin; the scene is relative to the
  // configured offset. The difference is small (both near the shaft), so float keeps precision.
  lod.m_mesh_to_scene = (mesh.origin - config.scene_offset).cast<float>();
  for (const Eigen::Vector3f& v : mesh.vertices)
    lod.bounds.extend((v + lod.m_mesh_to_scene).cast<double>());

  // Bands on multiples of the band height, so their borders sit at round depths.
  const double h = config.band_height_m;
  lod.z_top = h * std::ceil(lod.bounds.max.z() / h);
  if (lod.z_top <= lod.bounds.max.z()) lod.z_top += h;
  const int bands = std::max(1, static_cast<int>(std::ceil((lod.z_top - lod.bounds.min.z()) / h)));

  // The fine level is the mesh itself, held and not copied: a band's compact arrays are made
  // when it is first shown (fineBand). A kilometre of shaft at 2 cm has some 100 million
  // triangles, and a copy of them all would double what the view holds.
  const std::span<const Triangle> tris(mesh.triangles);
  const Eigen::Vector3f shift = lod.m_mesh_to_scene;
  BandOrder fine = sortIntoBands(
      tris, [&](std::uint32_t v) -> Eigen::Vector3f { return mesh.vertices[v] + shift; }, lod.z_top,
      h, bands);
  lod.m_fine_order = std::move(fine.order);
  lod.m_fine_start = std::move(fine.start);
  lod.m_mesh = std::move(mesh_ptr);
  lod.m_displacement = std::move(displacement_m);
  lod.fine_triangles = mesh.triangles.size();

  lod.coarse.resize(static_cast<std::size_t>(bands));
  if (mesh.triangles.size() <= config.coarse_triangles) {
    // Small enough: no decimation, the coarse level is the fine one.
    tbb::parallel_for(std::size_t{0}, lod.coarse.size(),
                      [&](std::size_t b) { lod.coarse[b] = lod.fineBand(b); });
    lod.coarse_triangles = lod.fine_triangles;
  } else {
    const float* disp = lod.m_displacement != nullptr ? lod.m_displacement->data() : nullptr;
    // About 2.6 triangles per cell of the wall's area (two per clustered vertex, and a tilted
    // wall crosses more cells than its area says), measured on the simulated shafts.
    const double area = surfaceArea(mesh);
    const double cell = std::max(
        config.min_cluster_m, std::sqrt(2.6 * area / static_cast<double>(config.coarse_triangles)));
    const ClusteredSurface c = clusterVertices(
        mesh.vertices.size(),
        [&](std::size_t v) -> Eigen::Vector3f { return mesh.vertices[v] + shift; }, mesh.normals,
        disp != nullptr, [&](std::size_t v) { return disp[v] * 1000.0f; }, tris, lod.bounds, cell);
    lod.cluster_m = c.cell_m;
    const std::span<const Triangle> ctris(c.triangles);
    const BandOrder order = sortIntoBands(
        ctris, [&](std::uint32_t v) { return c.points[v]; }, lod.z_top, h, bands);
    const bool with_disp = !c.displacement_mm.empty();
    tbb::parallel_for(std::size_t{0}, lod.coarse.size(), [&](std::size_t b) {
      lod.coarse[b] =
          compactBand(ctris, bandTriangles(order, b), with_disp,
                      [&](std::uint32_t v, Eigen::Vector3f* p, Eigen::Vector3f* n, float* d) {
                        *p = c.points[v];
                        *n = c.normals[v];
                        if (with_disp) *d = c.displacement_mm[v];
                      });
    });
    lod.coarse_triangles = c.triangles.size();
  }
  lod.band_centre_xy.assign(static_cast<std::size_t>(bands),
                            Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t b = 0; b < lod.coarse.size(); ++b) {
    const MeshPart& part = lod.coarse[b];
    if (part.vertexCount() == 0) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < part.vertexCount(); ++i)
      sum += Eigen::Vector2d(part.points[3 * i], part.points[3 * i + 1]);
    lod.band_centre_xy[b] = sum / static_cast<double>(part.vertexCount());
  }
  {
    std::vector<float> xs, ys;
    for (const MeshPart& part : lod.coarse)
      for (std::size_t i = 0; i < part.vertexCount(); ++i) {
        xs.push_back(part.points[3 * i]);
        ys.push_back(part.points[3 * i + 1]);
      }
    auto quantile = [](std::vector<float>& v, double q) {
      const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
      std::nth_element(v.begin(), v.begin() + k, v.end());
      return static_cast<double>(v[static_cast<std::size_t>(k)]);
    };
    lod.robust_bounds = lod.bounds;
    if (xs.size() > 100) {
      lod.robust_bounds.min.x() = quantile(xs, 0.01);
      lod.robust_bounds.max.x() = quantile(xs, 0.99);
      lod.robust_bounds.min.y() = quantile(ys, 0.01);
      lod.robust_bounds.max.y() = quantile(ys, 0.99);
    }
  }
  lod.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return lod;
}

}  // namespace sw::ui
