// Mesh extraction (marching cubes), surface points and the mesh PLY writer, on volumes written
// voxel by voxel from analytic signed distances (a sphere, a shaft wall seen from inside, a
// tilted plane), so every figure has a known answer.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "core/cli/Commands.h"
#include "core/io/PointCloudIO.h"
#include "core/tsd/MarchingCubes.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

// ---- the case table --------------------------------------------------------------------------

bool negativeCorner(int c, int corner) {
  return ((c >> corner) & 1) != 0;
}

bool edgeOnFace(int e, int face) {
  const int a = face / 2;
  return mc::edgeAxis(e) != a && ((mc::edgeStart(e) >> a) & 1) == (face & 1);
}

Eigen::Vector3i cornerTwice(int c) {
  return Eigen::Vector3i(c & 1, (c >> 1) & 1, (c >> 2) & 1) * 2;
}
Eigen::Vector3i midpointTwice(int e) {
  return cornerTwice(mc::edgeStart(e)) + Eigen::Vector3i::Unit(mc::edgeAxis(e));
}

using DirectedEdge = std::pair<int, int>;  // cube edges of two triangle vertices

// Directed triangle edges of one case, counted.
std::map<DirectedEdge, int> directedEdges(const mc::CaseTriangles& t) {
  std::map<DirectedEdge, int> out;
  for (int i = 0; i < t.count; ++i)
    for (int k = 0; k < 3; ++k)
      ++out[{t.edges[i][k], t.edges[i][(k + 1) % 3]}];
  return out;
}

// Triangle edges used once in the cell: they lie on the cell's faces.
std::set<DirectedEdge> boundaryOnFace(const mc::CaseTriangles& t, int face) {
  std::set<DirectedEdge> out;
  const auto d = directedEdges(t);
  for (const auto& [e, n] : d)
    if (d.count({e.second, e.first}) == 0 && edgeOnFace(e.first, face) &&
        edgeOnFace(e.second, face))
      out.insert(e);
  return out;
}

TEST(MarchingCubesTable, EdgeAndFaceNumberingIsConsistent) {
  for (int e = 0; e < mc::kEdges; ++e) {
    EXPECT_EQ(mc::edgeStart(e) ^ mc::edgeEnd(e), 1 << mc::edgeAxis(e)) << e;
    EXPECT_EQ(mc::edgeBetween(mc::edgeStart(e), mc::edgeEnd(e)), e);
    EXPECT_EQ(mc::edgeBetween(mc::edgeEnd(e), mc::edgeStart(e)), e);
  }
  EXPECT_EQ(mc::edgeBetween(0, 3), -1);
  EXPECT_EQ(mc::edgeBetween(0, 7), -1);
  for (int f = 0; f < mc::kFaces; ++f) {
    std::set<int> corners;
    for (int k = 0; k < 4; ++k) {
      corners.insert(mc::faceCorner(f, k));
      EXPECT_GE(mc::edgeBetween(mc::faceCorner(f, k), mc::faceCorner(f, k + 1)), 0);
      EXPECT_EQ((mc::faceCorner(f, k) >> (f / 2)) & 1, f & 1);
    }
    EXPECT_EQ(corners.size(), 4u);
  }
}

// Exhaustive over the 256 cases: the polygons are closed and cover exactly the crossing edges,
// the triangles of a cell form an oriented surface whose rim lies on the faces, no fan diagonal
// lies on a face, the rim on every face matches the neighbouring cell's for all 16 choices of
// that cell's other corners, and every rim segment has free space on its left seen from
// outside (so the triangles are counter-clockwise seen from free space).
TEST(MarchingCubesTable, EveryCaseIsClosedMatchedAndOriented) {
  const auto& table = mc::caseTable();
  EXPECT_EQ(table[0].count, 0);
  EXPECT_EQ(table[255].count, 0);
  int most = 0, total = 0;
  for (int c = 0; c < mc::kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const mc::CaseTriangles& t = table[static_cast<std::size_t>(c)];
    ASSERT_LE(t.count, mc::kMaxTriangles);
    most = std::max<int>(most, t.count);
    total += t.count;

    std::set<int> crossing, used;
    for (int e = 0; e < mc::kEdges; ++e)
      if (negativeCorner(c, mc::edgeStart(e)) != negativeCorner(c, mc::edgeEnd(e)))
        crossing.insert(e);
    for (int i = 0; i < t.count; ++i) {
      const auto& tri = t.edges[static_cast<std::size_t>(i)];
      EXPECT_TRUE(tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]);
      for (int k = 0; k < 3; ++k)
        used.insert(tri[static_cast<std::size_t>(k)]);
    }
    EXPECT_EQ(used, crossing);

    // Oriented surface: a directed edge at most once; an interior edge once each way. A rim
    // edge lies on a face; an interior edge does not (it could meet a neighbour's diagonal).
    const auto d = directedEdges(t);
    std::map<int, int> rim_out, rim_in;
    for (const auto& [e, n] : d) {
      EXPECT_EQ(n, 1);
      const bool interior = d.count({e.second, e.first}) != 0;
      EXPECT_NE(interior, mc::edgesShareFace(e.first, e.second))
          << "edge " << e.first << "-" << e.second;
      if (!interior) {
        ++rim_out[e.first];
        ++rim_in[e.second];
      }
    }
    // Closed polygons: every vertex has one rim edge arriving and one leaving.
    for (int e : crossing) {
      EXPECT_EQ(rim_out[e], 1) << "edge " << e;
      EXPECT_EQ(rim_in[e], 1) << "edge " << e;
    }

    for (int f = 0; f < mc::kFaces; ++f) {
      const int a = f / 2;
      const std::set<DirectedEdge> rim = boundaryOnFace(t, f);
      // Orientation from the corner signs.
      int face_crossings = 0;
      for (int k = 0; k < 4; ++k)
        face_crossings +=
            negativeCorner(c, mc::faceCorner(f, k)) != negativeCorner(c, mc::faceCorner(f, k + 1));
      EXPECT_EQ(rim.size(), static_cast<std::size_t>(face_crossings / 2)) << "face " << f;
      const Eigen::Vector3i n = Eigen::Vector3i::Unit(a) * (2 * (f & 1) - 1);
      for (const auto& [ea, eb] : rim) {
        bool left_free = false, left_all_free = true;
        for (int k = 0; k < 4; ++k) {
          const int q = mc::faceCorner(f, k);
          const Eigen::Vector3i pa = midpointTwice(ea);
          const int side = (midpointTwice(eb) - pa).cross(cornerTwice(q) - pa).dot(n);
          ASSERT_NE(side, 0);
          if (side < 0) {
            EXPECT_TRUE(negativeCorner(c, q)) << "face " << f << " corner " << q;
          }
          if (side > 0) {
            left_free = left_free || !negativeCorner(c, q);
            left_all_free = left_all_free && !negativeCorner(c, q);
          }
        }
        EXPECT_TRUE(left_free) << "face " << f;
        if (face_crossings == 2) {
          EXPECT_TRUE(left_all_free) << "face " << f;
        }
      }
      // The neighbour across face f shares its four corners; its other four are free.
      auto across = [a](int e) {
        return mc::edgeBetween(mc::edgeStart(e) ^ (1 << a), mc::edgeEnd(e) ^ (1 << a));
      };
      int shared = 0;
      for (int corner = 0; corner < mc::kCorners; ++corner)
        if (((corner >> a) & 1) == (f & 1) && negativeCorner(c, corner))
          shared |= 1 << (corner ^ (1 << a));
      for (int other = 0; other < 16; ++other) {
        int nc = shared, bit = 0;
        for (int corner = 0; corner < mc::kCorners; ++corner)
          if (((corner >> a) & 1) == (f & 1) && ((other >> bit++) & 1) != 0) nc |= 1 << corner;
        std::set<DirectedEdge> mirrored;
        for (const auto& [ea, eb] : boundaryOnFace(table[static_cast<std::size_t>(nc)], f ^ 1))
          mirrored.insert({across(eb), across(ea)});
        EXPECT_EQ(mirrored, rim) << "face " << f << ", neighbour case " << nc;
      }
    }
  }
  EXPECT_LE(most, 5);  // the face rule never needs more than five triangles per cell
  EXPECT_GT(total, 600);
}

