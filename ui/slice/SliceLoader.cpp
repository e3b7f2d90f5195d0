#include "ui/slice/SliceLoader.h"

#include <QMetaObject>
#include <algorithm>

namespace sw::ui {

SliceLoader::SliceLoader(QObject* parent) : QObject(parent) {
  m_pool.setMaxThreadCount(m_limits.threads);
}

SliceLoader::~SliceLoader() {
  // The jobs post their results to this object; none may still run when it is gone.
  m_pool.waitForDone();
}

void SliceLoader::setLimits(const Limits& limits) {
  m_limits = limits;
  m_limits.max_frames = std::max<std::size_t>(1, m_limits.max_frames);
  m_pool.setMaxThreadCount(std::max(1, m_limits.threads));
  while (m_lru.size() > m_limits.max_frames || (m_bytes > m_limits.max_bytes && m_lru.size() > 1)) {
    m_bytes -= m_lru.back()->bytes();
    m_index.erase(m_lru.back()->layer);
    m_lru.pop_back();
  }
}

void SliceLoader::setVolumes(std::shared_ptr<const TsdVolume> reference,
                             std::shared_ptr<const TsdVolume> current, double voxel_m) {
  ++m_epoch;
  m_reference = std::move(reference);
  m_current = std::move(current);
  m_voxel_m = voxel_m;
  m_lru.clear();
  m_index.clear();
  m_bytes = 0;
  m_wanted.clear();
  m_running.clear();  // results of the old epoch are dropped, so their layers are free again
  m_has_request = false;
}

std::shared_ptr<const SliceFrame> SliceLoader::cached(std::int64_t layer) const {
  const auto it = m_index.find(layer);
  return it == m_index.end() ? nullptr : *it->second;
}

void SliceLoader::request(std::int64_t layer, std::int64_t step, std::int64_t min_layer,
                          std::int64_t max_layer) {
  ++m_stats.requests;
  if (m_has_request && m_requested != layer) {
    // The previous request was not served yet: it is superseded (its job, if running, only
    // fills the cache).
    if (m_index.find(m_requested) == m_index.end()) ++m_stats.superseded;
  }
  m_requested = layer;
  m_has_request = true;

  // What to have ready next: this layer, the layers ahead by the last step, then the neighbours
  // on both sides, then one step back.
  m_wanted.clear();
  auto want = [&](std::int64_t l) {
    if (l < min_layer || l > max_layer) return;
    if (std::find(m_wanted.begin(), m_wanted.end(), l) == m_wanted.end()) m_wanted.push_back(l);
  };
  want(layer);
  const std::int64_t s = step == 0 ? 1 : step;
  for (int i = 1; i <= m_limits.prefetch_ahead; ++i)
    want(layer + i * s);
  for (int i = 1; i <= m_limits.prefetch_around; ++i) {
    want(layer + i);
    want(layer - i);
  }
  want(layer - s);

  const auto it = m_index.find(layer);
  if (it != m_index.end()) {
    ++m_stats.cache_hits;
    m_lru.splice(m_lru.begin(), m_lru, it->second);
    const std::shared_ptr<const SliceFrame> frame = *it->second;
    pump();
    Q_EMIT frameReady(frame);
    return;
  }
  pump();
}

void SliceLoader::pump() {
  if (!m_reference && !m_current) return;
  for (const std::int64_t layer : m_wanted) {
    if (static_cast<int>(m_running.size()) >= m_pool.maxThreadCount()) return;
    if (m_index.count(layer) != 0 || m_running.count(layer) != 0) continue;
    m_running.insert(layer);
    ++m_stats.extractions;
    m_pool.start([this, epoch = m_epoch, reference = m_reference, current = m_current, layer,
                  voxel_m = m_voxel_m] {
      std::shared_ptr<const SliceFrame> frame =
          buildSliceFrame(reference.get(), current.get(), layer, voxel_m);
      // Back to the GUI thread. The destructor waits for this job, so `this` is alive here, and
      // Qt discards the queued call if the loader is deleted before it runs.
      QMetaObject::invokeMethod(
          this,
          [this, epoch, frame = std::move(frame)]() mutable { finished(epoch, std::move(frame)); },
          Qt::QueuedConnection);
    });
  }
}

void SliceLoader::finished(std::uint64_t epoch, std::shared_ptr<const SliceFrame> frame) {
  if (epoch != m_epoch) return;  // of volumes no longer shown
  m_running.erase(frame->layer);
  insert(frame);
  const bool wanted_now = m_has_request && frame->layer == m_requested;
  pump();
  if (wanted_now) Q_EMIT frameReady(frame);
}

void SliceLoader::insert(const std::shared_ptr<const SliceFrame>& frame) {
  if (m_index.count(frame->layer) != 0) return;
  m_lru.push_front(frame);
  m_index[frame->layer] = m_lru.begin();
  m_bytes += frame->bytes();
  // Evict the least recently used, never the layer just asked for.
  while (m_lru.size() > 1 && (m_lru.size() > m_limits.max_frames || m_bytes > m_limits.max_bytes)) {
    auto victim = std::prev(m_lru.end());
    if ((*victim)->layer == m_requested && m_lru.size() > 1) victim = std::prev(victim);
    m_bytes -= (*victim)->bytes();
    m_index.erase((*victim)->layer);
    m_lru.erase(victim);
  }
}

}  // namespace sw::ui
