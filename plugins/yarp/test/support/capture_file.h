// Test support: reads the decoded packet captures in
// ../shared/reference/yarp-wire/captures/exp*-streams.txt (per TCP stream, each segment's
// direction, declared length and hex dump) at test time. Nothing is copied into the repo.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace periskin::yarp::test {

struct CaptureSegment {
  bool client_to_server = true;
  std::size_t declared = 0;          ///< the byte count the capture announces
  std::vector<std::uint8_t> bytes;   ///< what the dump shows (fewer when truncated)
  bool truncated() const { return bytes.size() < declared; }
};

struct CaptureStream {
  int index = 0;
  int client_port = 0;
  int server_port = 0;
  std::vector<CaptureSegment> segments;  ///< data segments only (FINs are skipped)

  /// The segments of one direction, joined, stopping before the first truncated one.
  std::vector<std::uint8_t> joined(bool client_to_server, bool* truncated = nullptr) const;
  /// The n-th data segment of one direction (throws when missing).
  const CaptureSegment& segment(bool client_to_server, std::size_t n) const;
};

/// The capture folder (shared_dir()/reference/yarp-wire/captures).
std::filesystem::path capture_dir();
/// Parses one exp*-streams.txt file; throws std::runtime_error on a format surprise.
std::vector<CaptureStream> load_capture(const std::filesystem::path& file);
/// Stream number `index` of capture `name` ("exp1").
CaptureStream capture_stream(const std::string& name, int index);

}  // namespace periskin::yarp::test
