// Capture file reader for the golden tests (capture_file.h).
#include "plugins/yarp/test/support/capture_file.h"

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "tests/support/test_paths.h"

namespace periskin::yarp::test {

std::filesystem::path capture_dir() {
  return periskin::test::shared_dir() / "reference" / "yarp-wire" / "captures";
}

std::vector<std::uint8_t> CaptureStream::joined(bool c2s, bool* truncated) const {
  std::vector<std::uint8_t> out;
  if (truncated) *truncated = false;
  for (const auto& s : segments) {
    if (s.client_to_server != c2s) continue;
    if (s.truncated()) {
      if (truncated) *truncated = true;
      break;
    }
    out.insert(out.end(), s.bytes.begin(), s.bytes.end());
  }
  return out;
}

const CaptureSegment& CaptureStream::segment(bool c2s, std::size_t n) const {
  std::size_t seen = 0;
  for (const auto& s : segments) {
    if (s.client_to_server != c2s) continue;
    if (seen++ == n) return s;
  }
  throw std::runtime_error("capture stream " + std::to_string(index) + " has no segment " + std::to_string(n));
}

std::vector<CaptureStream> load_capture(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  static const std::regex stream_re(R"(^=== TCP stream (\d+): client port (\d+) -> server port (\d+))");
  static const std::regex segment_re(R"(^\s+\[\s*[\d.]+\] (C->S|S->C) \S+ (\d+) bytes)");
  static const std::regex hex_re(R"(^\s+[0-9a-f]{4,}  )");
  std::vector<CaptureStream> streams;
  CaptureSegment* seg = nullptr;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::smatch m;
    if (std::regex_search(line, m, stream_re)) {
      streams.emplace_back();
      streams.back().index = std::stoi(m[1]);
      streams.back().client_port = std::stoi(m[2]);
      streams.back().server_port = std::stoi(m[3]);
      seg = nullptr;
    } else if (std::regex_search(line, m, segment_re)) {
      if (streams.empty()) throw std::runtime_error(file.string() + ": segment before any stream");
      streams.back().segments.emplace_back();
      seg = &streams.back().segments.back();
      seg->client_to_server = m[1] == "C->S";
      seg->declared = std::stoul(m[2]);
    } else if (seg && std::regex_search(line, m, hex_re)) {
      // "    0010  ff ff 08 00 ...  |ascii|": two-hex-digit tokens up to the ascii column.
      std::istringstream tokens(line.substr(m.length()));
      std::string tok;
      while (tokens >> tok && tok.size() == 2 && tok[0] != '|') {
        unsigned v = 0;
        if (std::sscanf(tok.c_str(), "%2x", &v) != 1) {
          throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": bad hex '" + tok + "'");
        }
        seg->bytes.push_back(static_cast<std::uint8_t>(v));
      }
    }
  }
  return streams;
}

CaptureStream capture_stream(const std::string& name, int index) {
  for (auto& s : load_capture(capture_dir() / (name + "-streams.txt"))) {
    if (s.index == index) return s;
  }
  throw std::runtime_error(name + " has no stream " + std::to_string(index));
}

}  // namespace periskin::yarp::test
