// periskin bench render: stereo 320x240 colour + depth frame pairs per second on whatever
// EGL gives (llvmpipe on a machine without a GPU), for
//   icub_eyes       robots/icub in worlds/icub_cameras.yaml, through its own eye cameras;
//   official_front  the official iCub model (../shared/reference, when present) with its
//                   visual meshes, seen by a stereo pair 1 m in front of it;
// each with glibc's default malloc settings and with tune_malloc_for_llvmpipe() (the
// same run: every configuration is measured in its own forked child, so one setting cannot
// leak into the other), and the ratio. A pair = render left, read colour and depth, render
// right, read colour and depth (what the camera plugin does per call).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

struct Setup {
  std::unique_ptr<world::PhysicsWorld> world;
  render::CameraView left, right;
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
  return s;
}

Setup official_front() {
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
  return s;
}

struct Result {
  double pairs_per_s = 0;
  double triangles = 0;
  bool ok = false;
  char renderer[96] = {0};
  char platform[16] = {0};
};

// In this process: `frames` stereo pairs per repeat, median pairs/s.
Result measure(Setup (*make)(), bool tune, int frames, int repeats) {
  render::EglOptions o;
  o.tune_malloc = tune;
  render::EglContext ctx(o);
  render::Renderer renderer;
  Setup s = make();
  world::WorldScene scene;
  render::RenderTarget target(s.left.intrinsics.width, s.left.intrinsics.height);
  render::ColorImage color;
  render::DepthImage depth;
  auto pair = [&] {
    scene.update(*s.world);
    for (const render::CameraView* v : {&s.left, &s.right}) {
      renderer.render(scene.scene(), *v, target);
      target.read_color(color);
      target.read_depth(depth);
    }
  };
  for (int k = 0; k < 5; ++k) pair();  // uploads, driver warm-up
  const Timing t = time_repeated(repeats, [&] {
    for (int k = 0; k < frames; ++k) pair();
  });
  Result r{frames / t.median_s, static_cast<double>(renderer.stats().triangles), true};
  std::snprintf(r.renderer, sizeof r.renderer, "%s", ctx.gl_renderer().c_str());
  std::snprintf(r.platform, sizeof r.platform, "%s", ctx.platform().c_str());
  return r;
}

// measure() in a forked child; the figures come back through a pipe.
Result measure_in_child(Setup (*make)(), bool tune, int frames, int repeats) {
  int fd[2];
  if (::pipe(fd) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fd[0]);
    Result r;
    try {
      r = measure(make, tune, frames, repeats);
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
  const int frames = std::max(5, static_cast<int>(60 * opt.scale));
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
                        Case{"official_front", official_front, have_official}}) {
    if (!c.available) {
      j[c.name] = {{"skipped", "no " + (shared_dir() / "reference/iCub").string()}};
      continue;
    }
    // Children alternate (default, tuned, default, ...) so that load from elsewhere on the
    // machine hits both alike; the figure of each is the median over its children.
    std::vector<Result> plains, tuneds;
    for (int k = 0; k < 3; ++k) {
      plains.push_back(measure_in_child(c.make, false, frames, repeats));
      tuneds.push_back(measure_in_child(c.make, true, frames, repeats));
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
                 {"image", "320x240 colour + depth"},
                 {"pairs", frames},
                 {"repeats", repeats},
                 {"children_per_setting", 3},
                 {"ok", plain.ok && tuned.ok}};
    j["gl_renderer"] = tuned.renderer;
    j["egl_platform"] = tuned.platform;
  }
  return j;
}

PERISKIN_BENCH("render", "stereo 320x240 colour+depth pairs/s (robots/icub eyes, official meshes), "
                         "with and without the malloc trim setting",
               render_bench);

}  // namespace
}  // namespace periskin::bench