// The single-corner case, spelled out: a triangle facing away from the negative corner.
TEST(MarchingCubesTable, CornerCaseFacesAwayFromTheNegativeCorner) {
  const mc::CaseTriangles& t = mc::caseTable()[1];
  ASSERT_EQ(t.count, 1);
  Eigen::Vector3d p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = midpointTwice(t.edges[0][static_cast<std::size_t>(k)]).cast<double>();
  const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  EXPECT_NEAR(normal.dot(Eigen::Vector3d::Ones().normalized()), 1.0, 1e-12);
}

// ---- test volumes ----------------------------------------------------------------------------

using Sdf = std::function<double(const Eigen::Vector3d&)>;  // world metres, + in free space
using Region = std::function<bool(const Eigen::Vector3d&)>;
using ColorFn = std::function<std::array<std::uint8_t, 3>(const Eigen::Vector3d&)>;

std::int16_t quantise(double tsd) {
  return static_cast<std::int16_t>(std::lround(std::clamp(tsd, -1.0, 1.0) * double{Voxel::kScale}));
}

// Keeps each zero crossing strictly inside its edge (a voxel that quantises to exactly 0 would
// put the vertices of several edges on one point), so the reference comparison below can tell
// edges apart by their vertex position. Exact zeros have a test of their own.
std::int16_t quantiseAvoidingZero(double tsd) {
  const std::int16_t q = quantise(tsd);
  return q == 0 ? std::int16_t{1} : q;
}

VolumeConfig configFor(double voxel, bool color = false) {
  VolumeConfig c;
  c.voxel_size_m = voxel;
  c.truncation_m = 3 * voxel;
  c.free_space_m = 3 * voxel;
  c.color = color;
  return c;
}

struct VolumeSpec {
  VolumeConfig config;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Sdf sd;
  Eigen::Vector3d lo, hi;  // world box holding the band
  double band_voxels = 3;  // voxels with |sd| <= band are observed
  Region observed;         // further limits the observed voxels when set
  ColorFn color;
  bool allow_zero = false;  // store tsd 0 where it quantises to 0
};

// Writes the voxels block by block; blocks without an observed voxel are not allocated.
TsdVolume buildVolume(const VolumeSpec& s) {
  TsdVolume volume(s.config, s.origin);
  const double h = s.config.voxel_size_m, trunc = s.config.truncation_m;
  const Eigen::Vector3d o = volume.origin();
  const Eigen::Vector3i lo = ((s.lo - o) / h / kBlockSide).array().floor().cast<int>();
  const Eigen::Vector3i hi = ((s.hi - o) / h / kBlockSide).array().floor().cast<int>();
  for (int bz = lo.z(); bz <= hi.z(); ++bz)
    for (int by = lo.y(); by <= hi.y(); ++by)
      for (int bx = lo.x(); bx <= hi.x(); ++bx) {
        const BlockIndex b{bx, by, bz};
        VoxelBlock voxels{};
        ColorBlock colors{};
        bool any = false;
        for (int i = 0; i < kBlockVoxels; ++i) {
          const VoxelIndex v = voxelInBlock(b, i);
          const Eigen::Vector3d p = o + h * Eigen::Vector3d(v.x, v.y, v.z);
          const double sd = s.sd(p);
          if (std::abs(sd) > s.band_voxels * h || (s.observed && !s.observed(p))) continue;
          voxels[static_cast<std::size_t>(i)] = {
              s.allow_zero ? quantise(sd / trunc) : quantiseAvoidingZero(sd / trunc), 1};
          if (s.color) colors[static_cast<std::size_t>(i)] = s.color(p);
          any = true;
        }
        if (!any) continue;
        const std::uint32_t slot = volume.allocate(b);
        volume.block(slot) = voxels;
        if (s.color) *volume.color(slot) = colors;
      }
  return volume;
}

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
  double sd(const Eigen::Vector3d& p) const { return (p - centre).norm() - radius; }
  Eigen::Vector3d gradient(const Eigen::Vector3d& p) const { return (p - centre).normalized(); }
};

VolumeSpec sphereSpec(const Sphere& sphere, double voxel, const Eigen::Vector3d& origin) {
  VolumeSpec s;
  s.config = configFor(voxel);
  s.origin = origin;
  s.sd = [sphere](const Eigen::Vector3d& p) { return sphere.sd(p); };
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(sphere.radius + 5 * voxel);
  s.lo = sphere.centre - r;
  s.hi = sphere.centre + r;
  return s;
}

// A vertical shaft wall seen from inside: free space within `radius` of the axis, rock outside,
// observed between two heights.
struct ShaftWall {
  Eigen::Vector2d axis;
  double radius, z_lo, z_hi;
  double sd(const Eigen::Vector3d& p) const { return radius - (p.head<2>() - axis).norm(); }
  Eigen::Vector3d gradient(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d g = -(p.head<2>() - axis).normalized();
    return {g.x(), g.y(), 0.0};
  }
};

