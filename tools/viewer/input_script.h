// InputScript: timed input events for the viewer (`periskin view --script FILE`), the
// input-injection hook of tests and scripted captures. Events go through the same handlers
// as the window's own mouse and keyboard.
//
// File format: one event per line, '#' starts a comment, blank lines ignored:
//   <t> mouse_down <u> <v> [left|right|middle]   press a button at window pixel (u, v)
//   <t> mouse_move <u> <v>                        move the cursor (drags while pressed)
//   <t> mouse_up [left|right|middle]              release
//   <t> mouse_down_at <x> <y> <z> [button]        the same at the pixel where the world point
//   <t> mouse_move_at <x> <y> <z>                 (m, W) is seen now (camera-independent)
//   <t> key <name>                                a key press (docs/viewer.md: space, n, r,
//                                                 c, h, p, q, a, e, o, l, plus, minus, f12)
//   <t> select <part>/<id>                        select a taxel (plot + receptive field)
//   <t> screenshot <file.png>                     save the next frame as PNG
//   <t> close                                     close the window (exit 0)
// t is simulated time (s, >= 0, non-decreasing down the file): an event fires before the
// first physics step that starts at or after t (screenshots and close after that frame is
// drawn). Pixels are window pixels from the top-left corner.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace periskin::viewer {

enum class MouseButton { kLeft = 0, kRight = 1, kMiddle = 2 };

struct ScriptEvent {
  enum class Kind { kMouseDown, kMouseMove, kMouseUp, kKey, kSelect, kScreenshot, kClose };
  /// mouse_down_at / mouse_move_at: (u, v) is where p_W projects when the event fires.
  bool at_world_point = false;
  double x = 0.0, y = 0.0, z = 0.0;  ///< p_W (m)
  double t = 0.0;  ///< s, simulated
  Kind kind = Kind::kClose;
  double u = 0.0, v = 0.0;  ///< window pixels
  MouseButton button = MouseButton::kLeft;
  std::string arg;  ///< key name, taxel "<part>/<id>" or screenshot file
  int line = 0;
};

/// Parses a script; `where` names it in errors ("<where>:<line>: ..."). Throws
/// core::InputError on a bad line.
std::vector<ScriptEvent> parse_input_script(const std::string& text, const std::string& where);
std::vector<ScriptEvent> read_input_script(const std::filesystem::path& file);

/// Key names the viewer understands (for the script's checks and the docs).
const std::vector<std::string>& viewer_key_names();

}  // namespace periskin::viewer
