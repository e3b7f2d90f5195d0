// Marching cubes over the sparse blocks, and the mesh PLY writer.
//
// Two passes over the blocks. The first finds, from bit masks of the voxels, the crossing edges
// each block owns that some complete cell uses, and counts its surface cells' triangles. A prefix
// sum then fixes where each block's vertices and triangles go, and the second pass writes them
// there directly. A triangle's vertex on an edge owned by a neighbour block is found from that
// block's edge masks: its index is the block's first vertex plus the edge's rank among the
// block's crossing edges. So vertices are shared across block borders without a hash map and the
// output does not depend on the order in which threads finish.
#include "core/tsd/Mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/tsd/MarchingCubes.h"
#include "core/tsd/MarchingCubesLattice.h"
#include "core/util/FileIO.h"

namespace sw {
namespace {

struct BlockPlan {
  mc::EdgeBits edges;  // crossing edges owned by the block that the mesh uses
  mc::EdgeRanks ranks;
  mc::Neighbourhood::Slots neighbours;
  std::array<std::uint64_t, kBlockSide> cells{};  // surface cells (mc::surfaceCells)
  std::uint32_t vertex_count = 0;
  std::uint32_t triangle_count = 0;
};

// Offsets of each block's first element; the last entry is the total. Throws when the total does
// not fit the mesh's 32-bit indices.
std::vector<std::uint32_t> prefixSum(const std::vector<BlockPlan>& plans,
                                     std::uint32_t BlockPlan::*count, const char* what) {
  std::vector<std::uint32_t> first(plans.size() + 1);
  std::uint64_t n = 0;
  for (std::size_t s = 0; s < plans.size(); ++s) {
    first[s] = static_cast<std::uint32_t>(n);
    n += plans[s].*count;
    if (n > std::numeric_limits<std::uint32_t>::max())
      throw std::runtime_error(std::string("mesh too large: more than 2^32 ") + what);
  }
  first.back() = static_cast<std::uint32_t>(n);
  return first;
}

// The vertex table's edge position relative to a cell: start corner and axis.
struct CellEdge {
  int dx, dy, dz, axis;
};
constexpr std::array<CellEdge, mc::kEdges> kCellEdges = [] {
  std::array<CellEdge, mc::kEdges> t{};
  for (int e = 0; e < mc::kEdges; ++e) {
    const int c = mc::edgeStart(e);
    t[static_cast<std::size_t>(e)] = {c & 1, (c >> 1) & 1, (c >> 2) & 1, mc::edgeAxis(e)};
  }
  return t;
}();

template <typename T>
void putLittle(std::vector<char>& buf, T v) {
  if constexpr (std::endian::native == std::endian::big) {
    auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(v);
    std::reverse(bytes.begin(), bytes.end());
    buf.insert(buf.end(), bytes.begin(), bytes.end());
  } else {
    const auto* p = reinterpret_cast<const char*>(&v);
    buf.insert(buf.end(), p, p + sizeof(T));
  }
}

}  // namespace

TriangleMesh extractMesh(const TsdVolume& volume, Progress& progress) {
  TriangleMesh mesh;
  mesh.origin = volume.origin();
  const std::size_t n = volume.blockCount();
  if (n == 0) return mesh;
  const auto& table = mc::caseTable();
  ProgressCounter counter(progress, "extracting mesh", 3 * n);

  const std::vector<mc::BlockBits> bits = mc::computeBlockBits(volume);
  counter.add(n);

  std::vector<BlockPlan> plans;
  mc::resizeForOutput(plans, n);
  mc::forEachBlock(n, progress, counter, [&](std::uint32_t slot) {
    mc::Neighbourhood nb;
    if (!nb.loadForward(volume, slot, bits)) return;
    nb.loadRest(volume);
    mc::PaddedBits padded;
    padded.fill(nb, bits);
    BlockPlan& plan = plans[slot];
    plan.neighbours = nb.slots();
    plan.edges = mc::crossingEdges(padded, true);
    plan.ranks = mc::EdgeRanks(plan.edges);
    plan.vertex_count = plan.edges.count();
    plan.cells = mc::surfaceCells(padded);
    for (int z = 0; z < kBlockSide; ++z)
      for (std::uint64_t m = plan.cells[static_cast<std::size_t>(z)]; m != 0; m &= m - 1) {
        const int i = std::countr_zero(m);
        plan.triangle_count +=
            table[static_cast<std::size_t>(mc::cellCase(padded, i & 7, i >> 3, z))].count;
      }
  });

  const std::vector<std::uint32_t> first_vertex =
      prefixSum(plans, &BlockPlan::vertex_count, "vertices");
  const std::vector<std::uint32_t> first_triangle =
      prefixSum(plans, &BlockPlan::triangle_count, "triangles");
  const bool with_color = volume.color(0) != nullptr;
  mc::resizeForOutput(mesh.vertices, first_vertex.back());
  mc::resizeForOutput(mesh.normals, first_vertex.back());
  if (with_color) mc::resizeForOutput(mesh.colors, first_vertex.back());
  mc::resizeForOutput(mesh.triangles, first_triangle.back());

  const float voxel_size = volume.voxelSize();
  mc::forEachBlock(n, progress, counter, [&](std::uint32_t slot) {
    const BlockPlan& plan = plans[slot];
    if (plan.vertex_count == 0 && plan.triangle_count == 0) return;
    mc::Neighbourhood nb;
    nb.load(volume, slot, plan.neighbours);

    // Global index of each vertex on an edge the block owns: entry (z * 8 + y) * 8 + x, axis.
    // Only entries of the block's crossing edges are written, and only those are read.
    std::array<std::array<std::uint32_t, 3>, kBlockVoxels> own;
    std::uint32_t v = first_vertex[slot];
    mc::forEachEdgeVertex(nb, plan.edges, voxel_size,
                          [&](int axis, int x, int y, int z, const mc::EdgeVertex& ev) {
                            mesh.vertices[v] = ev.position;
                            mesh.normals[v] = ev.normal;
                            if (with_color) mesh.colors[v] = ev.color;
                            own[static_cast<std::size_t>(x + kBlockSide * (y + kBlockSide * z))]
                               [static_cast<std::size_t>(axis)] = v++;
                          });

    mc::PaddedBits padded;
    padded.fill(nb, bits, true);
    // The global index of the vertex on a cell's edge: from `own`, or for an edge starting in a
    // +x/+y/+z neighbour from that block's masks.
    auto vertexOf = [&](int x, int y, int z, int e) {
      const CellEdge& ce = kCellEdges[static_cast<std::size_t>(e)];
      const int sx = x + ce.dx, sy = y + ce.dy, sz = z + ce.dz;
      if ((sx | sy | sz) < kBlockSide)
        return own[static_cast<std::size_t>(sx + kBlockSide * (sy + kBlockSide * sz))]
                  [static_cast<std::size_t>(ce.axis)];
      const std::uint32_t owner =
          nb.slot(mc::neighbourIndex(sx >> kBlockShift, sy >> kBlockShift, sz >> kBlockShift));
      const BlockPlan& op = plans[owner];
      const auto k = static_cast<std::size_t>(ce.axis * kBlockSide + (sz & (kBlockSide - 1)));
      const int bit = (sx & (kBlockSide - 1)) + kBlockSide * (sy & (kBlockSide - 1));
      const std::uint64_t m = op.edges.bits[k];
      if (((m >> bit) & 1) == 0) throw std::logic_error("mesh: cell edge without a vertex");
      return first_vertex[owner] + op.ranks.before[k] +
             static_cast<std::uint32_t>(std::popcount(m & ((std::uint64_t{1} << bit) - 1)));
    };
    std::size_t t = first_triangle[slot];
    for (int z = 0; z < kBlockSide; ++z)
      for (std::uint64_t m = plan.cells[static_cast<std::size_t>(z)]; m != 0; m &= m - 1) {
        const int i = std::countr_zero(m), x = i & 7, y = i >> 3;
        const mc::CaseTriangles& c = table[static_cast<std::size_t>(mc::cellCase(padded, x, y, z))];
        for (std::size_t j = 0; j < c.count; ++j)
          mesh.triangles[t++] = {vertexOf(x, y, z, c.edges[j][0]), vertexOf(x, y, z, c.edges[j][1]),
                                 vertexOf(x, y, z, c.edges[j][2])};
      }
  });
  return mesh;
}

double surfaceArea(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    area += 0.5 * (mesh.vertices[t[1]].cast<double>() - a)
                      .cross(mesh.vertices[t[2]].cast<double>() - a)
                      .norm();
  }
  return area;
}