VolumeSpec wallSpec(const ShaftWall& wall, double voxel, const Eigen::Vector3d& origin) {
  VolumeSpec s;
  s.config = configFor(voxel);
  s.origin = origin;
  s.sd = [wall](const Eigen::Vector3d& p) { return wall.sd(p); };
  const double r = wall.radius + 5 * voxel;
  s.lo = Eigen::Vector3d(wall.axis.x() - r, wall.axis.y() - r, wall.z_lo);
  s.hi = Eigen::Vector3d(wall.axis.x() + r, wall.axis.y() + r, wall.z_hi);
  s.observed = [wall](const Eigen::Vector3d& p) {
    return p.z() >= wall.z_lo && p.z() <= wall.z_hi;
  };
  return s;
}

// ---- mesh checks -----------------------------------------------------------------------------

struct Topology {
  std::size_t edges = 0;              // undirected
  std::size_t boundary_edges = 0;     // used by one triangle
  std::size_t overused_edges = 0;     // used by more than two triangles
  std::size_t repeated_directed = 0;  // a directed edge used twice: inconsistent orientation
  std::size_t unused_vertices = 0;
  std::size_t bad_triangles = 0;                                  // repeated or out-of-range index
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;  // directed boundary edges
  long euler = 0;                                                 // V - E + F
};

Topology topology(const TriangleMesh& m) {
  Topology t;
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(m.triangles.size() * 3);
  std::vector<bool> used(m.vertices.size(), false);
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (const auto& tri : m.triangles) {
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
        std::max({tri[0], tri[1], tri[2]}) >= m.vertices.size()) {
      ++t.bad_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      used[tri[static_cast<std::size_t>(k)]] = true;
      if (++directed[key(tri[static_cast<std::size_t>(k)],
                         tri[static_cast<std::size_t>((k + 1) % 3)])] == 2)
        ++t.repeated_directed;
    }
  }
  for (const auto& [k, n] : directed) {
    const auto a = static_cast<std::uint32_t>(k >> 32), b = static_cast<std::uint32_t>(k);
    const auto rev = directed.find(key(b, a));
    const int total = n + (rev == directed.end() ? 0 : rev->second);
    if (rev == directed.end() || a < b) ++t.edges;
    if (total == 1) {
      ++t.boundary_edges;
      t.boundary.emplace_back(a, b);
    }
    if (total > 2 && (rev == directed.end() || a < b)) ++t.overused_edges;
  }
  t.unused_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
  t.euler = static_cast<long>(m.vertices.size()) - static_cast<long>(t.edges) +
            static_cast<long>(m.triangles.size());
  return t;
}

struct Accuracy {
  double mean_voxels = 0, max_voxels = 0;  // |distance to the analytic surface| / voxel size
  double mean_normal_dot = 0, min_normal_dot = 2;
};

template <typename Shape>
Accuracy accuracy(const std::vector<Eigen::Vector3f>& points,
                  const std::vector<Eigen::Vector3f>& normals, const Eigen::Vector3d& origin,
                  const Shape& shape, double voxel) {
  Accuracy a;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = origin + points[i].cast<double>();
    const double d = std::abs(shape.sd(p)) / voxel;
    a.mean_voxels += d;
    a.max_voxels = std::max(a.max_voxels, d);
    const double dot = normals[i].cast<double>().dot(shape.gradient(p));
    a.mean_normal_dot += dot;
    a.min_normal_dot = std::min(a.min_normal_dot, dot);
  }
  a.mean_voxels /= static_cast<double>(points.size());
  a.mean_normal_dot /= static_cast<double>(points.size());
  return a;
}

// The figures go into the test report (--gtest_output=xml) as properties.
void record(const Accuracy& a, const std::string& suffix = "") {
  ::testing::Test::RecordProperty("mean_abs_distance_voxels" + suffix,
                                  std::to_string(a.mean_voxels));
  ::testing::Test::RecordProperty("max_abs_distance_voxels" + suffix, std::to_string(a.max_voxels));
  ::testing::Test::RecordProperty("mean_normal_dot" + suffix, std::to_string(a.mean_normal_dot));
  ::testing::Test::RecordProperty("min_normal_dot" + suffix, std::to_string(a.min_normal_dot));
}

// Geometric normals of the triangles against the analytic gradient at their centroids: the
// fraction facing free space, among triangles with a non-negligible area.
template <typename Shape>
double fractionFacingFreeSpace(const TriangleMesh& m, const Shape& shape, double voxel) {
  std::size_t n = 0, good = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.absolute(t[0]), b = m.absolute(t[1]), c = m.absolute(t[2]);
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    if (cross.norm() < 1e-3 * voxel * voxel) continue;
    ++n;
    good += cross.dot(shape.gradient((a + b + c) / 3)) > 0;
  }
  return n == 0 ? 0.0 : static_cast<double>(good) / static_cast<double>(n);
}

// A cell-by-cell marching cubes written the obvious way (per-voxel lookups, a map from lattice
// edge to vertex) with the same table and the same vertex formula. The fast extractor must give
// the same triangles.
using EdgeKey = std::tuple<int, int, int, int>;  // start voxel, axis
using Position = std::tuple<float, float, float>;

struct ReferenceMesh {
  std::map<Position, EdgeKey> vertex_edge;
  std::multiset<std::tuple<EdgeKey, EdgeKey, EdgeKey>> triangles;  // rotated: smallest first
};

