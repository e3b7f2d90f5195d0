#pragma once
// The marching-cubes case table, generated at first use from a face rule (no table from elsewhere
// enters the repository).
//
// A cell is the cube between eight voxel centres. Corner c sits (c & 1, (c >> 1) & 1, (c >> 2) & 1)
// voxels from the cell's lowest corner, the order TsdVolume::interpolate uses. The case index has
// bit c set when corner c lies behind the surface (tsd < 0); a tsd of exactly 0 counts as free
// space, so every edge has at most one crossing.
//
// How the table is built: on each of the six faces the crossing edges are joined into segments.
// A face with four crossings (diagonal corners of equal sign) is ambiguous; the rule is that the
// segments cut off the two negative corners. The rule looks only at the face's four corners, so two
// cells sharing a face always agree and the surface has no cracks. Each segment is directed so
// that, seen from outside the cell, free space lies to its left. The segments then chain into
// closed polygons (each crossing edge has one segment arriving and one leaving), and each polygon
// is fanned from a corner chosen so that no diagonal runs across a cube face (such a diagonal
// could coincide with one of the neighbouring cell's). With the boundary directed that way the
// fan's triangles are counter-clockwise seen from free space.

#include <array>
#include <cstdint>
#include <vector>

namespace sw::mc {

inline constexpr int kCorners = 8;
inline constexpr int kEdges = 12;
inline constexpr int kFaces = 6;
inline constexpr int kCases = 256;
// At most 12 crossing edges in up to one polygon each: at most 12 - 2 triangles.
inline constexpr int kMaxTriangles = 10;

// Edge e runs along axis e / 4 from corner edgeStart(e) to edgeEnd(e); e % 4 holds the other two
// axes' coordinates, lower axis first.
constexpr int edgeAxis(int e) {
  return e >> 2;
}
constexpr int edgeStart(int e) {
  const int a = e >> 2, lo = e & 1, hi = (e >> 1) & 1;
  return a == 0 ? (lo << 1 | hi << 2) : a == 1 ? (lo | hi << 2) : (lo | hi << 1);
}
constexpr int edgeEnd(int e) {
  return edgeStart(e) | (1 << edgeAxis(e));
}
// The edge between two corners, or -1 when they are not neighbours.
int edgeBetween(int corner_a, int corner_b);

// Face f is the side (f & 1) of the cell along axis f / 2; its outward normal is
// (2 * (f & 1) - 1) along that axis. faceCorner(f, k), k = 0..3, walks round the face.
int faceCorner(int face, int k);
// True when both edges lie on one face of the cell.
bool edgesShareFace(int edge_a, int edge_b);

struct Segment {
  int from = 0, to = 0;  // edges
};
// The directed segments the face rule puts on face `face` for case `case_index`.
std::vector<Segment> faceSegments(int case_index, int face);

struct CaseTriangles {
  std::uint8_t count = 0;
  std::array<std::array<std::uint8_t, 3>, kMaxTriangles> edges{};  // vertex edges per triangle
};

// The 256 cases; generated on first use (thread-safe), read-only afterwards.
const std::array<CaseTriangles, kCases>& caseTable();

}  // namespace sw::mc
