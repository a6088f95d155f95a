// periskin capture WORLD.yaml [--camera left|right|both] [--frames N | --every SEC] --out DIR
//
// Runs a world with the robot's eye cameras (an extra instance of the camera plugin,
// `capture_camera`, publishing on capture/<camera>/{image,depth}) and writes, per frame k:
//   DIR/frame_<k>_<camera>.png        colour (8-bit RGB)
//   DIR/frame_<k>_<camera>_depth.png  depth (16-bit grey, millimetres, 0 = background)
//   DIR/frame_<k>.json                step, time, per camera the files, intrinsics (with K),
//                                     X_WC and X_RC (position, quaternion [w,x,y,z], 4x4),
//                                     and the ground-truth pose and velocity of every body
//                                     (objects and robot links) and every robot's joints
// and DIR/capture.json (the world, seed, cameras and the list of frames). Same world and
// seed: the same bytes in every file.
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "engine/bus/msgs/image.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/render/png_file.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

struct CaptureOptions {
  std::string world;
  std::string camera = "both";
  std::optional<int64_t> frames;
  std::optional<double> every;
  std::string out;
  std::optional<uint64_t> seed;
  bool no_depth = false;
};

nlohmann::json pose_json(const Pose& X) {
  const Quat q(X.linear());
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    m.push_back({X.matrix()(r, 0), X.matrix()(r, 1), X.matrix()(r, 2), X.matrix()(r, 3)});
  }
  const Vec3 p = X.translation();
  return {{"p", {p.x(), p.y(), p.z()}}, {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}}, {"matrix", m}};
}

Pose pose_of(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return make_pose(p, q.normalized().toRotationMatrix());
}

nlohmann::json intrinsics_json(const msgs::PinholeIntrinsics& k) {
  return {{"width", k.width},
          {"height", k.height},
          {"fx", k.fx},
          {"fy", k.fy},
          {"cx", k.cx},
          {"cy", k.cy},
          {"K", {{k.fx, 0.0, k.cx}, {0.0, k.fy, k.cy}, {0.0, 0.0, 1.0}}},
          {"distortion_k1k2p1p2k3", k.distortion},
          {"near_clip", k.near_clip},
          {"far_clip", k.far_clip},
          {"pixel_convention",
           "u = fx x/z + cx, v = fy y/z + cy in the optical frame (+z forward, +x right, +y "
           "down); pixel (i, j) centre at (i + 0.5, j + 0.5)"}};
}

nlohmann::json bodies_json(const world::PhysicsWorld& w) {
  nlohmann::json bodies = nlohmann::json::array();
  for (const world::BodyId id : w.body_ids()) {
    const world::BodyInfo& info = w.info(id);
    const Pose X = w.pose(id);
    const Quat q(X.linear());
    const Vec3 p = X.translation(), v = w.linear_velocity(id), om = w.angular_velocity(id);
    bodies.push_back({{"name", info.name},
                      {"id", id},
                      {"kind", info.kind == world::BodyKind::kObject ? "object" : "robot_link"},
                      {"p_WB", {p.x(), p.y(), p.z()}},
                      {"q_WB_wxyz", {q.w(), q.x(), q.y(), q.z()}},
                      {"v_WB", {v.x(), v.y(), v.z()}},
                      {"w_WB", {om.x(), om.y(), om.z()}}});
  }
  return bodies;
}

nlohmann::json robots_json(const world::PhysicsWorld& w) {
  nlohmann::json robots = nlohmann::json::object();
  for (const std::string& name : w.robot_names()) {
    const robot::SimRobot& r = w.robot(name);
    nlohmann::json joints = nlohmann::json::object();
    const auto names = r.kinematics().dof_names();
    const Eigen::VectorXd q = r.joint_positions();
    for (size_t i = 0; i < names.size(); ++i) joints[names[i]] = q[static_cast<int>(i)];
    robots[name] = {{"X_WR", pose_json(r.root_pose())}, {"joints", joints}};
  }
  return robots;
}

std::string frame_stem(int64_t k) {
  std::ostringstream s;
  s << "frame_" << std::setw(6) << std::setfill('0') << k;
  return s.str();
}

