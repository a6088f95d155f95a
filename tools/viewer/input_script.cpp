// InputScript: see input_script.h.
#include "tools/viewer/input_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::viewer {
namespace {

[[noreturn]] void fail(const std::string& where, int line, const std::string& what) {
  throw core::InputError(where + ":" + std::to_string(line) + ": " + what);
}

double number(const std::string& s, const std::string& where, int line, const std::string& what) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v)) fail(where, line, "expected " + what + ", got '" + s + "'");
  return v;
}

MouseButton button_of(const std::string& s, const std::string& where, int line) {
  if (s == "left") return MouseButton::kLeft;
  if (s == "right") return MouseButton::kRight;
  if (s == "middle") return MouseButton::kMiddle;
  fail(where, line, "expected a mouse button (left, right, middle), got '" + s + "'");
}

}  // namespace

const std::vector<std::string>& viewer_key_names() {
  static const std::vector<std::string> names = {"space", "n", "r", "c", "h", "p", "q", "a",
                                                 "e", "o", "l", "plus", "minus", "f12"};
  return names;
}

std::vector<ScriptEvent> parse_input_script(const std::string& text, const std::string& where) {
  std::vector<ScriptEvent> events;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  double last_t = 0.0;
  while (std::getline(in, raw)) {
    ++line;
    const auto hash = raw.find('#');
    if (hash != std::string::npos) raw.resize(hash);
    std::istringstream ls(raw);
    std::vector<std::string> w;
    for (std::string s; ls >> s;) w.push_back(s);
    if (w.empty()) continue;
    if (w.size() < 2) fail(where, line, "expected '<t> <event> ...', got '" + raw + "'");
    ScriptEvent e;
    e.line = line;
    e.t = number(w[0], where, line, "a time in s");
    if (e.t < 0.0) fail(where, line, "expected a time >= 0 s, got " + w[0]);
    if (e.t < last_t) fail(where, line, "expected times in non-decreasing order, got " + w[0] + " after an event at " + std::to_string(last_t));
    last_t = e.t;
    const std::string& k = w[1];
    auto want = [&](size_t lo, size_t hi, const std::string& usage) {
      if (w.size() < lo || w.size() > hi) fail(where, line, "expected '" + usage + "', got '" + raw + "'");
    };
    if (k == "mouse_down") {
      want(4, 5, "<t> mouse_down <u> <v> [left|right|middle]");
      e.kind = ScriptEvent::Kind::kMouseDown;
      e.u = number(w[2], where, line, "a pixel u");
      e.v = number(w[3], where, line, "a pixel v");
      if (w.size() == 5) e.button = button_of(w[4], where, line);
    } else if (k == "mouse_move") {
      want(4, 4, "<t> mouse_move <u> <v>");
      e.kind = ScriptEvent::Kind::kMouseMove;
      e.u = number(w[2], where, line, "a pixel u");
      e.v = number(w[3], where, line, "a pixel v");
    } else if (k == "mouse_down_at" || k == "mouse_move_at") {
      const bool down = k == "mouse_down_at";
      if (down) want(5, 6, "<t> mouse_down_at <x> <y> <z> [left|right|middle]");
      else want(5, 5, "<t> mouse_move_at <x> <y> <z>");
      e.kind = down ? ScriptEvent::Kind::kMouseDown : ScriptEvent::Kind::kMouseMove;
      e.at_world_point = true;
      e.x = number(w[2], where, line, "a world x in m");
      e.y = number(w[3], where, line, "a world y in m");
      e.z = number(w[4], where, line, "a world z in m");
      if (w.size() == 6) e.button = button_of(w[5], where, line);
    } else if (k == "mouse_up") {
      want(2, 3, "<t> mouse_up [left|right|middle]");
      e.kind = ScriptEvent::Kind::kMouseUp;
      if (w.size() == 3) e.button = button_of(w[2], where, line);
    } else if (k == "key") {
      want(3, 3, "<t> key <name>");
      e.kind = ScriptEvent::Kind::kKey;
      e.arg = w[2];
      const auto& names = viewer_key_names();
      if (std::find(names.begin(), names.end(), e.arg) == names.end()) {
        std::string all;
        for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
        fail(where, line, "expected a key (" + all + "), got '" + e.arg + "'");
      }
    } else if (k == "select") {
      want(3, 3, "<t> select <part>/<id>");
      e.kind = ScriptEvent::Kind::kSelect;
      e.arg = w[2];
      if (e.arg.find('/') == std::string::npos) fail(where, line, "expected <part>/<id>, got '" + e.arg + "'");
    } else if (k == "screenshot") {
      want(3, 3, "<t> screenshot <file.png>");
      e.kind = ScriptEvent::Kind::kScreenshot;
      e.arg = w[2];
    } else if (k == "close") {
      want(2, 2, "<t> close");
      e.kind = ScriptEvent::Kind::kClose;
    } else {
      fail(where, line, "expected an event (mouse_down, mouse_move, mouse_down_at, mouse_move_at, mouse_up, key, select, screenshot, close), got '" + k + "'");
    }
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<ScriptEvent> read_input_script(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(file.string() + ": expected a readable input script (see docs/viewer.md)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_input_script(ss.str(), file.string());
}

}  // namespace periskin::viewer