std::tuple<EdgeKey, EdgeKey, EdgeKey> canonical(EdgeKey a, EdgeKey b, EdgeKey c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

ReferenceMesh referenceMesh(const TsdVolume& volume) {
  ReferenceMesh ref;
  const float h = volume.voxelSize();
  for (const BlockIndex& b : volume.blockIndices())
    for (int i = 0; i < kBlockVoxels; ++i) {
      const VoxelIndex v = voxelInBlock(b, i);
      int c = 0;
      bool complete = true;
      for (int k = 0; k < 8; ++k) {
        const Voxel x = volume.voxel({v.x + (k & 1), v.y + ((k >> 1) & 1), v.z + ((k >> 2) & 1)});
        complete = complete && x.observed();
        c |= (x.tsd_q < 0 ? 1 : 0) << k;
      }
      if (!complete) continue;
      const mc::CaseTriangles& t = mc::caseTable()[static_cast<std::size_t>(c)];
      for (int j = 0; j < t.count; ++j) {
        EdgeKey keys[3];
        for (int k = 0; k < 3; ++k) {
          const int e = t.edges[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
          const int s = mc::edgeStart(e), axis = mc::edgeAxis(e);
          const int sx = v.x + (s & 1), sy = v.y + ((s >> 1) & 1), sz = v.z + ((s >> 2) & 1);
          const int dx = axis == 0, dy = axis == 1, dz = axis == 2;
          const float ta = volume.voxel({sx, sy, sz}).tsd();
          const float tb = volume.voxel({sx + dx, sy + dy, sz + dz}).tsd();
          const float u = ta / (ta - tb);
          const Eigen::Vector3f p =
              Eigen::Vector3f(static_cast<float>(sx) + u * static_cast<float>(dx),
                              static_cast<float>(sy) + u * static_cast<float>(dy),
                              static_cast<float>(sz) + u * static_cast<float>(dz)) *
              h;
          keys[k] = {sx, sy, sz, axis};
          ref.vertex_edge[{p.x(), p.y(), p.z()}] = keys[k];
        }
        ref.triangles.insert(canonical(keys[0], keys[1], keys[2]));
      }
    }
  return ref;
}

void expectSameAsReference(const TsdVolume& volume, const TriangleMesh& mesh) {
  const ReferenceMesh ref = referenceMesh(volume);
  ASSERT_EQ(mesh.vertices.size(), ref.vertex_edge.size());
  std::vector<EdgeKey> key_of(mesh.vertices.size());
  std::set<EdgeKey> seen;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto it =
        ref.vertex_edge.find({mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z()});
    ASSERT_NE(it, ref.vertex_edge.end()) << "vertex " << i << " is on no reference edge";
    key_of[i] = it->second;
    seen.insert(it->second);
  }
  EXPECT_EQ(seen.size(), mesh.vertices.size()) << "two vertices on one lattice edge";
  std::multiset<std::tuple<EdgeKey, EdgeKey, EdgeKey>> got;
  for (const auto& t : mesh.triangles)
    got.insert(canonical(key_of[t[0]], key_of[t[1]], key_of[t[2]]));
  EXPECT_EQ(got.size(), ref.triangles.size());
  EXPECT_TRUE(got == ref.triangles);
}

// ---- meshes ----------------------------------------------------------------------------------

struct SphereCase {
  double voxel, radius;
};

class SphereMesh : public ::testing::TestWithParam<SphereCase> {};

// Measured: |distance of each vertex to the analytic sphere| in voxels (mean and max), the
// vertex normal against the analytic gradient, and the topology of the whole mesh.
TEST_P(SphereMesh, VerticesLieOnTheSphereAndTheSurfaceIsClosed) {
  const auto [voxel, radius] = GetParam();
  const Eigen::Vector3d origin(100.0, -40.0, -350.0);
  const Sphere sphere{origin + Eigen::Vector3d(0.0131, -0.0077, 0.0213), radius};
  const TsdVolume volume = buildVolume(sphereSpec(sphere, voxel, origin));
  const TriangleMesh mesh = extractMesh(volume);

  const double area = 4 * M_PI * radius * radius;
  ASSERT_GT(mesh.triangles.size(), static_cast<std::size_t>(area / (voxel * voxel)));
  EXPECT_EQ(mesh.origin, volume.origin());
  EXPECT_TRUE(mesh.colors.empty());
  EXPECT_NEAR(surfaceArea(mesh), area, 0.02 * area);

  const Accuracy a = accuracy(mesh.vertices, mesh.normals, mesh.origin, sphere, voxel);
  record(a);
  EXPECT_LT(a.mean_voxels, 0.05);
  EXPECT_LT(a.max_voxels, 0.5);
  EXPECT_GT(a.mean_normal_dot, 0.99);
  EXPECT_GT(a.min_normal_dot, 0.9);
  for (const auto& n : mesh.normals)
    ASSERT_NEAR(n.norm(), 1.0f, 1e-5f);
  EXPECT_GT(fractionFacingFreeSpace(mesh, sphere, voxel), 0.999);

  // Watertight and consistently oriented; the sphere crosses many block borders.
  const Topology t = topology(mesh);
  EXPECT_EQ(t.bad_triangles, 0u);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.overused_edges, 0u);
  EXPECT_EQ(t.repeated_directed, 0u);
  EXPECT_EQ(t.unused_vertices, 0u);
  EXPECT_EQ(t.euler, 2);
  EXPECT_GT(volume.blockCount(), 50u);

  expectSameAsReference(volume, mesh);
}

INSTANTIATE_TEST_SUITE_P(VoxelSizes, SphereMesh,
                         ::testing::Values(SphereCase{0.02, 0.45}, SphereCase{0.05, 0.8},
                                           SphereCase{0.013, 0.17}),
                         [](const ::testing::TestParamInfo<SphereCase>& p) {
                           return "voxel" + std::to_string(std::lround(p.param.voxel * 1000)) +
                                  "mm_radius" + std::to_string(std::lround(p.param.radius * 1000)) +
                                  "mm";
                         });

TEST(ExtractMesh, ShaftWallFromInsideIsAnOpenTubeFacingTheAxis) {
  for (const double voxel : {0.02, 0.04}) {
    SCOPED_TRACE("voxel " + std::to_string(voxel));
    const ShaftWall wall{Eigen::Vector2d(0.37, -0.21), 1.2, -1.005, -0.295};
    const TsdVolume volume = buildVolume(wallSpec(wall, voxel, Eigen::Vector3d(0.5, 0.2, 0.0)));
    const TriangleMesh mesh = extractMesh(volume);
    ASSERT_GT(mesh.triangles.size(), 1000u);

    const Accuracy a = accuracy(mesh.vertices, mesh.normals, mesh.origin, wall, voxel);
    record(a, "_" + std::to_string(static_cast<int>(voxel * 1000)) + "mm");
    EXPECT_LT(a.mean_voxels, 0.05);
    EXPECT_LT(a.max_voxels, 0.5);
    EXPECT_GT(a.mean_normal_dot, 0.99);
    EXPECT_GT(fractionFacingFreeSpace(mesh, wall, voxel), 0.999);
    // The observed height, rounded to voxel layers, times the circumference.
    const double z_lo = std::ceil((wall.z_lo - volume.origin().z()) / voxel) * voxel;
    const double z_hi = std::floor((wall.z_hi - volume.origin().z()) / voxel) * voxel;
    EXPECT_NEAR(surfaceArea(mesh), 2 * M_PI * wall.radius * (z_hi - z_lo), 0.01 * 2 * M_PI);

    // Two rims, at the lowest and highest observed layers, and nothing open in between.
    const Topology t = topology(mesh);
    EXPECT_EQ(t.overused_edges, 0u);
    EXPECT_EQ(t.repeated_directed, 0u);
    EXPECT_GT(t.boundary_edges, 100u);
    EXPECT_EQ(t.euler, 0);  // an annulus
    const Bounds3d b = bounds(mesh);
    EXPECT_NEAR(b.min.z(), volume.origin().z() + z_lo, 1e-4);
    EXPECT_NEAR(b.max.z(), volume.origin().z() + z_hi, 1e-4);
    for (const auto& [u, v] : t.boundary)
      for (const std::uint32_t i : {u, v}) {
        const double z = mesh.absolute(i).z();
        ASSERT_TRUE(std::abs(z - b.min.z()) < 1e-4 || std::abs(z - b.max.z()) < 1e-4) << z;
      }
  }
}

