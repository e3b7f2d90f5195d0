#include "core/tsd/FreeSpace.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace sw {

std::size_t FreeSpaceMap::memoryBytes() const {
  return bricks_.size() * (sizeof(FreeBrick) + sizeof(std::uint64_t) + 2 * sizeof(void*));
}

FreeCell FreeSpaceMap::cell(const FreeCellIndex& c) const {
  const FreeBrick* b = findBrick(brickOf(c));
  return b == nullptr ? FreeCell{} : (*b)[static_cast<std::size_t>(offsetInBrick(c))];
}

FreeBrick& FreeSpaceMap::brick(const BlockIndex& brick_index) {
  if (!inPackableRange(brick_index)) throw std::out_of_range("free-space brick index out of range");
  std::unique_ptr<FreeBrick>& b = bricks_[packBlockIndex(brick_index)];
  if (!b) b = std::make_unique<FreeBrick>();
  return *b;
}

const FreeBrick* FreeSpaceMap::findBrick(const BlockIndex& brick_index) const {
  if (!inPackableRange(brick_index)) return nullptr;
  const auto it = bricks_.find(packBlockIndex(brick_index));
  return it == bricks_.end() ? nullptr : it->second.get();
}

std::vector<BlockIndex> FreeSpaceMap::sortedBrickIndices() const {
  std::vector<BlockIndex> out;
  out.reserve(bricks_.size());
  for (const auto& [key, brick] : bricks_)
    out.push_back(unpackBlockIndex(key));
  std::sort(out.begin(), out.end(), [](const BlockIndex& a, const BlockIndex& b) {
    return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
  });
  return out;
}

bool operator==(const FreeSpaceMap& a, const FreeSpaceMap& b) {
  if (a.bricks_.size() != b.bricks_.size()) return false;
  for (const auto& [key, brick] : a.bricks_) {
    const auto it = b.bricks_.find(key);
    if (it == b.bricks_.end() || *it->second != *brick) return false;
  }
  return true;
}

}  // namespace sw
