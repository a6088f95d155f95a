#include "engine/render/malloc_tuning.h"

#include <atomic>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace periskin::render {
namespace {
std::atomic<bool> g_tuned{false};
}

bool tune_malloc_for_llvmpipe() {
#if defined(__GLIBC__)
  if (g_tuned.load()) return true;
  if (mallopt(M_TRIM_THRESHOLD, static_cast<int>(kMallocTrimThresholdBytes)) == 1 &&
      mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMallocMmapThresholdBytes)) == 1) {
    g_tuned = true;
  }
  return g_tuned.load();
#else
  return false;
#endif
}

bool malloc_tuned() { return g_tuned.load(); }

}  // namespace periskin::render