Bounds3d bounds(const TriangleMesh& mesh) {
  Bounds3d b;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    b.extend(mesh.absolute(i));
  return b;
}

void writeMeshPly(const std::filesystem::path& path, const TriangleMesh& mesh,
                  const MeshPlyOptions& options) {
  if (mesh.vertices.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::runtime_error("mesh has " + std::to_string(mesh.vertices.size()) +
                             " vertices; PLY int indices reach only 2^31 - 1");
  if (mesh.normals.size() != mesh.vertices.size() ||
      (!mesh.colors.empty() && mesh.colors.size() != mesh.vertices.size()))
    throw std::invalid_argument("mesh normals or colours do not match its vertices");
  const bool has_rgb = !mesh.colors.empty();
  const bool abs = options.absolute_double;
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\ncomment written by ShaftWatch "
        << SHAFTWATCH_VERSION << "\n";
    if (!abs) {
      char line[160];
      std::snprintf(line, sizeof line, "comment origin %.17g %.17g %.17g\n", mesh.origin.x(),
                    mesh.origin.y(), mesh.origin.z());
      out << line;
    }
    const char* coord = abs ? "double" : "float";
    out << "element vertex " << mesh.vertices.size() << "\n"
        << "property " << coord << " x\nproperty " << coord << " y\nproperty " << coord << " z\n"
        << "property float nx\nproperty float ny\nproperty float nz\n";
    if (has_rgb) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out << "element face " << mesh.triangles.size() << "\n"
        << "property list uchar int vertex_indices\nend_header\n";

    std::vector<char> buf;
    constexpr std::size_t kChunk = 1 << 16;
    auto flush = [&] {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    };
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      if (abs) {
        const Eigen::Vector3d p = mesh.absolute(i);
        for (int k = 0; k < 3; ++k)
          putLittle(buf, p[k]);
      } else {
        for (int k = 0; k < 3; ++k)
          putLittle(buf, mesh.vertices[i][k]);
      }
      for (int k = 0; k < 3; ++k)
        putLittle(buf, mesh.normals[i][k]);
      if (has_rgb) buf.insert(buf.end(), mesh.colors[i].begin(), mesh.colors[i].end());
      if ((i + 1) % kChunk == 0) flush();
    }
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      buf.push_back(3);
      for (std::uint32_t idx : mesh.triangles[i]) {
        if (idx >= mesh.vertices.size())
          throw std::invalid_argument("triangle " + std::to_string(i) + " refers to vertex " +
                                      std::to_string(idx) + " of " +
                                      std::to_string(mesh.vertices.size()));
        putLittle(buf, static_cast<std::int32_t>(idx));
      }
      if ((i + 1) % kChunk == 0) flush();
    }
    flush();
  });
}

}  // namespace sw
