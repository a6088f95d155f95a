// periskin view WORLD.yaml [--seed N] [--out DIR] [--size WxH] [--speed S] [--paused]
//   [--script FILE] [--screenshot FILE --after SEC] [--log FILE] [--fps] [--frames N] [--plot PART/ID ...]
//   [--cones] [--no-panels] [--max-fps F] [--camera-target X Y Z] [--camera-distance M]
//   [--camera-yaw DEG] [--camera-pitch DEG]
// The interactive viewer (tools/viewer, docs/viewer.md).
#include <cstdio>
#include <memory>

#include "engine/core/error.h"
#include "tools/periskin/command.h"
#include "tools/viewer/viewer.h"

namespace periskin::cli {
namespace {

CommandAction setup(CLI::App& app) {
  auto o = std::make_shared<viewer::ViewerOptions>();
  auto size = std::make_shared<std::string>("1280x800");
  auto target = std::make_shared<std::vector<double>>();
  auto distance = std::make_shared<double>(0.0);
  auto yaw = std::make_shared<double>(0.0);
  auto pitch = std::make_shared<double>(0.0);
  app.add_option("world", o->world, "world file (YAML, see docs/world-files.md)")->required();
  app.add_option("--seed", o->seed, "override the world's seed");
  app.add_option("--out", o->out, "output folder (default: the world's outputs.dir, else out/<world name>_view)");
  app.add_option("--size", *size, "window size WxH in pixels (default 1280x800)");
  app.add_option("--speed", o->speed, "simulated seconds per wall second (default 1; 0 = as fast as possible)")
      ->check(CLI::Range(0.0, 1000.0));
  app.add_flag("--paused", o->start_paused, "start paused (space plays)");
  app.add_option("--script", o->script, "input script: timed mouse/key/screenshot/close events (docs/viewer.md)");
  auto* shot = app.add_option("--screenshot", o->screenshot, "save one screenshot (PNG) at --after SEC, then close");
  app.add_option("--after", o->after_s, "simulated seconds before --screenshot (default 0)")
      ->check(CLI::Range(0.0, 1.0e6))
      ->needs(shot);
  app.add_option("--log", o->log, "JSON Lines log: one object per frame (time, fps, objects, activations)");
  app.add_flag("--fps", o->print_fps, "print the frame rate every 2 s");
  app.add_option("--frames", o->frames, "close after this many frames (e.g. to measure the frame rate with --paused)")
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
  app.add_option("--max-fps", o->max_fps, "frame-rate cap (default 60; 0 = none)")->check(CLI::Range(0.0, 1000.0));
  app.add_option("--plot", o->plot, "taxels PART/ID to plot (and show receptive fields of, with --cones)");
  app.add_flag("--cones", o->cones, "draw the receptive-field cones of the plotted taxels");
  auto* no_panels = app.add_flag("--no-panels", "hide the panels and the colour bar (key h toggles)");
  auto* t = app.add_option("--camera-target", *target, "orbit target X Y Z in the world (m)")->expected(3);
  auto* d = app.add_option("--camera-distance", *distance, "orbit distance (m)")->check(CLI::Range(0.05, 1000.0));
  auto* y = app.add_option("--camera-yaw", *yaw, "orbit yaw about +z (deg; the eye is at +x for 0)");
  auto* p = app.add_option("--camera-pitch", *pitch, "orbit pitch (deg, -89..89)")->check(CLI::Range(-89.0, 89.0));
  app.footer(
      "Mouse: left drag on an object moves it, elsewhere orbits; right/middle drag pans; wheel "
      "zooms; ctrl+click on the skin plots a taxel. Keys: space play/pause, n step, r reset, "
      "a/e/o avoid/reach/off, l learning, c cones, h panels, p or F12 screenshot, +/- speed, "
      "q or Esc quit. Needs an X display (headless: xvfb-run).\n"
      "Exit codes: 0 window closed, 2 bad input (world file, script, arguments), 1 other "
      "failure (no display).");
  return [=] {
    viewer::ViewerOptions opts = *o;
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
      throw core::InputError("--size: expected WxH in pixels (64..8192), got '" + *size + "'");
    opts.width = w;
    opts.height = h;
    opts.panels = no_panels->count() == 0;
    if (t->count()) opts.camera_target = *target;
    if (d->count()) opts.camera_distance = *distance;
    if (y->count()) opts.camera_yaw_deg = *yaw;
    if (p->count()) opts.camera_pitch_deg = *pitch;
    return viewer::run_viewer(opts);
  };
}

PERISKIN_CLI_COMMAND("view", "open a world in the interactive viewer (window, mouse, panels)", setup);

}  // namespace
}  // namespace periskin::cli
