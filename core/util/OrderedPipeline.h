#pragma once
// Items made in parallel, a few ahead, and consumed strictly in order: frames are read and
// turned into sensor models on every core while fusion or alignment takes them one after
// another in campaign order (so results do not depend on the number of threads).
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <cstddef>
#include <type_traits>
#include <utility>

#include "core/util/Progress.h"

namespace sw {

// Calls make(i) for i = 0 .. n-1 in parallel and consume(i, item) in order of i. Stops taking
// new items once `progress` asks to cancel; the caller then calls progress.checkCancel().
template <class Make, class Consume>
void forEachInOrder(std::size_t n, const Progress& progress, Make&& make, Consume&& consume) {
  using Item = std::invoke_result_t<Make&, std::size_t>;
  struct Numbered {
    std::size_t index = 0;
    Item item;
  };
  std::size_t next = 0;
  const auto tokens = static_cast<std::size_t>(2 * tbb::this_task_arena::max_concurrency());
  tbb::parallel_pipeline(
      tokens, tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                                  [&](tbb::flow_control& fc) -> std::size_t {
                                                    if (next >= n || progress.isCancelRequested()) {
                                                      fc.stop();
                                                      return 0;
                                                    }
                                                    return next++;
                                                  }) &
                  tbb::make_filter<std::size_t, Numbered>(tbb::filter_mode::parallel,
                                                          [&](std::size_t i) {
                                                            return Numbered{i, make(i)};
                                                          }) &
                  tbb::make_filter<Numbered, void>(
                      tbb::filter_mode::serial_in_order, [&](Numbered numbered) {
                        consume(numbered.index, std::move(numbered.item));
                      }));
}

}  // namespace sw