TEST(ExtractMesh, TiltedPlaneHasNoSeamsAtBlockBorders) {
  const double voxel = 0.02;
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.5, 0.81).normalized();
  const Eigen::Vector3d point(0.05, 0.03, -0.02);
  VolumeSpec s;
  s.config = configFor(voxel);
  s.sd = [&](const Eigen::Vector3d& p) { return normal.dot(p - point); };
  s.lo = Eigen::Vector3d::Constant(-0.5);
  s.hi = Eigen::Vector3d::Constant(0.5);
  s.observed = [](const Eigen::Vector3d& p) { return p.cwiseAbs().maxCoeff() <= 0.45; };
  const TsdVolume volume = buildVolume(s);
  const TriangleMesh mesh = extractMesh(volume);
  ASSERT_GT(mesh.triangles.size(), 2000u);

  // A plane's distance is linear, so interpolation is exact up to the tsd quantisation.
  double worst = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    worst = std::max(worst, std::abs(s.sd(mesh.absolute(i))) / voxel);
  EXPECT_LT(worst, 1e-3);
  for (const auto& n : mesh.normals)
    ASSERT_GT(n.cast<double>().dot(normal), 0.9999);

  // The only rim is the edge of the observed box (voxel centres up to +-0.44 m).
  const Topology t = topology(mesh);
  EXPECT_EQ(t.overused_edges, 0u);
  EXPECT_EQ(t.repeated_directed, 0u);
  EXPECT_EQ(t.euler, 1);  // a disc
  ASSERT_GT(t.boundary_edges, 0u);
  for (const auto& [u, v] : t.boundary)
    for (const std::uint32_t i : {u, v})
      ASSERT_GT(mesh.absolute(i).cwiseAbs().maxCoeff(), 0.44 - 1e-4)
          << mesh.absolute(i).transpose();
  expectSameAsReference(volume, mesh);
}

// Voxels exactly on the surface (tsd 0, counted as free space) put the vertices of several edges
// on one point: triangles may have no area, but the mesh stays a closed, oriented surface.
TEST(ExtractMesh, VoxelsExactlyOnTheSurfaceKeepTheMeshManifold) {
  const double voxel = 0.02;
  VolumeSpec s;
  s.config = configFor(voxel);
  s.allow_zero = true;
  // x + y + z = 0 in voxel units passes through a voxel centre in every row.
  s.sd = [voxel](const Eigen::Vector3d& p) {
    return std::round(p.sum() / voxel) * voxel / std::sqrt(3.0);
  };
  s.lo = Eigen::Vector3d::Constant(-0.3);
  s.hi = Eigen::Vector3d::Constant(0.3);
  s.observed = [](const Eigen::Vector3d& p) { return p.cwiseAbs().maxCoeff() <= 0.25; };
  const TsdVolume volume = buildVolume(s);
  std::size_t zeros = 0;
  for (std::uint32_t slot = 0; slot < volume.blockCount(); ++slot)
    for (const Voxel& v : volume.block(slot))
      zeros += v.observed() && v.tsd_q == 0;
  ASSERT_GT(zeros, 400u);

  const TriangleMesh mesh = extractMesh(volume);
  ASSERT_GT(mesh.triangles.size(), 500u);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    ASSERT_LT(std::abs(mesh.absolute(i).sum()), 1e-5);  // on the plane
  const Eigen::Vector3d normal = Eigen::Vector3d::Ones().normalized();
  for (const auto& n : mesh.normals)
    ASSERT_GT(n.cast<double>().dot(normal), 0.999);
  const Topology t = topology(mesh);
  EXPECT_EQ(t.bad_triangles, 0u);
  EXPECT_EQ(t.overused_edges, 0u);
  EXPECT_EQ(t.repeated_directed, 0u);
  EXPECT_EQ(t.unused_vertices, 0u);
  EXPECT_EQ(t.euler, 1);
}

TEST(ExtractMesh, CellsWithAnUnobservedCornerGiveNoTriangles) {
  const double voxel = 0.02;
  const Sphere sphere{Eigen::Vector3d(0.0131, -0.0077, 0.0213), 0.45};
  TsdVolume volume = buildVolume(sphereSpec(sphere, voxel, Eigen::Vector3d::Zero()));
  const std::size_t full = extractMesh(volume).triangles.size();

  // Clear a 5^3 patch of voxels on the surface, centred on the block corner nearest to it.
  VoxelIndex c;
  double best = 1e9;
  for (const BlockIndex& b : volume.blockIndices()) {
    const VoxelIndex k = firstVoxel(b);
    const double d = std::abs(sphere.sd(volume.toWorld(volume.centre(k))));
    if (d < best) best = d, c = k;
  }
  const VoxelIndex lo{c.x - 2, c.y - 2, c.z - 2};
  const int side = 5;
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) {
        const VoxelIndex v{lo.x + x, lo.y + y, lo.z + z};
        const std::uint32_t slot = volume.findSlot(blockOf(v));
        if (slot != TsdVolume::kNoSlot)
          volume.block(slot)[static_cast<std::size_t>(offsetInBlock(v))] = Voxel{};
      }
  ASSERT_LT(std::abs(sphere.sd(volume.toWorld(volume.centre({lo.x + 2, lo.y + 2, lo.z + 2})))),
            3 * voxel);  // the patch does sit on the surface

  const TriangleMesh mesh = extractMesh(volume);
  EXPECT_LT(mesh.triangles.size(), full);
  // No vertex lies within a voxel of the patch: only edges between observed voxels carry one.
  const Eigen::Vector3d lo_m = Eigen::Vector3d(lo.x - 1, lo.y - 1, lo.z - 1) * voxel;
  const Eigen::Vector3d hi_m = Eigen::Vector3d(lo.x + side, lo.y + side, lo.z + side) * voxel;
  for (const auto& p : mesh.vertices) {
    const Eigen::Vector3d q = p.cast<double>();
    const bool inside =
        (q.array() > lo_m.array() + 1e-5).all() && (q.array() < hi_m.array() - 1e-5).all();
    ASSERT_FALSE(inside) << q.transpose();
  }
  // The hole has a rim, a single closed loop around the patch: the sphere becomes a disc.
  const Topology t = topology(mesh);
  ASSERT_GT(t.boundary_edges, 8u);
  EXPECT_EQ(t.overused_edges, 0u);
  EXPECT_EQ(t.repeated_directed, 0u);
  EXPECT_EQ(t.unused_vertices, 0u);
  EXPECT_EQ(t.euler, 1);
  std::map<std::uint32_t, int> out_degree, in_degree;
  for (const auto& [u, v] : t.boundary) {
    ++out_degree[u];
    ++in_degree[v];
    for (const std::uint32_t i : {u, v}) {
      const Eigen::Vector3d q = mesh.vertices[i].cast<double>();
      ASSERT_TRUE((q.array() > lo_m.array() - 1.5 * voxel).all() &&
                  (q.array() < hi_m.array() + 1.5 * voxel).all())
          << "rim vertex far from the patch: " << q.transpose();
    }
  }
  for (const auto& [v, n] : out_degree)
    EXPECT_EQ(n, 1);
  EXPECT_EQ(in_degree.size(), out_degree.size());
  expectSameAsReference(volume, mesh);
}

