// periskin bench render: stereo 320x240 colour + depth frame pairs per second on whatever
// EGL gives (llvmpipe on a machine without a GPU), for
//   icub_eyes            robots/icub in worlds/icub_cameras.yaml, through its own eye cameras
//                        (the camera plugin's default levels of detail);
//   official_front       the official iCub model (../shared/reference, when present) with its
//                        visual meshes at the camera plugin's default levels of detail
//                        (lod_max_error_px = 0.5), seen by a stereo pair 1 m in front of it;
//   official_front_1px   the same with lod_max_error_px = 1;
//   official_front_full  the same at full resolution (lod_max_error_px = 0): the baseline of
//                        the levels of detail, ratio = official_front / official_front_full;
// each with glibc's default malloc settings and with tune_malloc_for_llvmpipe() (the
// same run: every configuration is measured in its own forked child, so one setting cannot
// leak into the other), and the ratio. A pair = render left, render right, read colour and
// depth of both (what the camera plugin does per call). Every repeat runs pairs for about
// 1.5 s x scale (at least 5 pairs).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "engine/render/camera_description.h"
#include "engine/render/egl_context.h"
#include "engine/render/renderer.h"
#include "engine/robot/sim_robot.h"
#include "engine/world/physics_world.h"
#include "engine/world/world_file.h"
#include "engine/world/world_scene.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  if (const char* env = std::getenv("PERISKIN_SOURCE_DIR")) return env;
  return PERISKIN_SOURCE_DIR;
}

fs::path shared_dir() {
  if (const char* env = std::getenv("PERISKIN_SHARED_DIR")) return env;
  return source_dir().parent_path() / "shared";
}

/// The camera plugin's default (plugins/camera, param lod_max_error_px).
constexpr double kCameraLodMaxErrorPx = 0.5;

struct Setup {
  std::unique_ptr<world::PhysicsWorld> world;
  render::CameraView left, right;
  double lod_max_error_px = 0;
};


Setup icub_eyes() {
  const world::WorldSpec spec = world::load_world_file(source_dir() / "worlds/icub_cameras.yaml");
  Setup s;
  s.world = std::make_unique<world::PhysicsWorld>(spec.physics);
  for (const auto& o : spec.objects) s.world->add_object(o);
  for (const auto& r : spec.robots) s.world->add_robot(r, spec.model_paths);
  const auto cams = render::load_camera_descriptions(source_dir() / "robots/icub/cameras.yaml");
  s.left.intrinsics = cams.at("left").intrinsics;
  s.right.intrinsics = cams.at("right").intrinsics;
  s.left.X_WC = s.world->frame_pose("icub", "l_eye");
  s.right.X_WC = s.world->frame_pose("icub", "r_eye");
  s.lod_max_error_px = kCameraLodMaxErrorPx;
  return s;
}

Setup official_front(double lod_max_error_px) {
  const fs::path urdf = shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf";
  Setup s;
  world::PhysicsSpec physics;
  s.world = std::make_unique<world::PhysicsWorld>(physics);
  world::RobotSpec r;
  r.name = "icub";
  r.urdf = urdf;
  r.X_WR = make_pose(Vec3(0, 0, 0.6));
  s.world->add_robot(r, {shared_dir() / "reference"});
  // Optical frames 1 m in front (-x) of the robot at chest height, looking back at it (+x).
  Mat3 R;
  R.col(0) = Vec3(0, 1, 0);   // image right = world +y
  R.col(1) = Vec3(0, 0, -1);  // image down = world -z
  R.col(2) = Vec3(1, 0, 0);   // forward = world +x
  const Pose X_WL = make_pose(Vec3(-1.0, -0.034, 0.55), R);
  s.left.X_WC = X_WL;
  s.right.X_WC = X_WL * make_pose(Vec3(0.068, 0, 0));
  s.lod_max_error_px = lod_max_error_px;
  return s;
}

Setup official_front_lod() { return official_front(kCameraLodMaxErrorPx); }
Setup official_front_lod_1px() { return official_front(1.0); }
Setup official_front_full() { return official_front(0.0); }

