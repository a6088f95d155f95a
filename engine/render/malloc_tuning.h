// glibc malloc settings for Mesa's software rasterizer.
//
// llvmpipe allocates and frees large scene and tile buffers on every frame. With glibc's
// default trim threshold (128 KiB, adjusted dynamically) much of that memory goes back to
// the kernel after each frame and is faulted in again on the next one; a high trim
// threshold keeps it in the heap, measured here to make llvmpipe frames 4-5x faster
// (`periskin bench render` reports the ratio). EglContext applies this at its first
// construction unless told not to; call it yourself before creating any other GL context.
#pragma once

#include <cstddef>

namespace periskin::render {

/// Heap top kept before glibc trims it (bytes).
inline constexpr std::size_t kMallocTrimThresholdBytes = std::size_t{1} << 30;

/// Allocations up to this size come from the heap, not from mmap (bytes; glibc's maximum).
/// Needed with a fixed trim threshold: setting M_TRIM_THRESHOLD turns off glibc's dynamic
/// mmap threshold, which would otherwise send every large per-frame buffer through
/// mmap/munmap (and page faults) again.
inline constexpr std::size_t kMallocMmapThresholdBytes = std::size_t{32} << 20;

/// mallopt(M_TRIM_THRESHOLD, kMallocTrimThresholdBytes) and mallopt(M_MMAP_THRESHOLD,
/// kMallocMmapThresholdBytes), once per process. Returns true when the settings are in
/// effect (false where the C library has no mallopt).
bool tune_malloc_for_llvmpipe();

/// Whether tune_malloc_for_llvmpipe() has been applied in this process.
bool malloc_tuned();

}  // namespace periskin::render
