#include "core/tsd/MarchingCubes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace sw::mc {
namespace {

bool negative(int case_index, int corner) {
  return ((case_index >> corner) & 1) != 0;
}

// Corner and edge-midpoint positions in half voxels, so that all geometry here is integral.
Eigen::Vector3i cornerTwice(int c) {
  return Eigen::Vector3i(c & 1, (c >> 1) & 1, (c >> 2) & 1) * 2;
}
Eigen::Vector3i midpointTwice(int e) {
  return cornerTwice(edgeStart(e)) + Eigen::Vector3i::Unit(edgeAxis(e));
}

int sharedCorner(int edge_a, int edge_b) {
  for (int c : {edgeStart(edge_a), edgeEnd(edge_a)})
    if (c == edgeStart(edge_b) || c == edgeEnd(edge_b)) return c;
  return -1;
}

// Directs a -> b on `face` so that free space lies to its left seen from outside: `ref` is a face
// corner off the segment's line whose side is known (behind the surface or not).
Segment directed(int face, int a, int b, int ref, bool ref_negative) {
  const Eigen::Vector3i n = Eigen::Vector3i::Unit(face / 2) * (2 * (face & 1) - 1);
  const Eigen::Vector3i pa = midpointTwice(a);
  const int left = (midpointTwice(b) - pa).cross(cornerTwice(ref) - pa).dot(n);
  const bool ref_left = left > 0;
  return ref_left != ref_negative ? Segment{a, b} : Segment{b, a};
}

// Splits a polygon (closed loop of edges) into a triangle fan whose diagonals avoid the cube's
// faces. Throws std::logic_error when no corner of the polygon allows that.
void fan(const std::vector<int>& polygon, CaseTriangles& out, int case_index) {
  const int n = static_cast<int>(polygon.size());
  for (int apex = 0; apex < n; ++apex) {
    bool ok = true;
    for (int j = 2; j + 1 < n && ok; ++j)
      ok = !edgesShareFace(polygon[static_cast<std::size_t>(apex)],
                           polygon[static_cast<std::size_t>((apex + j) % n)]);
    if (!ok) continue;
    for (int j = 1; j + 1 < n; ++j) {
      if (out.count >= kMaxTriangles)
        throw std::logic_error("marching cubes: too many triangles in case " +
                               std::to_string(case_index));
      auto& t = out.edges[out.count++];
      t = {static_cast<std::uint8_t>(polygon[static_cast<std::size_t>(apex)]),
           static_cast<std::uint8_t>(polygon[static_cast<std::size_t>((apex + j) % n)]),
           static_cast<std::uint8_t>(polygon[static_cast<std::size_t>((apex + j + 1) % n)])};
    }
    return;
  }
  throw std::logic_error("marching cubes: no face-free fan in case " + std::to_string(case_index));
}

CaseTriangles buildCase(int case_index) {
  std::array<int, kEdges> next;
  next.fill(-1);
  std::array<int, kEdges> arrivals{};
  for (int f = 0; f < kFaces; ++f)
    for (const Segment& s : faceSegments(case_index, f)) {
      if (next[static_cast<std::size_t>(s.from)] != -1)
        throw std::logic_error("marching cubes: edge leaves twice in case " +
                               std::to_string(case_index));
      next[static_cast<std::size_t>(s.from)] = s.to;
      ++arrivals[static_cast<std::size_t>(s.to)];
    }
  CaseTriangles out;
  std::array<bool, kEdges> done{};
  for (int start = 0; start < kEdges; ++start) {
    if (next[static_cast<std::size_t>(start)] == -1 || done[static_cast<std::size_t>(start)])
      continue;
    std::vector<int> polygon;
    for (int e = start; !done[static_cast<std::size_t>(e)]; e = next[static_cast<std::size_t>(e)]) {
      if (arrivals[static_cast<std::size_t>(e)] != 1 || next[static_cast<std::size_t>(e)] == -1)
        throw std::logic_error("marching cubes: open polygon in case " +
                               std::to_string(case_index));
      done[static_cast<std::size_t>(e)] = true;
      polygon.push_back(e);
    }
    if (polygon.front() != start || polygon.size() < 3)
      throw std::logic_error("marching cubes: broken polygon in case " +
                             std::to_string(case_index));
    fan(polygon, out, case_index);
  }
  return out;
}

}  // namespace

int edgeBetween(int corner_a, int corner_b) {
  const int diff = corner_a ^ corner_b;
  if (corner_a < 0 || corner_a >= kCorners || corner_b < 0 || corner_b >= kCorners ||
      (diff != 1 && diff != 2 && diff != 4))
    return -1;
  const int axis = diff == 1 ? 0 : diff == 2 ? 1 : 2;
  const int lo = std::min(corner_a, corner_b);
  for (int k = 0; k < 4; ++k)
    if (edgeStart(axis * 4 + k) == lo) return axis * 4 + k;
  return -1;
}

int faceCorner(int face, int k) {
  const int a = face / 2, u = (a + 1) % 3, v = (a + 2) % 3;
  static constexpr int kU[4] = {0, 1, 1, 0}, kV[4] = {0, 0, 1, 1};
  return (face & 1) << a | kU[k & 3] << u | kV[k & 3] << v;
}

bool edgesShareFace(int edge_a, int edge_b) {
  // An edge lies on the two faces across its axis at its start corner's coordinates.
  const int sa = edgeStart(edge_a), sb = edgeStart(edge_b);
  for (int a = 0; a < 3; ++a) {
    if (a == edgeAxis(edge_a) || a == edgeAxis(edge_b)) continue;
    if (((sa >> a) & 1) == ((sb >> a) & 1)) return true;
  }
  return false;
}

std::vector<Segment> faceSegments(int case_index, int face) {
  std::array<int, 4> corner{}, edge{};
  for (int k = 0; k < 4; ++k)
    corner[static_cast<std::size_t>(k)] = faceCorner(face, k);
  std::vector<int> crossing;
  for (std::size_t k = 0; k < 4; ++k) {
    edge[k] = edgeBetween(corner[k], corner[(k + 1) % 4]);
    if (negative(case_index, corner[k]) != negative(case_index, corner[(k + 1) % 4]))
      crossing.push_back(edge[k]);
  }
  std::vector<Segment> out;
  if (crossing.size() == 2) {
    const int a = crossing[0], b = crossing[1];
    const int shared = sharedCorner(a, b);
    const int ref = shared >= 0 ? shared : edgeStart(a);
    out.push_back(directed(face, a, b, ref, negative(case_index, ref)));
  } else if (crossing.size() == 4) {
    // Ambiguous face: cut off each negative corner (the rule both cells of the face share).
    for (std::size_t k = 0; k < 4; ++k)
      if (negative(case_index, corner[k]))
        out.push_back(directed(face, edge[(k + 3) % 4], edge[k], corner[k], true));
  }
  return out;
}

const std::array<CaseTriangles, kCases>& caseTable() {
  static const std::array<CaseTriangles, kCases> table = [] {
    std::array<CaseTriangles, kCases> t{};
    for (int c = 0; c < kCases; ++c)
      t[static_cast<std::size_t>(c)] = buildCase(c);
    return t;
  }();
  return table;
}

}  // namespace sw::mc
