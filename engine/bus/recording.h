// Recordings of bus topics: one JSON object per line (JSON Lines), UTF-8.
//
// Line 1 is a header:
//   {"format":"periskin-recording","version":1,"world":"<name>","seed":<seed>}
// then one line per message, in publication order (ascending seq):
//   {"seq":12,"step":3,"t":0.004,"topic":"world/bodies","type":"periskin.msgs.BodyStates",
//    "msg":{...}}
// `step` is the physics step k during which the message was published and `t` the sim time
// of the publishing phase (PreStep of step k: k*dt; PostStep: (k+1)*dt). Numbers are written
// in the shortest form that reads back to the same double, so the same run gives the same
// bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/bus/topic.h"

namespace periskin::bus {

inline constexpr int kRecordingVersion = 1;

struct RecordedMessage {
  Stamp stamp;
  std::string topic;
  std::string type;
  nlohmann::json msg;
};

/// Streams messages to `<path>.partial` and renames it to `path` on close(): an
/// interrupted run never leaves a truncated file under the final name.
class RecordWriter {
 public:
  RecordWriter(const std::filesystem::path& path, const std::string& world, uint64_t seed);
  ~RecordWriter();
  void write(const RecordedMessage& m);
  void close();
  uint64_t written() const { return written_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::ofstream out_;
  uint64_t written_ = 0;
};

/// Reads a whole recording; InputError naming the file and line on anything malformed.
/// At most `max_messages` messages are accepted.
std::vector<RecordedMessage> read_recording(const std::filesystem::path& path,
                                            size_t max_messages = 50'000'000);

}  // namespace periskin::bus
