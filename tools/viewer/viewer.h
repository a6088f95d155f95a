// The interactive viewer (`periskin view WORLD.yaml`): a GLFW window that runs a world at
// real time x speed (or as fast as it can), draws it with engine/render (the eye cameras'
// renderer) plus the skin's taxels coloured by PPS activation and pressure, and lets the
// user orbit/pan/zoom, drag objects, switch controller behaviour and learning, and watch
// eye-camera images and activation plots in Dear ImGui panels. docs/viewer.md is the user
// guide (keys, mouse, panels, flags, the input script).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace periskin::viewer {

struct ViewerOptions {
  std::filesystem::path world;
  std::optional<uint64_t> seed;
  std::filesystem::path out;  ///< output folder (summary.json, plugin outputs, screenshots)
  int width = 1280;           ///< window pixels
  int height = 800;
  double speed = 1.0;         ///< simulated s per wall s; 0 = as fast as possible
  double max_fps = 60.0;      ///< frame cap; 0 = none
  bool start_paused = false;
  bool panels = true;
  bool print_fps = false;
  std::filesystem::path script;      ///< input script (input_script.h)
  std::filesystem::path screenshot;  ///< with after_s: one capture, then close
  double after_s = 0.0;              ///< simulated s
  std::filesystem::path log;         ///< JSON Lines, one object per frame
  int64_t frames = 0;                ///< > 0: close after this many frames (benchmarks)
  std::vector<std::string> plot;     ///< taxels "<part>/<id>" selected at start
  bool cones = false;                ///< receptive fields of selected taxels
  // Camera (orbit_camera.h); unset = framed on the skin (or the robots) automatically.
  std::optional<std::vector<double>> camera_target;  ///< x y z, m
  std::optional<double> camera_distance;             ///< m
  std::optional<double> camera_yaw_deg;
  std::optional<double> camera_pitch_deg;
};

/// Runs until the window is closed (exit code 0). Throws core::InputError for a bad world,
/// script or option and core::Error when no window can be opened (no display).
int run_viewer(const ViewerOptions& options);

}  // namespace periskin::viewer