struct Result {
  double pairs_per_s = 0;
  double triangles = 0;
  double submit_ms = 0;  // per pair, in Renderer::render (vertex work on llvmpipe)
  double read_ms = 0;    // per pair, in the read-backs (waits for the rasterizer)
  double load_s = 0;     // scene build, with mesh simplification
  bool ok = false;
  char renderer[96] = {0};
  char platform[16] = {0};
};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// In this process: repeats of about `seconds` of stereo pairs each, median pairs/s.
Result measure(Setup (*make)(), bool tune, double seconds, int repeats) {
  render::EglOptions o;
  o.tune_malloc = tune;
  render::EglContext ctx(o);
  render::Renderer renderer;
  Setup s = make();
  world::WorldSceneOptions scene_options;
  if (s.lod_max_error_px > 0) {
    scene_options.mesh_lod_errors_m = world::WorldSceneOptions::camera_lod_errors_m();
  }
  world::WorldScene scene(scene_options);
  scene.scene().lod_max_error_px = s.lod_max_error_px;
  const auto t_load = Clock::now();
  scene.update(*s.world);
  const double load_s = seconds_since(t_load);
  render::RenderTarget left(s.left.intrinsics.width, s.left.intrinsics.height);
  render::RenderTarget right(s.right.intrinsics.width, s.right.intrinsics.height);
  render::ColorImage color;
  render::DepthImage depth;
  double submit_s = 0, read_s = 0;
  auto pair = [&] {
    scene.update(*s.world);
    const auto t0 = Clock::now();
    renderer.render(scene.scene(), s.left, left);
    renderer.render(scene.scene(), s.right, right);
    const auto t1 = Clock::now();
    for (const render::RenderTarget* t : {&left, &right}) {
      t->read_color(color);
      t->read_depth(depth);
    }
    submit_s += std::chrono::duration<double>(t1 - t0).count();
    read_s += seconds_since(t1);
  };
  for (int k = 0; k < 5; ++k) pair();  // uploads, driver warm-up
  std::vector<double> rates;
  long pairs = 0;
  submit_s = read_s = 0;
  for (int rep = 0; rep < std::max(1, repeats); ++rep) {
    const auto t0 = Clock::now();
    int k = 0;
    while (k < 5 || seconds_since(t0) < seconds) {
      pair();
      ++k;
    }
    rates.push_back(k / seconds_since(t0));
    pairs += k;
  }
  std::sort(rates.begin(), rates.end());
  Result r;
  r.pairs_per_s = rates[rates.size() / 2];
  r.triangles = static_cast<double>(renderer.stats().triangles);
  r.submit_ms = 1e3 * submit_s / pairs;
  r.read_ms = 1e3 * read_s / pairs;
  r.load_s = load_s;
  r.ok = true;
  std::snprintf(r.renderer, sizeof r.renderer, "%s", ctx.gl_renderer().c_str());
  std::snprintf(r.platform, sizeof r.platform, "%s", ctx.platform().c_str());
  return r;
}

// measure() in a forked child; the figures come back through a pipe.
Result measure_in_child(Setup (*make)(), bool tune, double seconds, int repeats) {
  int fd[2];
  if (::pipe(fd) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fd[0]);
    Result r;
    try {
      r = measure(make, tune, seconds, repeats);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "periskin bench render: %s\n", e.what());
    }
    const ssize_t n = ::write(fd[1], &r, sizeof r);
    ::_exit(n == sizeof r ? 0 : 1);
  }
  ::close(fd[1]);
  Result r;
  const ssize_t n = ::read(fd[0], &r, sizeof r);
  ::close(fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (n != sizeof r) return {};
  return r;
}

nlohmann::json render_bench(const BenchOptions& opt) {
  const double seconds = 1.5 * opt.scale;
  const int repeats = 3;
  nlohmann::json j;
  // No GL in this process: a forked child must not inherit a driver's threads.
  struct Case {
    const char* name;
    Setup (*make)();
    bool available;
  };
  const bool have_official =
      fs::exists(shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf");
  for (const Case& c : {Case{"icub_eyes", icub_eyes, true},
                        Case{"official_front", official_front_lod, have_official},
                        Case{"official_front_1px", official_front_lod_1px, have_official},
                        Case{"official_front_full", official_front_full, have_official}}) {
    if (!c.available) {
      j[c.name] = {{"skipped", "no " + (shared_dir() / "reference/iCub").string()}};
      continue;
    }
    // Children alternate (default, tuned, default, ...) so that load from elsewhere on the
    // machine hits both alike; the figure of each is the median over its children.
    std::vector<Result> plains, tuneds;
    for (int k = 0; k < 3; ++k) {
      plains.push_back(measure_in_child(c.make, false, seconds, repeats));
      tuneds.push_back(measure_in_child(c.make, true, seconds, repeats));
    }
    auto median = [](std::vector<Result> v) {
      std::sort(v.begin(), v.end(),
                [](const Result& a, const Result& b) { return a.pairs_per_s < b.pairs_per_s; });
      return v[v.size() / 2];
    };
    const Result plain = median(plains), tuned = median(tuneds);
    j[c.name] = {{"stereo_pairs_per_s", tuned.pairs_per_s},
                 {"baseline_default_malloc_pairs_per_s", plain.pairs_per_s},
                 {"ratio_to_baseline", plain.pairs_per_s > 0 ? tuned.pairs_per_s / plain.pairs_per_s : 0.0},
                 {"goal_pairs_per_s", 30.0},
                 {"meets_goal", tuned.pairs_per_s >= 30.0},
                 {"triangles_per_image", tuned.triangles},
                 {"submit_ms_per_pair", tuned.submit_ms},
                 {"read_ms_per_pair", tuned.read_ms},
                 {"scene_build_s", tuned.load_s},
                 {"image", "320x240 colour + depth"},
                 {"seconds_per_repeat", seconds},
                 {"repeats", repeats},
                 {"children_per_setting", 3},
                 {"ok", plain.ok && tuned.ok}};
    if (c.make == official_front_lod) j[c.name]["lod_max_error_px"] = kCameraLodMaxErrorPx;
    if (c.make == official_front_lod_1px) j[c.name]["lod_max_error_px"] = 1.0;
    j["gl_renderer"] = tuned.renderer;
    j["egl_platform"] = tuned.platform;
  }
  if (j.contains("official_front_full") && j["official_front_full"].contains("stereo_pairs_per_s")) {
    const double full = j["official_front_full"]["stereo_pairs_per_s"];
    for (const char* name : {"official_front", "official_front_1px"}) {
      const double lod = j[name]["stereo_pairs_per_s"];
      j[name]["ratio_to_full_resolution"] = full > 0 ? lod / full : 0.0;
    }
  }
  return j;
}

PERISKIN_BENCH("render", "stereo 320x240 colour+depth pairs/s (robots/icub eyes, official meshes), "
                         "with and without the malloc trim setting",
               render_bench);

}  // namespace
}  // namespace periskin::bench
