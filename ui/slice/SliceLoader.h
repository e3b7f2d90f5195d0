#pragma once
// Slices for the slice viewer, extracted and coloured on worker threads so that stepping through
// depth never waits on the GUI thread (STYLE.md: hotspot's jobtracker pattern). The newest
// request wins: a result is announced only when it is the layer last asked for; older results
// still go into the cache, since the user may step back to them. Recent layers stay in an LRU
// cache bounded in count and bytes, and the layers ahead in the direction of stepping and the
// neighbours on either side are prefetched.

#include <QObject>
#include <QThreadPool>
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <set>
#include <unordered_map>
#include <vector>

#include "ui/slice/SliceFrame.h"

// Only declared: core's volume headers bring TBB, whose tbb::detail::d1::event::emit() collides
// with Qt's `emit` macro in code that includes Qt first.
namespace sw {
class TsdVolume;
}  // namespace sw

namespace sw::ui {

class SliceLoader : public QObject {
  Q_OBJECT

 public:
  struct Limits {
    std::size_t max_frames = 64;
    std::size_t max_bytes = std::size_t{256} << 20;
    int prefetch_ahead = 6;   // layers ahead, in multiples of the last step
    int prefetch_around = 3;  // neighbours on either side, one layer apart
    int threads = 2;
  };
  struct Stats {
    std::size_t requests = 0, cache_hits = 0, extractions = 0, superseded = 0;
  };

  explicit SliceLoader(QObject* parent = nullptr);
  ~SliceLoader() override;  // waits for the extractions still running (milliseconds)

  void setLimits(const Limits& limits);
  // Drops the cache; results of the old volumes still running are discarded when they arrive.
  void setVolumes(std::shared_ptr<const TsdVolume> reference,
                  std::shared_ptr<const TsdVolume> current, double voxel_m);

  // Asks for a layer (world lattice index). `step` is the last step the user took (layers,
  // signed), which decides where to prefetch. frameReady follows, synchronously when cached.
  void request(std::int64_t layer, std::int64_t step, std::int64_t min_layer,
               std::int64_t max_layer);
  std::int64_t requestedLayer() const { return m_requested; }
  std::shared_ptr<const SliceFrame> cached(std::int64_t layer) const;
  std::size_t cachedFrames() const { return m_lru.size(); }
  std::size_t cachedBytes() const { return m_bytes; }
  const Stats& stats() const { return m_stats; }

 signals:
  // The frame of the newest request (never of an older one).
  void frameReady(std::shared_ptr<const SliceFrame> frame);

 private:
  void pump();
  void finished(std::uint64_t epoch, std::shared_ptr<const SliceFrame> frame);
  void insert(const std::shared_ptr<const SliceFrame>& frame);

  std::shared_ptr<const TsdVolume> m_reference, m_current;
  double m_voxel_m = 0;
  std::uint64_t m_epoch = 0;  // counts setVolumes, so that results of old volumes are dropped
  Limits m_limits;
  Stats m_stats;
  std::int64_t m_requested = 0;
  bool m_has_request = false;
  std::vector<std::int64_t> m_wanted;  // the request first, then the prefetches, in order
  std::set<std::int64_t> m_running;
  // Most recently used first.
  std::list<std::shared_ptr<const SliceFrame>> m_lru;
  std::unordered_map<std::int64_t, std::list<std::shared_ptr<const SliceFrame>>::iterator> m_index;
  std::size_t m_bytes = 0;
  QThreadPool m_pool;
};

}  // namespace sw::ui
