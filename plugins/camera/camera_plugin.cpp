// camera: a robot's eye cameras, rendered with OpenGL over EGL (headless).
//
// Senses: what the robot's cameras see — colour and metric depth of the world's objects
// and of every robot's visual geometry (its own body included), rendered as an ideal
// pinhole (engine/render). Stereo: all cameras render the same physics state, so images of
// one call form synchronized pairs.
// Frames: each camera's optical frame C (+z forward, +x right, +y down) is fixed to a robot
// frame F (robots/icub: l_eye, r_eye) at X_FC from the camera description, so the cameras
// follow the neck and eye joints. Images carry X_WC (world) and X_RC (robot root).
// Phase: PostStep. Rate: the plugin's `rate_hz` in the world file when given (an image per
// call); otherwise the description's rate (robots/icub: 30 Hz) on the sim clock.
// Parameters (intrinsics default to the camera description, e.g. robots/icub/cameras.yaml):
//   robot         string       robot carrying the cameras; "" = the world's only robot
//   cameras       string list  cameras to render; [] = every camera of the description
//   camera_file   string       camera description; "" = cameras.yaml beside the robot's URDF
//   width, height int    px    image size override (all cameras)
//   fx, fy, cx, cy double px   pinhole override (all cameras)
//   near_clip, far_clip double m  clip range override
//   color, depth  bool         publish colour images / depth images (default both)
//   topic_prefix  string       topics are <prefix>/<camera>/{image,depth} (default "camera")
//   hidden        string list  bodies not drawn (objects or "<robot>/<link>")
//   lighting      bool         shade with a directional light (default true); false: flat colours
//   lod_max_error_px double px levels of detail of robot visual meshes (simplified once, at
//                              configure, to 0.25-8 mm in steps of sqrt(2)): each is drawn at
//                              the coarsest level whose error is at most this many pixels at
//                              its nearest depth (default 0.5); 0 = always full resolution
// Output: msgs::Image on <prefix>/<camera>/image ("rgb8") and <prefix>/<camera>/depth
// ("32FC1", z in m, 0 = background); see engine/bus/msgs/image.h.
#include <chrono>
#include <cstring>
#include <memory>
#include <vector>

#include "engine/bus/msgs/image.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/render/camera_description.h"
#include "engine/render/egl_context.h"
#include "engine/render/renderer.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/rate_schedule.h"
#include "engine/world/world_scene.h"

