#include "engine/skin/skin_layout.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::skin {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// Removes a trailing '#' or "//" comment.
std::string strip_comment(const std::string& s) {
  size_t cut = s.find('#');
  const size_t slash = s.find("//");
  if (slash != std::string::npos) cut = std::min(cut, slash);
  return cut == std::string::npos ? s : s.substr(0, cut);
}

std::string shorten(const std::string& s) {
  return s.size() <= 60 ? "'" + s + "'" : "'" + s.substr(0, 57) + "...'";
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& expected,
                       const std::string& got) {
  throw core::InputError(core::location_prefix(file, line) + "skin layout: expected " + expected +
                         ", got " + got);
}

// Parses one number token completely (no trailing garbage), NaN/inf rejected by the caller.
bool parse_double(const std::string& tok, double& out) {
  try {
    size_t used = 0;
    out = std::stod(tok, &used);
    return used == tok.size();
  } catch (...) {
    return false;
  }
}

bool parse_int(const std::string& tok, long& out) {
  try {
    size_t used = 0;
    out = std::stol(tok, &used);
    return used == tok.size();
  } catch (...) {
    return false;
  }
}

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

}  // namespace

SkinLayout::SkinLayout(std::string name, std::string frame_name, int channels,
                       std::vector<Taxel> taxels)
    : name_(std::move(name)), frame_name_(std::move(frame_name)), channels_(channels),
      taxels_(std::move(taxels)) {
  std::sort(taxels_.begin(), taxels_.end(), [](const Taxel& a, const Taxel& b) { return a.id < b.id; });
  build_index();
}

void SkinLayout::build_index() {
  index_.assign(static_cast<size_t>(channels_), -1);
  representatives_.clear();
  for (size_t i = 0; i < taxels_.size(); ++i) {
    index_[static_cast<size_t>(taxels_[i].id)] = static_cast<int>(i);
    if (taxels_[i].representative >= 0) representatives_[taxels_[i].representative].push_back(taxels_[i].id);
  }
}

int SkinLayout::index_of(int id) const {
  if (id < 0 || id >= channels_) return -1;
  return index_[static_cast<size_t>(id)];
}

int SkinLayout::num_sensing() const {
  return static_cast<int>(std::count_if(taxels_.begin(), taxels_.end(), [](const Taxel& t) { return !t.thermal; }));
}

