// The memory a batch of episodes needs, checked before the batch is built: without the check
// an EpisodeBatch of 100,000 slots allocates for seconds and fails tens of gigabytes later.
#pragma once

#include <cstddef>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

// The heap one episode of `config` in `scene` holds after its first step, measured on a
// throwaway episode (glibc's mallinfo2); 0 where it cannot be measured.
size_t episode_heap_bytes(const Config& config, const Scene& scene);

// The machine's physical memory (sysconf), 0 where unknown.
size_t physical_memory_bytes();

// InputError when `episodes` episodes of episode_heap_bytes each need more than the
// machine's physical memory: "EpisodeBatch: 100000 episodes need about 46.4 GB (464 KiB
// each), more than this machine's 7.8 GB of memory". Nothing is checked where either
// figure is unknown.
void check_batch_memory(size_t episodes, const Config& config, const Scene& scene);

}  // namespace aif