TEST(ExtractMesh, ColourIsInterpolatedAlongTheEdges) {
  const double voxel = 0.02;
  const Sphere sphere{Eigen::Vector3d(0.011, 0.004, -0.013), 0.3};
  VolumeSpec s = sphereSpec(sphere, voxel, Eigen::Vector3d::Zero());
  s.config.color = true;
  // Red ramps with x, green with y (both linear, so interpolation along an edge is exact up to
  // rounding); blue is constant.
  auto ramp = [](double v) { return static_cast<std::uint8_t>(std::lround(128 + 300 * v)); };
  s.color = [&](const Eigen::Vector3d& p) {
    return std::array<std::uint8_t, 3>{ramp(p.x()), ramp(p.y()), 77};
  };
  const TsdVolume volume = buildVolume(s);
  const TriangleMesh mesh = extractMesh(volume);
  ASSERT_EQ(mesh.colors.size(), mesh.vertices.size());
  ASSERT_GT(mesh.vertices.size(), 1000u);
  double worst = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.absolute(i);
    worst = std::max({worst, std::abs(mesh.colors[i][0] - (128 + 300 * p.x())),
                      std::abs(mesh.colors[i][1] - (128 + 300 * p.y()))});
    ASSERT_EQ(mesh.colors[i][2], 77);
  }
  EXPECT_LT(worst, 1.01);  // half a step from the voxels' rounding, half from the vertex's
}

TEST(ExtractMesh, EmptyOrSurfacelessVolumesGiveAnEmptyMesh) {
  TsdVolume empty(configFor(0.02));
  EXPECT_TRUE(extractMesh(empty).empty());
  EXPECT_TRUE(extractMesh(empty).vertices.empty());
  EXPECT_TRUE(extractSurfacePoints(empty).points.empty());

  // Observed free space only, and a lone rock block next to unobserved space.
  TsdVolume free_space(configFor(0.02));
  for (int b = 0; b < 3; ++b) {
    VoxelBlock& blk = free_space.block(free_space.allocate({b, 0, 0}));
    for (Voxel& v : blk)
      v = {quantise(b == 2 ? -1.0 : 1.0), 4};
  }
  // Block 2 is rock and touches block 1 (free): that border has a surface.
  EXPECT_FALSE(extractMesh(free_space).empty());
  free_space.block(free_space.findSlot({2, 0, 0})).fill(Voxel{});
  const TriangleMesh none = extractMesh(free_space);
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(none.vertices.empty());
  EXPECT_TRUE(extractSurfacePoints(free_space).points.empty());
}

// Records what extraction reports.
class RecordingProgress : public Progress {
 public:
  void update(std::string_view stage, double fraction) override {
    const std::lock_guard lock(mutex_);
    stages.emplace_back(stage);
    fractions.push_back(fraction);
  }
  bool isCancelRequested() const override { return cancel; }
  std::vector<std::string> stages;
  std::vector<double> fractions;
  bool cancel = false;

 private:
  std::mutex mutex_;
};

TEST(ExtractMesh, ReportsProgressAndHonoursCancel) {
  const Sphere sphere{Eigen::Vector3d::Zero(), 0.45};
  const TsdVolume volume = buildVolume(sphereSpec(sphere, 0.02, Eigen::Vector3d::Zero()));
  RecordingProgress progress;
  extractMesh(volume, progress);
  ASSERT_GE(progress.fractions.size(), 10u);
  EXPECT_EQ(progress.stages.front(), "extracting mesh");
  EXPECT_DOUBLE_EQ(progress.fractions.front(), 0.0);
  EXPECT_DOUBLE_EQ(*std::max_element(progress.fractions.begin(), progress.fractions.end()), 1.0);

  RecordingProgress cancelled;
  cancelled.cancel = true;
  EXPECT_THROW(extractMesh(volume, cancelled), Cancelled);
  EXPECT_THROW(extractSurfacePoints(volume, cancelled), Cancelled);
}

TEST(ExtractMesh, OutputDoesNotDependOnTheThreadCount) {
  const ShaftWall wall{Eigen::Vector2d(0.0, 0.0), 1.0, -0.605, 0.005};
  const TsdVolume volume = buildVolume(wallSpec(wall, 0.02, Eigen::Vector3d::Zero()));
  const TriangleMesh many = extractMesh(volume);
  const SurfacePoints many_points = extractSurfacePoints(volume);
  TriangleMesh one;
  SurfacePoints one_points;
  tbb::task_arena arena(1);
  arena.execute([&] {
    one = extractMesh(volume);
    one_points = extractSurfacePoints(volume);
  });
  ASSERT_GT(many.triangles.size(), 1000u);
  EXPECT_TRUE(one.vertices == many.vertices);
  EXPECT_TRUE(one.normals == many.normals);
  EXPECT_TRUE(one.triangles == many.triangles);
  EXPECT_TRUE(one_points.points == many_points.points);
  EXPECT_TRUE(one_points.normals == many_points.normals);
}

// ---- surface points --------------------------------------------------------------------------

// The crossings, voxel by voxel: observed neighbours along x, y or z of opposite sign.
std::size_t countCrossings(const TsdVolume& volume) {
  std::size_t n = 0;
  for (const BlockIndex& b : volume.blockIndices())
    for (int i = 0; i < kBlockVoxels; ++i) {
      const VoxelIndex v = voxelInBlock(b, i);
      const Voxel a = volume.voxel(v);
      if (!a.observed()) continue;
      for (const VoxelIndex& w : {VoxelIndex{v.x + 1, v.y, v.z}, VoxelIndex{v.x, v.y + 1, v.z},
                                  VoxelIndex{v.x, v.y, v.z + 1}}) {
        const Voxel c = volume.voxel(w);
        n += c.observed() && ((a.tsd_q < 0) != (c.tsd_q < 0));
      }
    }
  return n;
}