SkinLayout parse_skin_layout(const std::string& text, const std::string& file,
                             const LayoutOptions& options) {
  SkinLayout out;
  out.source_ = file;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool in_calibration = false;
  std::vector<long> repr;
  int repr_line = 0;
  int frame_line = 0;
  std::vector<Taxel> taxels;
  int channels = 0;

  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(strip_comment(raw));
    if (line.empty()) continue;
    if (!in_calibration) {
      if (line == "[calibration]") {
        in_calibration = true;
        continue;
      }
      if (line.front() == '[') fail(file, line_no, "[calibration] (the only group)", shorten(line));
      const auto key_end = line.find_first_of(" \t(");
      const std::string key = line.substr(0, key_end);
      std::string value = key_end == std::string::npos ? "" : trim(line.substr(key_end));
      if (key == "name") {
        if (value.empty() || split(value).size() != 1) fail(file, line_no, "name <skin part>", shorten(line));
        out.name_ = value;
      } else if (key == "frameName") {
        if (value.empty() || split(value).size() != 1) fail(file, line_no, "frameName <frame>", shorten(line));
        out.frame_name_ = value;
        frame_line = line_no;
      } else if (key == "spatial_sampling") {
        if (value != "taxel" && value != "triangle")
          fail(file, line_no, "spatial_sampling taxel or triangle", shorten(line));
        out.spatial_sampling_ = value;
      } else if (key == "taxel2Repr") {
        repr_line = line_no;
        // The list may run over several lines until its ')'.
        while (value.find(')') == std::string::npos) {
          std::string more;
          if (!std::getline(in, more)) fail(file, repr_line, "')' closing taxel2Repr", "end of file");
          ++line_no;
          value += " " + trim(strip_comment(more));
        }
        if (value.front() != '(' || value.back() != ')')
          fail(file, repr_line, "taxel2Repr ( id id ... )", shorten(line));
        for (const auto& tok : split(value.substr(1, value.size() - 2))) {
          long v = 0;
          if (!parse_int(tok, v) || v < -2) fail(file, repr_line, "integer ids >= -2 in taxel2Repr", shorten(tok));
          repr.push_back(v);
        }
      } else {
        // Other skinGui keys are tolerated only if known to be harmless.
        fail(file, line_no, "a header key (name, frameName, spatial_sampling, taxel2Repr) or [calibration]",
             shorten(line));
      }
      continue;
    }
    // Calibration line: x y z nx ny nz.
    const auto toks = split(line);
    if (toks.size() != 6)
      fail(file, line_no, "6 numbers 'x y z nx ny nz' for taxel " + std::to_string(channels),
           std::to_string(toks.size()) + " fields " + shorten(line));
    double v[6];
    for (int k = 0; k < 6; ++k) {
      if (!parse_double(toks[static_cast<size_t>(k)], v[k]) || !std::isfinite(v[k]))
        fail(file, line_no, "finite numbers for taxel " + std::to_string(channels), shorten(toks[static_cast<size_t>(k)]));
    }
    const int id = channels++;
    const Vec3 p(v[0], v[1], v[2]);
    Vec3 n(v[3], v[4], v[5]);
    if (p.isZero(0.0) && n.isZero(0.0)) continue;  // a channel without a taxel
    const double len = n.norm();
    if (len == 0.0) fail(file, line_no, "a non-zero normal for taxel " + std::to_string(id), "(0, 0, 0)");
    if (std::abs(len - 1.0) > options.normal_tolerance) {
      if (!options.normalize_normals) {
        std::ostringstream got;
        got << "|n| = " << len;
        fail(file, line_no, "a unit normal (|n| within " + std::to_string(options.normal_tolerance) +
                                " of 1) for taxel " + std::to_string(id),
             got.str());
      }
      ++out.normals_rescaled_;
    }
    Taxel t;
    t.id = id;
    t.p_PT = p;
    t.n_P = n / len;
    taxels.push_back(t);
  }
  if (out.name_.empty()) fail(file, 1, "a 'name <skin part>' line", "none");
  if (!in_calibration) fail(file, line_no, "a [calibration] group", "none");
  if (channels == 0) fail(file, line_no, "at least one calibration line", "none");
  if (static_cast<int>(repr.size()) > channels) {
    for (size_t i = static_cast<size_t>(channels); i < repr.size(); ++i) {
      if (repr[i] != -1)
        fail(file, repr_line, "taxel2Repr entries beyond the " + std::to_string(channels) + " channels to be -1",
             std::to_string(repr[i]) + " at index " + std::to_string(i));
    }
  }
  for (auto& t : taxels) {
    const long r = static_cast<size_t>(t.id) < repr.size() ? repr[static_cast<size_t>(t.id)] : -1;
    if (r >= channels)
      fail(file, repr_line, "representative ids in [0, " + std::to_string(channels) + ")",
           std::to_string(r) + " for taxel " + std::to_string(t.id));
    t.representative = r >= 0 ? static_cast<int>(r) : -1;
    t.thermal = r == -2;
    for (int off : options.thermal_module_offsets) t.thermal = t.thermal || t.id % 12 == off;
    for (int id : options.thermal_ids) t.thermal = t.thermal || t.id == id;
  }
  for (size_t i = 0; i < repr.size() && i < static_cast<size_t>(channels); ++i) {
    if (repr[i] >= channels)
      fail(file, repr_line, "representative ids in [0, " + std::to_string(channels) + ")",
           std::to_string(repr[i]) + " at index " + std::to_string(i));
  }
  if (options.frame_exists && !out.frame_name_.empty() && !options.frame_exists(out.frame_name_))
    fail(file, frame_line, "a known frame in frameName", "'" + out.frame_name_ + "'");
  out.channels_ = channels;
  out.taxels_ = std::move(taxels);
  out.build_index();
  return out;
}

SkinLayout load_skin_layout(const std::filesystem::path& file, const LayoutOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(core::location_prefix(file.string()) + "skin layout: cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_skin_layout(ss.str(), file.string(), options);
}

}  // namespace periskin::skin