namespace periskin::plugins {

class CameraPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("robot", ParamType::kString, "robot carrying the cameras; empty: the only robot").def("");
    s.add("cameras", ParamType::kStringList, "cameras to render; empty: all of the description")
        .def_node(YAML::Load("[]"));
    s.add("camera_file", ParamType::kString,
          "camera description (YAML); empty: cameras.yaml beside the robot's URDF")
        .def("");
    s.add("width", ParamType::kInt, "image width (given: overrides the description)").unit("px").range(1, 8192).def(320);
    s.add("height", ParamType::kInt, "image height (given: overrides the description)").unit("px").range(1, 8192).def(240);
    s.add("fx", ParamType::kDouble, "focal length (given: overrides the description)").unit("px").range(1e-3, 1e6).def(257.34);
    s.add("fy", ParamType::kDouble, "focal length (given: overrides the description)").unit("px").range(1e-3, 1e6).def(257.34);
    s.add("cx", ParamType::kDouble, "principal point (given: overrides the description)").unit("px").range(-1e5, 1e5).def(160.0);
    s.add("cy", ParamType::kDouble, "principal point (given: overrides the description)").unit("px").range(-1e5, 1e5).def(120.0);
    s.add("near_clip", ParamType::kDouble, "near clip distance (given: overrides the description)").unit("m").range(1e-5, 1e3).def(0.02);
    s.add("far_clip", ParamType::kDouble, "far clip distance (given: overrides the description)").unit("m").range(1e-4, 1e6).def(20.0);
    s.add("color", ParamType::kBool, "publish colour images").def(true);
    s.add("depth", ParamType::kBool, "publish depth images").def(true);
    s.add("topic_prefix", ParamType::kString, "topics <prefix>/<camera>/{image,depth}").def("camera");
    s.add("hidden", ParamType::kStringList, "bodies not drawn").def_node(YAML::Load("[]"));
    s.add("lighting", ParamType::kBool, "directional light; false: flat colours").def(true);
    s.add("lod_max_error_px", ParamType::kDouble,
          "largest image error of a robot mesh's level of detail; 0: full resolution")
        .unit("px").range(0.0, 100.0).def(0.5);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const plugin::Params& p = ctx.params();
    world::PhysicsWorld& w = ctx.world();
    if (ctx.world_spec().mode == world::RunMode::kRealRobot) {
      // The real robot's cameras publish there (through its adapter); rendered images of an
      // unstepped world would only shadow them.
      throw core::InputError("camera: renders the simulated world, not available in real-robot "
                             "mode (the robot adapter publishes the real eye images)");
    }
    robot_ = p.get_string("robot");
    const auto robots = w.robot_names();
    if (robot_.empty()) {
      if (robots.size() != 1) {
        p.fail("robot", "the robot carrying the cameras (the world has " +
                            std::to_string(robots.size()) + " robots)");
      }
      robot_ = robots.front();
    } else if (!w.has_robot(robot_)) {
      p.fail("robot", "a robot of the world ('" + robot_ + "' is none)");
    }
    std::filesystem::path file = p.get_string("camera_file");
    if (file.empty()) {
      file = render::camera_file_beside(w.robot(robot_).model().urdf_file);
      if (file.empty()) {
        p.fail("camera_file", "a camera description (no cameras.yaml beside " +
                                  w.robot(robot_).model().urdf_file.string() + ")");
      }
    } else if (file.is_relative()) {
      file = ctx.world_spec().file.parent_path() / file;
    }
    const auto described = render::load_camera_descriptions(file);
    std::vector<std::string> names = p.get_strings("cameras");
    if (names.empty()) {
      for (const auto& [name, d] : described) names.push_back(name);
    }
    const std::string prefix = p.get_string("topic_prefix");
    for (const std::string& name : names) {
      auto it = described.find(name);
      if (it == described.end()) {
        std::string list;
        for (const auto& [n, d] : described) list += (list.empty() ? "" : ", ") + n;
        p.fail("cameras", "cameras of " + file.string() + " (" + list + "), got '" + name + "'");
      }
      Camera cam;
      cam.d = it->second;
      render::CameraIntrinsics& k = cam.d.intrinsics;
      if (p.given("width")) k.width = static_cast<int>(p.get_int("width"));
      if (p.given("height")) k.height = static_cast<int>(p.get_int("height"));
      if (p.given("fx")) k.fx = p.get_double("fx");
      if (p.given("fy")) k.fy = p.get_double("fy");
      if (p.given("cx")) k.cx = p.get_double("cx");
      if (p.given("cy")) k.cy = p.get_double("cy");
      if (p.given("near_clip")) k.near_clip = p.get_double("near_clip");
      if (p.given("far_clip")) k.far_clip = p.get_double("far_clip");
      if (!(k.far_clip > k.near_clip)) p.fail("far_clip", "far_clip > near_clip");
      try {
        (void)w.frame_pose(robot_, cam.d.frame);
      } catch (const core::Error&) {
        p.fail("cameras", "cameras on frames of robot '" + robot_ + "' (camera '" + name +
                              "' is on '" + cam.d.frame + "', which it lacks)");
      }
      if (p.get_bool("color")) cam.color_pub = ctx.bus().advertise<msgs::Image>(prefix + "/" + name + "/image");
      if (p.get_bool("depth")) cam.depth_pub = ctx.bus().advertise<msgs::Image>(prefix + "/" + name + "/depth");
      cameras_.push_back(std::move(cam));
    }
    with_color_ = p.get_bool("color");
    with_depth_ = p.get_bool("depth");
    // Rate: the world file's rate_hz for this plugin when given, else the description's.
    double world_rate = 0;
    const world::PluginSpec* block = nullptr;
    for (const auto& ps : ctx.world_spec().plugins) {
      if (ps.name == ctx.instance_name()) {
        world_rate = ps.rate_hz;
        block = &ps;
      }
    }
    const double rate = world_rate > 0 ? 0.0 : std::min(cameras_.front().d.rate_hz, 1.0 / w.time_step());
    own_rate_hz_ = rate;
    schedule_ = std::make_unique<runner::RateSchedule>(rate, w.time_step());
    world::WorldSceneOptions so;
    so.hidden = p.get_strings("hidden");
    lod_max_error_px_ = p.get_double("lod_max_error_px");
    if (lod_max_error_px_ > 0) so.mesh_lod_errors_m = world::WorldSceneOptions::camera_lod_errors_m();
    scene_ = std::make_unique<world::WorldScene>(so);
    // GL: a headless context of our own (fails here, at configure, with one clear message).
    // The runner locates only bad input; a machine without EGL is not bad input (exit 1), so
    // the message is located here.
    try {
      context_ = std::make_unique<render::EglContext>();
      renderer_ = std::make_unique<render::Renderer>();
    } catch (const core::InputError&) {
      throw;
    } catch (const core::Error& e) {
      throw core::Error(core::location_prefix(ctx.world_spec().file.string(), block ? block->line : 0,
                                              block ? block->column : 0) +
                        "plugin '" + ctx.instance_name() + "': " + e.what());
    }
    for (Camera& c : cameras_) {
      c.target = std::make_unique<render::RenderTarget>(c.d.intrinsics.width, c.d.intrinsics.height);
    }
    lighting_ = p.get_bool("lighting");
  }

  void post_step(plugin::PostStepContext& ctx) override {
    if (own_rate_hz_ > 0 && !schedule_->due(ctx.step())) return;
    const auto t0 = std::chrono::steady_clock::now();
    const world::PhysicsWorld& w = ctx.world();
    context_->make_current();
    scene_->update(w);
    scene_->scene().lighting = lighting_;
    scene_->scene().lod_max_error_px = lod_max_error_px_;
    const robot::SimRobot& robot = w.robot(robot_);
    const Pose X_WR = robot.root_pose();
    // All cameras first, then the read-backs: llvmpipe rasterizes one image on its threads
    // while the next one's vertices are processed.
    std::vector<render::CameraView> views(cameras_.size());
    for (std::size_t i = 0; i < cameras_.size(); ++i) {
      Camera& c = cameras_[i];
      views[i].intrinsics = c.d.intrinsics;
      views[i].X_WC = w.frame_pose(robot_, c.d.frame) * c.d.X_FC;
      renderer_->render(scene_->scene(), views[i], *c.target);
    }
    for (std::size_t i = 0; i < cameras_.size(); ++i) {
      Camera& c = cameras_[i];
      const render::CameraView& view = views[i];
      msgs::Image m = header(c, view, X_WR);
      if (with_color_) {
        c.target->read_color(color_);
        msgs::Image img = m;
        img.encoding = "rgb8";
        img.step = view.intrinsics.width * 3;
        img.data = color_.rgb;
        c.color_pub.publish(std::move(img));
      }
      if (with_depth_) {
        c.target->read_depth(depth_);
        m.encoding = "32FC1";
        m.step = view.intrinsics.width * 4;
        m.data.resize(depth_.z_m.size() * 4);
        std::memcpy(m.data.data(), depth_.z_m.data(), m.data.size());
        c.depth_pub.publish(std::move(m));
      }
      ++c.frames;
    }
    ++renders_;
    render_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  nlohmann::json summary() const override {
    nlohmann::json cams = nlohmann::json::object();
    for (const Camera& c : cameras_) {
      cams[c.d.name] = {{"frame", c.d.frame}, {"frames", c.frames},
                        {"width", c.d.intrinsics.width}, {"height", c.d.intrinsics.height},
                        {"fx", c.d.intrinsics.fx}, {"fy", c.d.intrinsics.fy},
                        {"cx", c.d.intrinsics.cx}, {"cy", c.d.intrinsics.cy}};
    }
    return {{"robot", robot_},
            {"cameras", cams},
            {"renders", renders_},
            {"own_rate_hz", own_rate_hz_},
            {"egl_platform", context_ ? context_->platform() : ""},
            {"gl_renderer", context_ ? context_->gl_renderer() : ""},
            {"render_wall_ms_mean", renders_ ? 1e3 * render_wall_s_ / renders_ : 0.0}};
  }

 private:
  struct Camera {
    render::CameraDescription d;
    std::unique_ptr<render::RenderTarget> target;
    bus::Publisher<msgs::Image> color_pub, depth_pub;
    int64_t frames = 0;
  };

  msgs::Image header(const Camera& c, const render::CameraView& view, const Pose& X_WR) const {
    msgs::Image m;
    m.camera = c.d.name;
    m.robot = robot_;
    m.frame = c.d.frame;
    m.frame_index = c.frames;
    m.width = view.intrinsics.width;
    m.height = view.intrinsics.height;
    const render::CameraIntrinsics& k = view.intrinsics;
    m.intrinsics = {k.width, k.height, k.fx, k.fy, k.cx, k.cy, k.near_clip, k.far_clip, k.distortion};
    m.p_WC = view.X_WC.translation();
    m.q_WC = Quat(view.X_WC.linear());
    const Pose X_RC = X_WR.inverse() * view.X_WC;
    m.p_RC = X_RC.translation();
    m.q_RC = Quat(X_RC.linear());
    return m;
  }

  std::string robot_;
  std::vector<Camera> cameras_;
  bool with_color_ = true, with_depth_ = true, lighting_ = true;
  double own_rate_hz_ = 0;
  double lod_max_error_px_ = 0.5;
  std::unique_ptr<runner::RateSchedule> schedule_;
  std::unique_ptr<world::WorldScene> scene_;
  std::unique_ptr<render::EglContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  render::ColorImage color_;
  render::DepthImage depth_;
  int64_t renders_ = 0;
  double render_wall_s_ = 0;
};

PERISKIN_PLUGIN(CameraPlugin, "camera", "renders the robot's eye cameras (colour and depth)")

}  // namespace periskin::plugins
