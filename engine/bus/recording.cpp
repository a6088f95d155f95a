#include "engine/bus/recording.h"

#include "engine/core/error.h"

namespace periskin::bus {

RecordWriter::RecordWriter(const std::filesystem::path& path, const std::string& world,
                           uint64_t seed)
    : path_(path), partial_(path.string() + ".partial") {
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw core::Error("cannot write recording " + partial_.string());
  nlohmann::json header = {{"format", "periskin-recording"},
                           {"version", kRecordingVersion},
                           {"world", world},
                           {"seed", seed}};
  out_ << header.dump() << '\n';
}

RecordWriter::~RecordWriter() {
  if (out_.is_open()) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
  }
}

void RecordWriter::write(const RecordedMessage& m) {
  nlohmann::json line = {{"seq", m.stamp.seq}, {"step", m.stamp.step}, {"t", m.stamp.t},
                         {"topic", m.topic},   {"type", m.type},        {"msg", m.msg}};
  out_ << line.dump() << '\n';
  ++written_;
}

void RecordWriter::close() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw core::Error("failed writing recording " + partial_.string());
  std::filesystem::rename(partial_, path_);
}

std::vector<RecordedMessage> read_recording(const std::filesystem::path& path, size_t max_messages) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path.string() + ": cannot open recording");
  std::vector<RecordedMessage> out;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) -> void {
    throw core::InputError(core::location_prefix(path.string(), line_no) + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      fail(std::string("not a JSON object: ") + e.what());
    }
    if (!j.is_object()) fail("expected a JSON object per line");
    if (line_no == 1) {
      if (j.value("format", "") != "periskin-recording") {
        fail("not a periskin recording (header 'format' must be \"periskin-recording\")");
      }
      if (!j.contains("version") || !j["version"].is_number_integer() ||
          j["version"].get<int>() != kRecordingVersion) {
        fail("unsupported recording version (expected " + std::to_string(kRecordingVersion) + ")");
      }
      continue;
    }
    if (out.size() >= max_messages) fail("too many messages (limit " + std::to_string(max_messages) + ")");
    RecordedMessage m;
    try {
      m.stamp.seq = j.at("seq").get<uint64_t>();
      m.stamp.step = j.at("step").get<int64_t>();
      m.stamp.t = j.at("t").get<double>();
      m.topic = j.at("topic").get<std::string>();
      m.type = j.at("type").get<std::string>();
      m.msg = j.at("msg");
    } catch (const nlohmann::json::exception& e) {
      fail(std::string("expected keys seq, step, t, topic, type, msg: ") + e.what());
    }
    if (!out.empty() && m.stamp.seq <= out.back().stamp.seq) fail("seq must increase");
    out.push_back(std::move(m));
  }
  if (line_no == 0) throw core::InputError(path.string() + ": empty recording (no header line)");
  return out;
}

}  // namespace periskin::bus
