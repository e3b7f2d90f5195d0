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

// Cuts a surface into depth bands by triangle centroid, each band with its own compact vertex
// arrays (a band's GPU buffer then holds only its own vertices).
std::vector<MeshPart> splitIntoBands(const SceneSurface& s, double z_top, double band_height,
                                     int band_count) {
  // Counting sort of the triangles by band.
  std::vector<std::uint32_t> band_of(s.triangles.size());
  std::vector<std::size_t> start(static_cast<std::size_t>(band_count) + 1, 0);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& tri = s.triangles[t];
    const double z = (double{s.points[tri[0]].z()} + double{s.points[tri[1]].z()} +
                      double{s.points[tri[2]].z()}) /
                     3.0;
    band_of[t] = static_cast<std::uint32_t>(bandOf(z, z_top, band_height, band_count));
    ++start[band_of[t] + 1];
  }
  for (std::size_t b = 1; b < start.size(); ++b)
    start[b] += start[b - 1];
  std::vector<std::uint32_t> order(s.triangles.size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      order[fill[band_of[t]]++] = static_cast<std::uint32_t>(t);
  }

  std::vector<MeshPart> parts(static_cast<std::size_t>(band_count));
  const bool with_disp = !s.displacement_mm.empty();
  // Per thread: the band-local index of each surface vertex (-1: not in the band yet), reset
  // after each band through the list of vertices the band touched.
  tbb::enumerable_thread_specific<std::vector<std::int32_t>> remaps(
      [&] { return std::vector<std::int32_t>(s.points.size(), -1); });
  tbb::parallel_for(tbb::blocked_range<int>(0, band_count, 1), [&](const auto& range) {
    std::vector<std::int32_t>& local = remaps.local();
    for (int b = range.begin(); b != range.end(); ++b) {
      MeshPart& part = parts[static_cast<std::size_t>(b)];
      const std::size_t begin = start[static_cast<std::size_t>(b)];
      const std::size_t end = start[static_cast<std::size_t>(b) + 1];
      part.triangles.reserve(3 * (end - begin));
      std::vector<std::uint32_t> touched;
      touched.reserve(end - begin);
      for (std::size_t k = begin; k < end; ++k) {
        for (const std::uint32_t v : s.triangles[order[k]]) {
          if (local[v] < 0) {
            local[v] = static_cast<std::int32_t>(touched.size());
            touched.push_back(v);
          }
          part.triangles.push_back(local[v]);
        }
      }
      part.points.resize(3 * touched.size());
      part.normals.resize(3 * touched.size());
      if (with_disp) part.displacement_mm.resize(touched.size());
      for (std::size_t i = 0; i < touched.size(); ++i) {
        const std::uint32_t v = touched[i];
        for (int a = 0; a < 3; ++a) {
          part.points[3 * i + a] = s.points[v][a];
          part.normals[3 * i + a] = s.normals[v][a];
        }
        if (with_disp) part.displacement_mm[i] = s.displacement_mm[v];
        local[v] = -1;
      }
    }
  });
  return parts;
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

ClusteredSurface clusterVertices(const std::vector<Eigen::Vector3f>& pts,
                                 std::span<const Eigen::Vector3f> normals,
                                 const std::vector<float>& disp_mm, std::span<const Triangle> tris,
                                 const Bounds3d& box, double cell) {
  // A dense grid of cells over the bounds: a shaft is thin, so this stays small (survey122 at
  // 11 cm: about 4 million cells). Coarser cells when it would not.
  Eigen::Vector3d size = box.max - box.min;
  auto dims = [&](double c) { return Eigen::Vector3i((size / c).array().floor().cast<int>() + 1); };
  while (dims(cell).cast<double>().prod() > 64e6)
    cell *= 1.25;
  const Eigen::Vector3i d = dims(cell);
  std::vector<std::int32_t> cell_cluster(static_cast<std::size_t>(d.prod()), -1);
  std::vector<std::int32_t> vertex_cluster(pts.size());
  std::vector<Cluster> clusters;
  const bool with_disp = !disp_mm.empty();
  for (std::size_t v = 0; v < pts.size(); ++v) {
    const Eigen::Vector3d p = pts[v].cast<double>();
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
    if (with_disp && !std::isnan(disp_mm[v])) {
      cl.disp_sum += static_cast<double>(disp_mm[v]);
      ++cl.disp_count;
    }
  }

  std::vector<Triangle> out;
  out.reserve(tris.size() / 8);
  for (const Triangle& t : tris) {
    const Eigen::Vector3d p0 = pts[t[0]].cast<double>();
    const Eigen::Vector3d e1 = pts[t[1]].cast<double>() - p0;
    const Eigen::Vector3d e2 = pts[t[2]].cast<double>() - p0;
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
  if (fine.empty()) return 0;
  return bandOf(z, z_top, band_height_m, static_cast<int>(fine.size()));
}

MeshLod buildMeshLod(const TriangleMesh& mesh, std::span<const float> displacement_m,
                     const MeshLodConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!displacement_m.empty() && displacement_m.size() != mesh.vertices.size())
    throw std::invalid_argument("displacement has " + std::to_string(displacement_m.size()) +
                                " values for " + std::to_string(mesh.vertices.size()) +
                                " mesh vertices");
  MeshLod lod;
  lod.band_height_m = config.band_height_m;
  lod.has_displacement = !displacement_m.empty();
  if (mesh.empty()) return lod;

  // Scene frame: the vertices are relative to the mesh origin; the scene is relative to the
  // configured offset. The difference is small (both near the shaft), so float keeps precision.
  const Eigen::Vector3f shift = (mesh.origin - config.scene_offset).cast<float>();
  std::vector<Eigen::Vector3f> pts(mesh.vertices.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = mesh.vertices[i] + shift;
    lod.bounds.extend(pts[i].cast<double>());
  }
  std::vector<float> disp_mm(displacement_m.size());
  for (std::size_t i = 0; i < disp_mm.size(); ++i)
    disp_mm[i] = displacement_m[i] * 1000.0f;

  // Bands on multiples of the band height, so their borders sit at round depths.
  const double h = config.band_height_m;
  lod.z_top = h * std::ceil(lod.bounds.max.z() / h);
  if (lod.z_top <= lod.bounds.max.z()) lod.z_top += h;
  const int bands = std::max(1, static_cast<int>(std::ceil((lod.z_top - lod.bounds.min.z()) / h)));

  const std::span<const Triangle> tris(mesh.triangles);
  lod.fine = splitIntoBands({pts, mesh.normals, disp_mm, tris}, lod.z_top, h, bands);
  lod.fine_triangles = mesh.triangles.size();

  if (mesh.triangles.size() <= config.coarse_triangles) {
    lod.coarse = lod.fine;  // small enough: no decimation
    lod.coarse_triangles = lod.fine_triangles;
  } else {
    // About 2.6 triangles per cell of the wall's area (two per clustered vertex, and a tilted
    // wall crosses more cells than its area says), measured on the simulated shafts.
    const double area = surfaceArea(mesh);
    const double cell = std::max(
        config.min_cluster_m, std::sqrt(2.6 * area / static_cast<double>(config.coarse_triangles)));
    const ClusteredSurface c = clusterVertices(pts, mesh.normals, disp_mm, tris, lod.bounds, cell);
    lod.cluster_m = c.cell_m;
    lod.coarse =
        splitIntoBands({c.points, c.normals, c.displacement_mm, c.triangles}, lod.z_top, h, bands);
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