TEST(ExtractSurfacePoints, EveryCrossingLiesOnTheSurface) {
  const double voxel = 0.02;
  const Eigen::Vector3d origin(12.0, 7.0, -30.0);
  const Sphere sphere{origin + Eigen::Vector3d(0.0031, 0.0123, -0.0071), 0.4};
  const TsdVolume volume = buildVolume(sphereSpec(sphere, voxel, origin));
  const SurfacePoints sp = extractSurfacePoints(volume);
  EXPECT_EQ(sp.origin, volume.origin());
  ASSERT_EQ(sp.normals.size(), sp.points.size());

  const std::size_t expected = countCrossings(volume);
  EXPECT_EQ(sp.points.size(), expected);
  // With the band fully observed every crossing has a complete cell: the mesh's vertices.
  EXPECT_EQ(sp.points.size(), extractMesh(volume).vertices.size());

  const Accuracy a = accuracy(sp.points, sp.normals, sp.origin, sphere, voxel);
  record(a);
  EXPECT_LT(a.mean_voxels, 0.05);
  EXPECT_LT(a.max_voxels, 0.5);
  EXPECT_GT(a.mean_normal_dot, 0.99);
}

// A band of observations thinner than a cell: many crossings have no complete cell around them,
// so there are more surface points than mesh vertices, and still one per crossing.
TEST(ExtractSurfacePoints, NeedNoCompleteCell) {
  const double voxel = 0.02;
  const Sphere sphere{Eigen::Vector3d(0.0031, 0.0123, -0.0071), 0.4};
  VolumeSpec s = sphereSpec(sphere, voxel, Eigen::Vector3d::Zero());
  s.band_voxels = 0.7;
  const TsdVolume volume = buildVolume(s);
  const SurfacePoints sp = extractSurfacePoints(volume);
  const std::size_t expected = countCrossings(volume);
  EXPECT_EQ(sp.points.size(), expected);
  const TriangleMesh mesh = extractMesh(volume);
  EXPECT_LT(mesh.vertices.size(), expected * 9 / 10);
  // The mesh keeps only the crossings its complete cells use.
  EXPECT_EQ(topology(mesh).unused_vertices, 0u);
  const Accuracy a = accuracy(sp.points, sp.normals, sp.origin, sphere, voxel);
  EXPECT_LT(a.mean_voxels, 0.05);
  EXPECT_LT(a.max_voxels, 0.5);
  // In so thin a band most neighbours across the edge are unobserved and their gradient
  // component is unknown (0), so the normals are rougher (measured mean 0.90); still outwards.
  EXPECT_GT(a.mean_normal_dot, 0.85);
  EXPECT_GT(a.min_normal_dot, 0.0);
}

// The stretches are the whole extraction cut by height: for any range the points with z in it,
// in the same order, whatever the stretch height. A sphere's crossings at every height, with an
// origin that is not a multiple of a block.
TEST(SurfacePointStretches, ExtractIsTheWholeExtractionCutByHeight) {
  const double voxel = 0.02;
  const Eigen::Vector3d origin(3.0, -2.0, -101.37);
  const Sphere sphere{origin + Eigen::Vector3d(0.0031, 0.0123, -0.0071), 0.45};
  const TsdVolume volume = buildVolume(sphereSpec(sphere, voxel, origin));
  const SurfacePoints all = extractSurfacePoints(volume);
  ASSERT_GT(all.points.size(), 5000u);
  const SurfacePointStretches stretches(volume);
  auto cut = [&](double lo, double hi) {
    SurfacePoints out;
    for (std::size_t i = 0; i < all.points.size(); ++i) {
      const double z = all.origin.z() + static_cast<double>(all.points[i].z());
      if (z < lo || z > hi) continue;
      out.points.push_back(all.points[i]);
      out.normals.push_back(all.normals[i]);
    }
    return out;
  };
  double z_min = INFINITY, z_max = -INFINITY;
  for (const Eigen::Vector3f& p : all.points) {
    z_min = std::min(z_min, all.origin.z() + static_cast<double>(p.z()));
    z_max = std::max(z_max, all.origin.z() + static_cast<double>(p.z()));
  }
  EXPECT_LE(stretches.zMin(), z_min);
  EXPECT_GE(stretches.zMax(), z_max);
  EXPECT_LT(stretches.zMax() - stretches.zMin(), 2 * sphere.radius + 3 * 8 * voxel);
  // The lowest points lie on a block's lower face, so the bounds must allow for rounding.
  EXPECT_TRUE(stretches.extract(stretches.zMin(), stretches.zMax()).points == all.points);

  // Every stretch height, from one block layer to the whole, and ranges cut through voxels.
  std::size_t pieces = 0;
  for (const double height : {0.0, 0.05, 0.161, 0.5, 2.0}) {
    SCOPED_TRACE(height);
    const double step = std::max(height, 0.01);
    for (double lo = stretches.zMin() - 0.1; lo < stretches.zMax(); lo += step, ++pieces) {
      const SurfacePoints got = stretches.extract(lo, lo + height);
      const SurfacePoints want = cut(lo, lo + height);
      EXPECT_EQ(got.origin, all.origin);
      ASSERT_EQ(got.points.size(), want.points.size()) << lo;
      EXPECT_TRUE(got.points == want.points) << lo;
      EXPECT_TRUE(got.normals == want.normals) << lo;
    }
  }
  EXPECT_GT(pieces, 100u);
  const SurfacePoints whole = stretches.extract(-INFINITY, INFINITY);
  EXPECT_TRUE(whole.points == all.points);
  EXPECT_TRUE(whole.normals == all.normals);
  EXPECT_TRUE(stretches.extract(z_max + 0.001, z_max + 1).points.empty());
  EXPECT_TRUE(stretches.extract(0.3, 0.2).points.empty());  // an empty range
  EXPECT_THROW(stretches.extract(NAN, 0.0), std::invalid_argument);

  // Heights that hold about k blocks: at least k from where they start (unless the volume ends
  // first), at least one layer, shorter where the sphere's layers hold more blocks (its middle).
  auto blocksBetween = [&](double lo, double hi) {
    std::size_t n = 0;
    for (const BlockIndex& b : volume.blockIndices()) {
      const double bottom = volume.origin().z() + 8 * voxel * b.z;
      n += bottom + 8 * voxel > lo + 1e-9 && bottom < hi - 1e-9;
    }
    return n;
  };
  for (const std::size_t k : {std::size_t{1}, std::size_t{100}, std::size_t{1000}}) {
    SCOPED_TRACE(k);
    for (double z = stretches.zMin(); z < stretches.zMax(); z += 0.07) {
      const double up = stretches.heightAbove(z, k), down = stretches.heightBelow(z, k);
      EXPECT_GE(up, 8 * voxel - 1e-6);
      EXPECT_GE(down, 8 * voxel - 1e-6);
      EXPECT_GE(blocksBetween(z, z + up), std::min(k, blocksBetween(z, INFINITY))) << z;
      EXPECT_GE(blocksBetween(z - down, z), std::min(k, blocksBetween(-INFINITY, z))) << z;
    }
  }
  EXPECT_LT(stretches.heightAbove(sphere.centre.z(), 300),
            stretches.heightAbove(stretches.zMin(), 300));
  EXPECT_GE(stretches.heightAbove(stretches.zMin(), volume.blockCount()),
            stretches.zMax() - stretches.zMin() - voxel);

  RecordingProgress cancelled;
  cancelled.cancel = true;
  EXPECT_THROW(stretches.extract(-INFINITY, INFINITY, cancelled), Cancelled);

  const TsdVolume empty(configFor(voxel));
  const SurfacePointStretches none(empty);
  EXPECT_TRUE(none.extract(-INFINITY, INFINITY).points.empty());
  EXPECT_GT(none.zMin(), none.zMax());
}

