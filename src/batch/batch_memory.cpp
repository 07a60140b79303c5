// The batch's memory check (src/batch/batch_memory.hpp).
#include "batch/batch_memory.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "aif/episode.hpp"
#include "aif/error.hpp"

namespace aif {

namespace {

size_t heap_in_use() {
#if defined(__GLIBC__)
  return mallinfo2().uordblks;
#else
  return 0;
#endif
}

std::string amount(double bytes, double unit, const char* name) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", bytes / unit, name);
  return text;
}

}  // namespace

size_t episode_heap_bytes(const Config& config, const Scene& scene) {
  const size_t before = heap_in_use();
  if (before == 0) return 0;
  Episode probe(config, scene, 0);
  probe.step();  // what the first step allocates (rollouts, scratch) stays for the episode's life
  const size_t after = heap_in_use();
  return after > before ? after - before : 0;
}

size_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<size_t>(pages) * static_cast<size_t>(page) : 0;
}

void check_batch_memory(size_t episodes, const Config& config, const Scene& scene) {
  const size_t memory = physical_memory_bytes();
  if (memory == 0 || episodes == 0) return;
  const size_t each = episode_heap_bytes(config, scene);
  if (each == 0) return;
  const double need = static_cast<double>(each) * static_cast<double>(episodes);
  if (need <= static_cast<double>(memory)) return;
  constexpr double kGB = 1e9;
  throw InputError("EpisodeBatch: " + std::to_string(episodes) + " episodes need about " +
                   amount(need, kGB, "GB") + " (" + amount(static_cast<double>(each), 1024.0, "KiB") +
                   " each), more than this machine's " + amount(static_cast<double>(memory), kGB, "GB") +
                   " of memory; make fewer");
}

}  // namespace aif