int capture(const CaptureOptions& o) {
  world::WorldSpec spec = world::load_world_file(o.world);
  if (o.seed) spec.seed = *o.seed;
  if (spec.robots.empty()) {
    throw core::InputError(o.world + ": capture needs a robot with cameras; the world has none");
  }
  if (o.every && *o.every < spec.physics.time_step) {
    throw core::InputError("--every: expected at least the time step (" +
                           std::to_string(spec.physics.time_step) + " s), got " +
                           std::to_string(*o.every));
  }
  std::vector<std::string> cameras;
  if (o.camera == "both") {
    cameras = {"left", "right"};
  } else {
    cameras = {o.camera};
  }
  world::PluginSpec cam;
  cam.type = "camera";
  cam.name = "capture_camera";
  cam.rate_hz = o.every ? 1.0 / *o.every : 0.0;
  cam.priority = 1000000;  // after every other PostStep plugin
  YAML::Node params(YAML::NodeType::Map);
  for (const auto& c : cameras) params["cameras"].push_back(c);
  params["topic_prefix"] = "capture";
  params["depth"] = !o.no_depth;
  cam.params = params;
  cam.line = 0;
  spec.plugins.push_back(cam);
  const int64_t max_frames = o.frames ? *o.frames : (o.every ? -1 : 1);

  const std::filesystem::path out = o.out;
  std::filesystem::create_directories(out);
  runner::Simulation sim(std::move(spec), out);
  struct Subs {
    std::string camera;
    bus::Subscription<msgs::Image> color, depth;
  };
  std::vector<Subs> subs;
  for (const auto& c : cameras) {
    subs.push_back({c, sim.bus().subscribe<msgs::Image>("capture/" + c + "/image"),
                    sim.bus().subscribe<msgs::Image>("capture/" + c + "/depth")});
  }
  nlohmann::json index_frames = nlohmann::json::array();
  nlohmann::json camera_info = nlohmann::json::object();
  int64_t k = 0;
  const double end_t = sim.spec().duration;
  while (max_frames < 0 ? sim.world().time() < end_t - 1e-12 : k < max_frames) {
    sim.step();
    nlohmann::json frame_cams = nlohmann::json::object();
    bool any = false;
    const std::string stem = frame_stem(k);
    for (Subs& s : subs) {
      auto colors = s.color.take();
      auto depths = o.no_depth ? decltype(colors){} : s.depth.take();
      if (colors.empty()) continue;
      any = true;
      const msgs::Image& img = *colors.back().msg;
      render::ColorImage ci{img.width, img.height, img.data};
      nlohmann::json j = {{"robot", img.robot},
                          {"frame", img.frame},
                          {"image", stem + "_" + s.camera + ".png"},
                          {"intrinsics", intrinsics_json(img.intrinsics)},
                          {"X_WC", pose_json(pose_of(img.p_WC, img.q_WC))},
                          {"X_RC", pose_json(pose_of(img.p_RC, img.q_RC))}};
      render::write_png(out / (stem + "_" + s.camera + ".png"), ci);
      if (!depths.empty()) {
        const msgs::Image& d = *depths.back().msg;
        render::DepthImage di;
        di.width = d.width;
        di.height = d.height;
        di.z_m.resize(static_cast<size_t>(d.width) * d.height);
        std::memcpy(di.z_m.data(), d.data.data(), di.z_m.size() * sizeof(float));
        render::write_depth_png_mm(out / (stem + "_" + s.camera + "_depth.png"), di);
        j["depth"] = stem + "_" + s.camera + "_depth.png";
        j["depth_units"] = "mm (16-bit PNG; 0 = nothing within the clip range)";
      }
      camera_info[s.camera] = {{"robot", img.robot}, {"frame", img.frame},
                               {"intrinsics", intrinsics_json(img.intrinsics)}};
      frame_cams[s.camera] = j;
    }
    if (!any) continue;
    const world::PhysicsWorld& w = sim.world();
    const nlohmann::json frame = {{"frame", k},
                                  {"step", w.step_count() - 1},
                                  {"t", w.time()},
                                  {"cameras", frame_cams},
                                  {"bodies", bodies_json(w)},
                                  {"robots", robots_json(w)}};
    core::write_file_atomic(out / (stem + ".json"), frame.dump(2) + "\n");
    index_frames.push_back({{"frame", k}, {"t", w.time()}, {"json", stem + ".json"}});
    ++k;
  }
  sim.finish();
  const nlohmann::json index = {{"world", sim.spec().file.string()},
                                {"name", sim.spec().name},
                                {"seed", sim.spec().seed},
                                {"cameras", camera_info},
                                {"frames", index_frames}};
  core::write_file_atomic(out / "capture.json", index.dump(2) + "\n");
  std::cout << "periskin: captured " << k << " frame" << (k == 1 ? "" : "s") << " of "
            << cameras.size() << " camera" << (cameras.size() == 1 ? "" : "s") << " into "
            << std::filesystem::absolute(out).lexically_normal().string() << "\n";
  return 0;
}

CommandAction setup(CLI::App& app) {
  auto o = std::make_shared<CaptureOptions>();
  app.add_option("world", o->world, "world file with a robot that has cameras")->required();
  app.add_option("--camera", o->camera, "left, right or both (default both)")
      ->check(CLI::IsMember({"left", "right", "both"}));
  auto* frames = app.add_option("--frames", o->frames,
                                "number of frames (at the camera rate, or every --every s)")
                     ->check(CLI::Range(int64_t{1}, int64_t{1000000}));
  app.add_option("--every", o->every,
                 "seconds of sim time between frames (without --frames: until the world's "
                 "duration)")
      ->check(CLI::Range(1e-6, 1e6));
  (void)frames;
  app.add_option("--out", o->out, "output folder")->required();
  app.add_option("--seed", o->seed, "override the world's seed");
  app.add_flag("--no-depth", o->no_depth, "colour images only");
  app.footer(
      "Writes frame_<k>_<camera>.png, frame_<k>_<camera>_depth.png (16-bit, mm) and "
      "frame_<k>.json (intrinsics, extrinsics X_WC/X_RC, ground-truth poses of every body, "
      "joints) per frame, and capture.json. Default: one frame.\n"
      "Exit codes: 0 success, 2 bad input, 1 other failure (e.g. no EGL).");
  return [o] { return capture(*o); };
}

PERISKIN_CLI_COMMAND("capture", "render the robot's eye cameras to PNG + JSON (for vision tests)",
                     setup);

}  // namespace
}  // namespace periskin::cli