// ---- PLY -------------------------------------------------------------------------------------

std::size_t headerLength(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  return end == std::string::npos ? 0 : end + 11;
}

TEST(WriteMeshPly, ReadsBackThroughThePointCloudReader) {
  const double voxel = 0.02;
  const Eigen::Vector3d origin(512300.0, 7012400.0, -350.0);  // mine-grid sized
  const Sphere sphere{origin + Eigen::Vector3d(0.013, 0.02, -0.007), 0.25};
  VolumeSpec s = sphereSpec(sphere, voxel, origin);
  s.config.color = true;
  s.color = [](const Eigen::Vector3d& p) {
    return std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(p.z() > -350 ? 200 : 20), 100, 7};
  };
  const TsdVolume volume = buildVolume(s);
  const TriangleMesh mesh = extractMesh(volume);
  ASSERT_GT(mesh.triangles.size(), 500u);
  test::TempDir tmp;

  for (const bool absolute : {true, false}) {
    SCOPED_TRACE(absolute ? "absolute" : "relative");
    const auto path = tmp / (absolute ? "abs.ply" : "rel.ply");
    MeshPlyOptions o;
    o.absolute_double = absolute;
    writeMeshPly(path, mesh, o);

    const std::string bytes = test::readFile(path);
    const std::size_t header = headerLength(bytes);
    ASSERT_GT(header, 0u);
    const std::string head = bytes.substr(0, header);
    EXPECT_NE(head.find("format binary_little_endian 1.0\n"), std::string::npos);
    EXPECT_NE(head.find("element vertex " + std::to_string(mesh.vertices.size()) + "\n"),
              std::string::npos);
    EXPECT_NE(head.find("element face " + std::to_string(mesh.triangles.size()) +
                        "\nproperty list uchar int vertex_indices\n"),
              std::string::npos);
    EXPECT_NE(head.find("property float nx\n"), std::string::npos);
    EXPECT_NE(head.find("property uchar red\n"), std::string::npos);
    EXPECT_EQ(head.find("comment origin") != std::string::npos, !absolute);
    const std::size_t vertex_bytes = (absolute ? 24 : 12) + 12 + 3;
    EXPECT_EQ(bytes.size(),
              header + mesh.vertices.size() * vertex_bytes + mesh.triangles.size() * 13);
    // The last triangle, as written.
    const std::size_t last = bytes.size() - 13;
    EXPECT_EQ(static_cast<int>(bytes[last]), 3);
    std::int32_t idx[3];
    std::memcpy(idx, bytes.data() + last + 1, sizeof idx);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(static_cast<std::uint32_t>(idx[k]),
                mesh.triangles.back()[static_cast<std::size_t>(k)]);

    const PointCloud cloud = readPointCloud(path);
    ASSERT_EQ(cloud.size(), mesh.vertices.size());
    ASSERT_TRUE(cloud.hasColor());
    double worst = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      worst = std::max(worst, (cloud.absolute(i) - mesh.absolute(i)).norm());
      ASSERT_EQ(cloud.rgb[i], mesh.colors[i]);
    }
    EXPECT_LT(worst, 1e-6);  // metres, 500 km from the grid origin
  }
}

TEST(WriteMeshPly, IsAtomicAndRefusesAnInconsistentMesh) {
  test::TempDir tmp;
  const auto path = tmp / "m.ply";
  test::writeFile(path, "old");
  TriangleMesh bad;
  bad.vertices = {Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY()};
  bad.normals.assign(3, Eigen::Vector3f::UnitZ());
  bad.triangles = {{0, 1, 3}};
  EXPECT_THROW(writeMeshPly(path, bad), std::invalid_argument);
  EXPECT_EQ(test::readFile(path), "old");
  bad.triangles = {{0, 1, 2}};
  writeMeshPly(path, bad);
  EXPECT_EQ(readPointCloud(path).size(), 3u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp.path()),
                          std::filesystem::directory_iterator()),
            1);
}

// ---- the mesh command ------------------------------------------------------------------------

TEST(MeshCommand, WritesTheMeshOfAVolumeFile) {
  test::TempDir tmp;
  const Sphere sphere{Eigen::Vector3d(0.01, 0.02, -5.0), 0.3};
  const TsdVolume volume = buildVolume(sphereSpec(sphere, 0.02, Eigen::Vector3d(0, 0, -5)));
  saveVolume(tmp / "sphere.swv", volume);
  const std::size_t vertices = extractMesh(volume).vertices.size();
  EXPECT_EQ(cli::runMesh({(tmp / "sphere.swv").string(), "--out", (tmp / "m.ply").string()},
                         NullProgress::instance()),
            0);
  const PointCloud cloud = readPointCloud(tmp / "m.ply");
  EXPECT_EQ(cloud.size(), vertices);
  EXPECT_NEAR(cloud.absolute(0).z(), -5.0, 0.35);  // absolute coordinates by default

  EXPECT_EQ(
      cli::runMesh({(tmp / "sphere.swv").string(), "--relative", "--out", (tmp / "r.ply").string()},
                   NullProgress::instance()),
      0);
  EXPECT_NE(test::readFile(tmp / "r.ply").find("comment origin"), std::string::npos);
  EXPECT_THROW(cli::runMesh({(tmp / "sphere.swv").string()}, NullProgress::instance()), UsageError);
}

TEST(MeshCommand, AVolumeWithoutSurfaceIsAFailureNamingIt) {
  test::TempDir tmp;
  TsdVolume volume(configFor(0.02));
  for (Voxel& v : volume.block(volume.allocate({0, 0, 0})))
    v = {quantise(1.0), 3};
  saveVolume(tmp / "free.swv", volume);
  try {
    cli::runMesh({(tmp / "free.swv").string(), "--out", (tmp / "m.ply").string()},
                 NullProgress::instance());
    FAIL() << "no error";
  } catch (const InputError&) {
    FAIL() << "the volume is intact; an empty surface is a failure, not bad input";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("free.swv has no surface to mesh"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("its 1 block holds 512 observed voxels"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "m.ply"));
}

}  // namespace
}  // namespace sw
