// Atomic file writes for saved state (models, summaries, recordings' index files).
//
// The content goes to a temporary file beside the target, is flushed to disk, then renamed
// over the target: a reader sees either the old file or the new one, never a torn one, and
// a failed write leaves the previous file intact.
#pragma once

#include <filesystem>
#include <string_view>

namespace periskin::core {

/// Writes `content` to `path` atomically; throws core::Error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file; throws core::InputError naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace periskin::core
