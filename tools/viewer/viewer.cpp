// The interactive viewer: see viewer.h and docs/viewer.md.
//
// Senses (bus, its own subscriptions, taken once per frame): <pps prefix>/<part>/activations
// (msgs::TaxelActivations, of the first pps instance's prefix), skin/<part>/pressure
// (msgs::SkinPressure), camera/<camera>/image (msgs::Image, rgb8), controller/<instance>/state
// (msgs::ControllerState). Steers (bus): controller/<instance>/behaviour
// (msgs::ControllerBehaviour), <pps prefix>/command (msgs::PpsCommand: learning_on/off, reset,
// save, load); and the PhysicsWorld directly between steps (object drag, object_drag.h).
// Frames: the world W; the camera is an OrbitCamera (optical frame, +z forward, +y down).
// Timing: each frame advances the simulation by (wall time since the last frame) x speed
// (at most kMaxLagS behind; speed 0: as many steps as fit in one frame interval), then
// draws. The input script's times are simulated seconds.
#include "tools/viewer/viewer.h"

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>  // GL 3.3 core from glvnd's libOpenGL, as engine/render
#include <EGL/egl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/bus/bus.h"
#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/image.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/render/png_file.h"
#include "engine/render/renderer.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "engine/world/world_scene.h"
#include "tools/viewer/input_script.h"
#include "tools/viewer/object_drag.h"
#include "tools/viewer/orbit_camera.h"
#include "tools/viewer/skin_overlay.h"

namespace periskin::viewer {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kMaxLagS = 0.25;       // simulated time the viewer may fall behind, at most
constexpr double kPlotWindowS = 10.0;   // s of activation history in the plots
constexpr double kSelectRadius = 0.02;  // m: ctrl+click selects the taxel within this

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string& glfw_last_error() {
  static std::string e;
  return e;
}

void glfw_error(int code, const char* text) {
  glfw_last_error() = std::string(text ? text : "") + " (GLFW error " + std::to_string(code) + ")";
}

struct ControllerLink {
  std::string instance;
  std::string behaviour;  ///< last known (param, then state messages)
  std::string mode;
  double activation = 0.0;
  double threshold = 0.4;
  bus::Publisher<msgs::ControllerBehaviour> pub;
};

struct LearnerLink {
  std::string instance;
  std::string prefix;
  bool learning = true;
  bus::Publisher<msgs::PpsCommand> pub;
};

struct CameraPanel {
  std::string name;
  int width = 0, height = 0;
  std::shared_ptr<const msgs::Image> latest;
  bool dirty = false;
  GLuint texture = 0;
};

struct PlotSeries {
  TaxelRef taxel;
  std::deque<std::pair<double, double>> samples;  // (t, activation)
};

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& o) : o_(o) {
    spec_ = world::load_world_file(o.world);
    if (o.seed) spec_.seed = *o.seed;
    out_ = !o.out.empty()                  ? o.out
           : !spec_.outputs.dir.empty()    ? spec_.outputs.dir
                                           : std::filesystem::path("out") / (spec_.name + "_view");
    if (!o.script.empty()) script_ = read_input_script(o.script);
    if (!o.screenshot.empty()) {
      ScriptEvent shot;
      shot.t = o.after_s;
      shot.kind = ScriptEvent::Kind::kScreenshot;
      shot.arg = o.screenshot.string();
      ScriptEvent close = shot;
      close.kind = ScriptEvent::Kind::kClose;
      // After the script's events at the same time.
      auto at = std::upper_bound(script_.begin(), script_.end(), shot.t,
                                 [](double t, const ScriptEvent& e) { return t < e.t; });
      at = script_.insert(at, shot);
      script_.insert(at + 1, close);
    }
    if (!o.log.empty()) {
      if (o.log.has_parent_path()) std::filesystem::create_directories(o.log.parent_path());
      log_.open(o.log);
      if (!log_) throw core::InputError(o.log.string() + ": --log: expected a writable file");
    }
    playing_ = !o.start_paused;
    speed_ = o.speed;
    panels_ = o.panels;
    cones_ = o.cones;
    init_display();  // before the world is built: no display fails fast, with one message
    open_window();
    build_simulation();
    for (const auto& label : o.plot) select(label, /*strict=*/true);
    frame_camera();
  }

  ~Viewer() {
    make_window_current();
    for (auto& c : cameras_)
      if (c.texture) glDeleteTextures(1, &c.texture);
    if (imgui_) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
    renderer_.reset();
    if (window_) glfwDestroyWindow(window_);
    if (glfw_) glfwTerminate();
  }

  int run() {
    const auto t0 = Clock::now();
    auto last = t0;
    auto last_fps_print = t0;
    int64_t frames_since_print = 0;
    while (!glfwWindowShouldClose(window_) && !close_requested_ && (o_.frames <= 0 || frames_ < o_.frames)) {
      glfwPollEvents();
      const auto now = Clock::now();
      const double wall_dt = std::chrono::duration<double>(now - last).count();
      last = now;
      advance(wall_dt);
      draw_frame();
      ++frames_;
      ++frames_since_print;
      frame_times_.push_back(wall_dt);
      if (frame_times_.size() > 60) frame_times_.pop_front();
      write_log_line(seconds_since(t0));
      if (o_.print_fps && seconds_since(last_fps_print) >= 2.0) {
        const double f = frames_since_print / seconds_since(last_fps_print);
        std::printf("periskin: view: %.1f fps, t = %.2f s, %.2fx real time\n", f,
                    sim_->world().time(), rtf());
        std::fflush(stdout);
        last_fps_print = Clock::now();
        frames_since_print = 0;
      }
      if (o_.max_fps > 0.0) {
        const double frame_s = 1.0 / o_.max_fps;
        const double spent = std::chrono::duration<double>(Clock::now() - now).count();
        if (spent < frame_s) std::this_thread::sleep_for(std::chrono::duration<double>(frame_s - spent));
      }
    }
    const double wall = seconds_since(t0);
    const double sim_t = sim_->world().time();
    sim_->finish();
    core::write_file_atomic(out_ / "summary.json", sim_->summary().dump(2) + "\n");
    std::printf(
        "periskin: view: window closed: %lld frames in %.1f s (%.1f fps, %dx%d, %s), %.2f s "
        "simulated (%.2fx real time)\nresults: %s\n",
        static_cast<long long>(frames_), wall, frames_ / std::max(wall, 1e-9), fb_w_, fb_h_,
        gl_renderer_.c_str(), sim_t, sim_t / std::max(wall, 1e-9),
        std::filesystem::absolute(out_).lexically_normal().string().c_str());
    return 0;
  }

 private:
  // ---------------------------------------------------------------- simulation
  void build_simulation() {
    drag_ = ObjectDrag();
    subs_act_.clear();
    subs_pressure_.clear();
    subs_image_.clear();
    subs_state_.clear();
    controllers_.clear();
    learners_.clear();
    sim_.reset();
    if (window_) glfwMakeContextCurrent(nullptr);
    sim_ = std::make_unique<runner::Simulation>(spec_, out_);
    // An eye-camera plugin renders with its own EGL context, current on this thread.
    egl_in_use_ = eglGetCurrentContext() != EGL_NO_CONTEXT;
    make_window_current();
    bus::Bus& bus = sim_->bus();
    overlay_ = std::make_unique<SkinOverlay>(spec_, sim_->world());
    scene_ = std::make_unique<world::WorldScene>();
    for (const auto& p : spec_.plugins) {
      const std::string instance = p.name.empty() ? p.type : p.name;
      if (p.type == "controller") {
        ControllerLink c;
        c.instance = instance;
        c.behaviour = p.params && p.params["behaviour"] ? p.params["behaviour"].as<std::string>() : "avoid";
        if (p.params && p.params["threshold"]) c.threshold = p.params["threshold"].as<double>();
        c.pub = bus.advertise<msgs::ControllerBehaviour>("controller/" + instance + "/behaviour");
        subs_state_.emplace_back(controllers_.size(),
                                 bus.subscribe<msgs::ControllerState>("controller/" + instance + "/state"));
        controllers_.push_back(std::move(c));
      } else if (p.type == "pps") {
        LearnerLink l;
        l.instance = instance;
        l.prefix = p.params && p.params["topic_prefix"] ? p.params["topic_prefix"].as<std::string>() : "pps";
        if (p.params && p.params["learning"]) l.learning = p.params["learning"].as<bool>();
        l.pub = bus.advertise<msgs::PpsCommand>(l.prefix + "/command");
        learners_.push_back(std::move(l));
      }
    }
    threshold_ = controllers_.empty() ? 0.4 : controllers_.front().threshold;
    const std::string act_prefix = learners_.empty() ? "pps" : learners_.front().prefix;
    std::vector<CameraPanel> cameras;
    for (const bus::TopicBase* t : bus.topics()) {
      const std::string& n = t->name();
      if (t->type() == msgs::TaxelActivations::kType && n.rfind(act_prefix + "/", 0) == 0) {
        subs_act_.push_back(bus.subscribe<msgs::TaxelActivations>(n));
      } else if (t->type() == msgs::SkinPressure::kType) {
        subs_pressure_.push_back(bus.subscribe<msgs::SkinPressure>(n));
      } else if (t->type() == msgs::Image::kType && n.size() > 6 && n.compare(n.size() - 6, 6, "/image") == 0) {
        CameraPanel c;
        c.name = n;
        for (auto& old : cameras_)
          if (old.name == n) std::swap(c.texture, old.texture);
        cameras.push_back(std::move(c));
        subs_image_.push_back(bus.subscribe<msgs::Image>(n));
      }
    }
    for (auto& old : cameras_)
      if (old.texture) glDeleteTextures(1, &old.texture);
    cameras_ = std::move(cameras);
    for (auto& s : plots_) s.samples.clear();
    sim_budget_ = 0.0;
    rtf_wall_ = 0.0;
    rtf_sim_ = 0.0;
  }

  double rtf() const { return rtf_wall_ > 0 ? rtf_sim_ / rtf_wall_ : 0.0; }

  void take_messages() {
    for (auto& s : subs_act_)
      for (const auto& e : s.take()) {
        overlay_->on_activations(*e);
        for (auto& p : plots_) {
          if (overlay_->parts()[static_cast<size_t>(p.taxel.part)].name != e->part) continue;
          p.samples.emplace_back(e.stamp.t, overlay_->activation(p.taxel));
        }
      }
    for (auto& s : subs_pressure_)
      for (const auto& e : s.take()) overlay_->on_pressure(*e);
    for (size_t i = 0; i < subs_image_.size(); ++i) {
      auto m = subs_image_[i].take_latest();
      if (m && m->encoding == "rgb8") {
        cameras_[i].latest = m;
        cameras_[i].dirty = true;
      }
    }
    for (auto& [ci, s] : subs_state_)
      for (const auto& e : s.take()) {
        controllers_[ci].behaviour = e->behaviour;
        controllers_[ci].mode = e->mode;
        controllers_[ci].activation = e->activation;
      }
    const double t = sim_->world().time();
    for (auto& p : plots_)
      while (!p.samples.empty() && p.samples.front().first < t - kPlotWindowS) p.samples.pop_front();
  }

  /// Steps the simulation for one frame; fires due script events.
  void advance(double wall_dt) {
    if (reset_requested_) {
      reset_requested_ = false;
      std::vector<std::string> selected;
      for (const auto& p : plots_) selected.push_back(overlay_->label(p.taxel));
      build_simulation();
      plots_.clear();
      for (const auto& s : selected) select(s, false);
    }
    const auto t0 = Clock::now();
    const double dt = sim_->world().time_step();
    const double frame_budget_s = o_.max_fps > 0 ? 1.0 / o_.max_fps : 1.0 / 30.0;
    if (playing_ && speed_ > 0.0) sim_budget_ = std::min(sim_budget_ + wall_dt * speed_, kMaxLagS);
    const double sim_t0 = sim_->world().time();
    if (egl_in_use_) glfwMakeContextCurrent(nullptr);
    while (true) {
      if (fire_due_events()) break;  // a screenshot or close waits for this frame's draw
      if (reset_requested_) break;
      const bool want = step_once_ || (playing_ && (speed_ <= 0.0 || sim_budget_ >= dt * 0.5));
      if (!want) break;
      if (seconds_since(t0) > frame_budget_s) break;
      drag_.apply(sim_->world());
      sim_->step();
      if (playing_ && speed_ > 0.0) sim_budget_ -= dt;
      step_once_ = false;
    }
    take_messages();
    rtf_sim_ += sim_->world().time() - sim_t0;
    rtf_wall_ += wall_dt;
    if (rtf_wall_ > 2.0) {
      rtf_sim_ *= 0.5;
      rtf_wall_ *= 0.5;
    }
  }

  /// Fires the script events due now; true when one needs the frame drawn first.
  bool fire_due_events() {
    if (frame_event_pending_) return true;
    const double t = sim_->world().time();
    const double eps = 0.5 * sim_->world().time_step();
    while (next_event_ < script_.size() && script_[next_event_].t <= t + eps) {
      const ScriptEvent& e = script_[next_event_];
      if (e.kind == ScriptEvent::Kind::kScreenshot || e.kind == ScriptEvent::Kind::kClose) {
        frame_event_pending_ = true;
        return true;
      }
      ++next_event_;
      double u = e.u, v = e.v;
      if (e.at_world_point) {
        bool ok = false;
        const ImVec2 s = to_screen(Vec3(e.x, e.y, e.z), &ok);
        u = s.x;
        v = s.y;
      }
      switch (e.kind) {
        case ScriptEvent::Kind::kMouseDown:
          cursor_ = {u, v};
          mouse_down(e.button, u, v, /*ctrl=*/false);
          break;
        case ScriptEvent::Kind::kMouseMove:
          mouse_move(u, v);
          break;
        case ScriptEvent::Kind::kMouseUp:
          mouse_up(e.button);
          break;
        case ScriptEvent::Kind::kKey:
          key(e.arg);
          break;
        case ScriptEvent::Kind::kSelect:
          select(e.arg, /*strict=*/true);
          break;
        default:
          break;
      }
    }
    return false;
  }

  /// After a frame is drawn: the pending screenshot/close events of the script.
  void after_frame_events() {
    if (!frame_event_pending_) return;
    frame_event_pending_ = false;
    const double t = sim_->world().time();
    const double eps = 0.5 * sim_->world().time_step();
    while (next_event_ < script_.size() && script_[next_event_].t <= t + eps) {
      const ScriptEvent& e = script_[next_event_];
      if (e.kind == ScriptEvent::Kind::kScreenshot) {
        save_screenshot(e.arg);
      } else if (e.kind == ScriptEvent::Kind::kClose) {
        close_requested_ = true;
        ++next_event_;
        return;
      } else {
        break;  // an input event at the same time: fired before the next step
      }
      ++next_event_;
    }
  }

  // ---------------------------------------------------------------- input
  void key(const std::string& k) {
    if (k == "space") {
      playing_ = !playing_;
    } else if (k == "n") {
      playing_ = false;
      step_once_ = true;
    } else if (k == "r") {
      reset_requested_ = true;  // at the start of the next advance(), outside any drawing
    } else if (k == "c") {
      cones_ = !cones_;
    } else if (k == "h") {
      panels_ = !panels_;
    } else if (k == "p" || k == "f12") {
      char name[64];
      std::snprintf(name, sizeof name, "screenshot_%03d.png", screenshot_count_ + 1);
      save_screenshot_next_frame_ = (out_ / name).string();
    } else if (k == "q") {
      close_requested_ = true;
    } else if (k == "a") {
      set_behaviour("avoid");
    } else if (k == "e") {
      set_behaviour("reach");
    } else if (k == "o") {
      set_behaviour("off");
    } else if (k == "l") {
      const bool on = learners_.empty() ? true : !learners_.front().learning;
      for (size_t i = 0; i < learners_.size(); ++i) set_learning(i, on);
    } else if (k == "plus") {
      speed_ = speed_ <= 0.0 ? 0.0 : std::min(speed_ * 2.0, 64.0);
    } else if (k == "minus") {
      speed_ = speed_ <= 0.0 ? 8.0 : std::max(speed_ / 2.0, 1.0 / 64.0);
    }
  }

  void set_behaviour(const std::string& b, int only = -1) {
    for (size_t i = 0; i < controllers_.size(); ++i) {
      if (only >= 0 && static_cast<size_t>(only) != i) continue;
      // The shown behaviour comes back on controller/<instance>/state (a round trip).
      controllers_[i].pub.publish(msgs::ControllerBehaviour{b});
    }
  }

  void set_learning(size_t i, bool on) {
    learners_[i].pub.publish(msgs::PpsCommand{on ? "learning_on" : "learning_off", ""});
    learners_[i].learning = on;
  }

  void select(const std::string& label, bool strict) {
    const auto slash = label.rfind('/');
    std::optional<TaxelRef> t;
    if (slash != std::string::npos) {
      try {
        t = overlay_->find(label.substr(0, slash), std::stoi(label.substr(slash + 1)));
      } catch (const std::exception&) {
        t.reset();
      }
    }
    if (!t) {
      if (!strict) return;
      std::string parts;
      for (const auto& p : overlay_->parts()) parts += (parts.empty() ? "" : ", ") + p.name;
      throw core::InputError("taxel '" + label + "': expected <part>/<id> of a skin part of the world (parts: " +
                             (parts.empty() ? "none" : parts) + ")");
    }
    toggle_selection(*t, /*add_only=*/true);
  }

  void toggle_selection(const TaxelRef& t, bool add_only = false) {
    for (size_t i = 0; i < plots_.size(); ++i)
      if (plots_[i].taxel == t) {
        if (!add_only) plots_.erase(plots_.begin() + static_cast<long>(i));
        return;
      }
    plots_.push_back(PlotSeries{t, {}});
  }

  /// Window pixels -> framebuffer pixels.
  double sx() const { return win_w_ > 0 ? static_cast<double>(fb_w_) / win_w_ : 1.0; }
  double sy() const { return win_h_ > 0 ? static_cast<double>(fb_h_) / win_h_ : 1.0; }
  Ray ray_at(double u, double v) const { return camera_.ray(fb_w_, fb_h_, u * sx(), v * sy()); }

  void mouse_down(MouseButton b, double u, double v, bool ctrl) {
    cursor_ = {u, v};
    if (b == MouseButton::kLeft) {
      const Ray r = ray_at(u, v);
      if (ctrl) {
        const world::RayHit hit = sim_->world().ray_cast(r.origin_W, r.origin_W + 100.0 * r.direction_W);
        if (hit.hit) {
          if (auto t = overlay_->nearest(sim_->world(), hit.p_W, kSelectRadius)) toggle_selection(*t);
        }
        gesture_ = Gesture::kNone;
        return;
      }
      const Vec3 forward = camera_.X_WC().linear().col(2);
      gesture_ = drag_.begin(sim_->world(), r, forward) ? Gesture::kDrag : Gesture::kOrbit;
    } else {
      gesture_ = Gesture::kPan;
    }
  }

  void mouse_move(double u, double v) {
    const double du = u - cursor_.x(), dv = v - cursor_.y();
    cursor_ = {u, v};
    switch (gesture_) {
      case Gesture::kOrbit:
        camera_.orbit(du, dv);
        break;
      case Gesture::kPan:
        camera_.pan(win_h_, du, dv);
        break;
      case Gesture::kDrag:
        drag_.move(ray_at(u, v));
        break;
      default:
        break;
    }
  }

  void mouse_up(MouseButton) {
    if (gesture_ == Gesture::kDrag) drag_.end(sim_->world());
    gesture_ = Gesture::kNone;
  }

  static Viewer* self(GLFWwindow* w) { return static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

  static void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
    Viewer* v = self(w);
    if (action == GLFW_PRESS && v->imgui_ && ImGui::GetIO().WantCaptureMouse) return;
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    const MouseButton b = button == GLFW_MOUSE_BUTTON_LEFT    ? MouseButton::kLeft
                          : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::kRight
                                                              : MouseButton::kMiddle;
    if (action == GLFW_PRESS) v->mouse_down(b, x, y, (mods & GLFW_MOD_CONTROL) != 0);
    if (action == GLFW_RELEASE) v->mouse_up(b);
  }
  static void on_cursor(GLFWwindow* w, double x, double y) { self(w)->mouse_move(x, y); }
  static void on_scroll(GLFWwindow* w, double, double dy) {
    if (self(w)->imgui_ && ImGui::GetIO().WantCaptureMouse) return;
    self(w)->camera_.zoom(dy);
  }
  static void on_key(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    if (self(w)->imgui_ && ImGui::GetIO().WantCaptureKeyboard) return;
    static const std::map<int, std::string> names = {
        {GLFW_KEY_SPACE, "space"}, {GLFW_KEY_N, "n"},       {GLFW_KEY_R, "r"},
        {GLFW_KEY_C, "c"},         {GLFW_KEY_H, "h"},       {GLFW_KEY_P, "p"},
        {GLFW_KEY_Q, "q"},         {GLFW_KEY_ESCAPE, "q"},  {GLFW_KEY_A, "a"},
        {GLFW_KEY_E, "e"},         {GLFW_KEY_O, "o"},       {GLFW_KEY_L, "l"},
        {GLFW_KEY_EQUAL, "plus"},  {GLFW_KEY_KP_ADD, "plus"}, {GLFW_KEY_MINUS, "minus"},
        {GLFW_KEY_KP_SUBTRACT, "minus"}, {GLFW_KEY_F12, "f12"}};
    const auto it = names.find(key);
    if (it != names.end()) self(w)->key(it->second);
  }

  // ---------------------------------------------------------------- window
  void frame_camera() {
    Vec3 c = Vec3::Zero();
    int n = 0;
    for (size_t pi = 0; pi < overlay_->parts().size(); ++pi) {
      const auto& taxels = overlay_->parts()[pi].layout.taxels();
      for (size_t i = 0; i < taxels.size(); ++i) {
        Vec3 p, nn;
        overlay_->taxel_W(sim_->world(), {static_cast<int>(pi), static_cast<int>(i)}, p, nn);
        c += p;
        ++n;
      }
    }
    if (n == 0) {
      for (const auto id : sim_->world().body_ids()) {
        c += sim_->world().pose(id).translation();
        ++n;
      }
    }
    camera_.target_W = n ? Vec3(c / n) : Vec3::Zero();
    camera_.distance = 0.9;
    camera_.yaw = 200.0 * M_PI / 180.0;
    camera_.pitch = 25.0 * M_PI / 180.0;
    if (o_.camera_target) {
      const auto& t = *o_.camera_target;
      if (t.size() != 3) throw core::InputError("--camera-target: expected 3 numbers x y z (m)");
      camera_.target_W = Vec3(t[0], t[1], t[2]);
    }
    if (o_.camera_distance) camera_.distance = *o_.camera_distance;
    if (o_.camera_yaw_deg) camera_.yaw = *o_.camera_yaw_deg * M_PI / 180.0;
    if (o_.camera_pitch_deg) camera_.pitch = *o_.camera_pitch_deg * M_PI / 180.0;
  }

  void init_display() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
      throw core::Error(
          "view: no display: DISPLAY is not set, so no window can be opened (run it on an X "
          "display, or headless under Xvfb: xvfb-run -s '-screen 0 1280x800x24' periskin view "
          "WORLD.yaml)");
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit())
      throw core::Error("view: cannot open the display '" + std::string(display ? display : "") +
                        "': " + glfw_last_error());
    glfw_ = true;
  }

  void open_window() {
    const char* display = std::getenv("DISPLAY");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const std::string title = "periskin view: " + spec_.name;
    window_ = glfwCreateWindow(o_.width, o_.height, title.c_str(), nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw core::Error("view: cannot open a " + std::to_string(o_.width) + "x" + std::to_string(o_.height) +
                        " OpenGL 3.3 core window on display '" + std::string(display ? display : "") +
                        "': " + glfw_last_error());
    }
    make_window_current();
    glfwSwapInterval(0);
    glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);  // for script events before the first frame
    glfwGetWindowSize(window_, &win_w_, &win_h_);
    glfwSetWindowUserPointer(window_, this);
    glfwSetMouseButtonCallback(window_, on_mouse_button);
    glfwSetCursorPosCallback(window_, on_cursor);
    glfwSetScrollCallback(window_, on_scroll);
    glfwSetKeyCallback(window_, on_key);
    const GLubyte* r = glGetString(GL_RENDERER);
    gl_renderer_ = r ? reinterpret_cast<const char*>(r) : "unknown";
    renderer_ = std::make_unique<render::Renderer>();
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini: the same layout on every start
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_, /*install_callbacks=*/true);  // chains ours
    ImGui_ImplOpenGL3_Init("#version 330");
    imgui_ = true;
  }

  // ---------------------------------------------------------------- drawing
  /// GLX and EGL contexts cannot both be current on one thread: the plugins' EGL context
  /// (eye cameras) is released before ours is made current, and ours before stepping.
  void make_window_current() {
    if (!window_) return;
    if (eglGetCurrentContext() != EGL_NO_CONTEXT)
      eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    glfwMakeContextCurrent(window_);
  }

  void draw_frame() {
    if (egl_in_use_) make_window_current();
    glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
    glfwGetWindowSize(window_, &win_w_, &win_h_);
    if (fb_w_ <= 0 || fb_h_ <= 0) return;  // minimised
    const world::PhysicsWorld& w = sim_->world();
    scene_->update(w);
    render::Scene s = scene_->scene();
    overlay_->append_items(w, s);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    renderer_->render_to_bound_framebuffer(s, camera_.view(fb_w_, fb_h_), 0, 0, true);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_overlays();
    if (panels_) draw_panels();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (!save_screenshot_next_frame_.empty()) {
      save_screenshot(save_screenshot_next_frame_);
      save_screenshot_next_frame_.clear();
    }
    after_frame_events();
    glfwSwapBuffers(window_);
  }

  void save_screenshot(const std::filesystem::path& file) {
    render::ColorImage img;
    img.width = fb_w_;
    img.height = fb_h_;
    std::vector<std::uint8_t> rows(static_cast<size_t>(fb_w_) * fb_h_ * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, fb_w_, fb_h_, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    img.rgb.resize(rows.size());
    const size_t stride = static_cast<size_t>(fb_w_) * 3;
    for (int j = 0; j < fb_h_; ++j)  // GL row 0 is the bottom
      std::copy_n(&rows[static_cast<size_t>(fb_h_ - 1 - j) * stride], stride, &img.rgb[static_cast<size_t>(j) * stride]);
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    render::write_png(file, img);
    ++screenshot_count_;
    std::printf("periskin: view: screenshot %s (t = %.3f s)\n", file.string().c_str(), sim_->world().time());
    std::fflush(stdout);
  }

  ImVec2 to_screen(const Vec3& p_W, bool* ok) const {
    double z = 0;
    const Eigen::Vector2d uv = camera_.project(fb_w_, fb_h_, p_W, &z);
    *ok = z > 0.02;
    return ImVec2(static_cast<float>(uv.x() / sx()), static_cast<float>(uv.y() / sy()));
  }

  void line_3d(ImDrawList* dl, const Vec3& a, const Vec3& b, ImU32 col, float width = 1.5f) const {
    bool oa = false, ob = false;
    const ImVec2 pa = to_screen(a, &oa), pb = to_screen(b, &ob);
    if (oa && ob) dl->AddLine(pa, pb, col, width);
  }

  void draw_overlays() {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const world::PhysicsWorld& w = sim_->world();
    if (cones_) {
      for (const auto& p : plots_) {
        Vec3 apex, n;
        overlay_->taxel_W(w, p.taxel, apex, n);
        const auto& part = overlay_->parts()[static_cast<size_t>(p.taxel.part)];
        const Vec3 a = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
        const Vec3 b = n.cross(a);
        const double h = part.rf_range * std::cos(part.rf_half_angle);
        const double r = part.rf_range * std::sin(part.rf_half_angle);
        const Eigen::Vector3f c3 = activation_colour(overlay_->activation(p.taxel));
        const ImU32 col = IM_COL32(static_cast<int>(c3.x() * 255), static_cast<int>(c3.y() * 255),
                                   static_cast<int>(c3.z() * 255), 255);
        constexpr int kSeg = 24;
        for (int k = 0; k < kSeg; ++k) {
          const double t0 = 2 * M_PI * k / kSeg, t1 = 2 * M_PI * (k + 1) / kSeg;
          const Vec3 q0 = apex + h * n + r * (std::cos(t0) * a + std::sin(t0) * b);
          const Vec3 q1 = apex + h * n + r * (std::cos(t1) * a + std::sin(t1) * b);
          line_3d(dl, q0, q1, col);
          if (k % 3 == 0) line_3d(dl, apex, q0, col);
        }
      }
    }
    if (drag_.active()) {
      line_3d(dl, drag_.grabbed_point_W(w), drag_.target_W(), IM_COL32(255, 230, 0, 255), 2.0f);
    }
    for (const auto& p : plots_) {  // selected taxels: a ring
      Vec3 q, n;
      overlay_->taxel_W(w, p.taxel, q, n);
      bool ok = false;
      const ImVec2 s = to_screen(q, &ok);
      if (ok) dl->AddCircle(s, 7.0f, IM_COL32(255, 255, 255, 255), 12, 2.0f);
    }
    if (panels_ && !overlay_->parts().empty()) draw_colour_bar(dl);
  }

  void draw_colour_bar(ImDrawList* dl) {
    const float x0 = static_cast<float>(win_w_) - 60.0f, x1 = x0 + 18.0f;
    const float y0 = 40.0f, y1 = y0 + 260.0f;
    dl->AddText(ImVec2(x0 - 60.0f, y0 - 30.0f), IM_COL32(0, 0, 0, 255), "PPS activation");
    constexpr int kSeg = 32;
    for (int k = 0; k < kSeg; ++k) {
      const double a_top = 1.0 - static_cast<double>(k) / kSeg, a_bot = 1.0 - static_cast<double>(k + 1) / kSeg;
      auto col = [](double a) {
        const Eigen::Vector3f c = activation_colour(a);
        return IM_COL32(static_cast<int>(c.x() * 255), static_cast<int>(c.y() * 255), static_cast<int>(c.z() * 255), 255);
      };
      const float ya = y0 + (y1 - y0) * k / kSeg, yb = y0 + (y1 - y0) * (k + 1) / kSeg;
      dl->AddRectFilledMultiColor(ImVec2(x0, ya), ImVec2(x1, yb), col(a_top), col(a_top), col(a_bot), col(a_bot));
    }
    dl->AddRect(ImVec2(x0, y0), ImVec2(x1, y1), IM_COL32(0, 0, 0, 255));
    for (int k = 0; k <= 4; ++k) {
      const float y = y1 - (y1 - y0) * k / 4.0f;
      char txt[16];
      std::snprintf(txt, sizeof txt, "%.2f", k / 4.0);
      dl->AddLine(ImVec2(x1, y), ImVec2(x1 + 4, y), IM_COL32(0, 0, 0, 255));
      dl->AddText(ImVec2(x1 + 6, y - 7), IM_COL32(0, 0, 0, 255), txt);
    }
    const float yt = y1 - (y1 - y0) * static_cast<float>(threshold_);
    dl->AddLine(ImVec2(x0 - 6, yt), ImVec2(x1, yt), IM_COL32(255, 255, 255, 255), 2.0f);
    dl->AddText(ImVec2(x0 - 40, yt - 7), IM_COL32(255, 255, 255, 255), "thr");
    const Eigen::Vector3f s = kSilentColour;
    dl->AddRectFilled(ImVec2(x0, y1 + 10), ImVec2(x1, y1 + 24),
                      IM_COL32(static_cast<int>(s.x() * 255), static_cast<int>(s.y() * 255), static_cast<int>(s.z() * 255), 255));
    dl->AddText(ImVec2(x1 + 6, y1 + 10), IM_COL32(0, 0, 0, 255), "0");
    const Eigen::Vector3f p0 = pressure_colour(1), p1 = pressure_colour(255);
    dl->AddRectFilledMultiColor(
        ImVec2(x0, y1 + 30), ImVec2(x1, y1 + 60),
        IM_COL32(static_cast<int>(p1.x() * 255), static_cast<int>(p1.y() * 255), static_cast<int>(p1.z() * 255), 255),
        IM_COL32(static_cast<int>(p1.x() * 255), static_cast<int>(p1.y() * 255), static_cast<int>(p1.z() * 255), 255),
        IM_COL32(static_cast<int>(p0.x() * 255), static_cast<int>(p0.y() * 255), static_cast<int>(p0.z() * 255), 255),
        IM_COL32(static_cast<int>(p0.x() * 255), static_cast<int>(p0.y() * 255), static_cast<int>(p0.z() * 255), 255));
    dl->AddText(ImVec2(x0 - 10, y1 + 62), IM_COL32(0, 0, 0, 255), "pressure");
  }

  void draw_panels() {
    const world::PhysicsWorld& w = sim_->world();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_Once);
    ImGui::Begin("periskin");
    double mean_dt = 0;
    for (double d : frame_times_) mean_dt += d;
    const double fps = frame_times_.empty() || mean_dt <= 0 ? 0.0 : frame_times_.size() / mean_dt;
    ImGui::Text("%s   t = %.2f s", spec_.name.c_str(), w.time());
    ImGui::Text("%.1f fps, %.2fx real time", fps, rtf());
    ImGui::TextDisabled("%s", gl_renderer_.c_str());
    if (ImGui::Button(playing_ ? "Pause" : "Play")) key("space");
    ImGui::SameLine();
    if (ImGui::Button("Step")) key("n");
    ImGui::SameLine();
    if (ImGui::Button("Reset")) key("r");
    ImGui::SameLine();
    if (ImGui::Button("Screenshot")) key("p");
    bool max_speed = speed_ <= 0.0;
    if (ImGui::Checkbox("as fast as possible", &max_speed)) speed_ = max_speed ? 0.0 : 1.0;
    if (!max_speed) {
      float s = static_cast<float>(speed_);
      if (ImGui::SliderFloat("speed", &s, 1.0f / 64, 64.0f, "%.3gx", ImGuiSliderFlags_Logarithmic))
        speed_ = s;
    }
    ImGui::Separator();
    ImGui::Checkbox("activation", &overlay_->show_activation);
    ImGui::SameLine();
    ImGui::Checkbox("pressure", &overlay_->show_pressure);
    ImGui::SameLine();
    ImGui::Checkbox("RF cones", &cones_);
    for (size_t pi = 0; pi < overlay_->parts().size(); ++pi)
      ImGui::Text("%-12s max a %.2f  max p %.0f", overlay_->parts()[pi].name.c_str(),
                  overlay_->max_activation(static_cast<int>(pi)), overlay_->max_pressure(static_cast<int>(pi)));
    for (size_t i = 0; i < controllers_.size(); ++i) {
      ControllerLink& c = controllers_[i];
      ImGui::Separator();
      ImGui::Text("controller %s: %s", c.instance.c_str(), c.mode.c_str());
      ImGui::PushID(static_cast<int>(i));
      for (const char* b : {"avoid", "reach", "off"}) {
        if (ImGui::RadioButton(b, c.behaviour == b)) set_behaviour(b, static_cast<int>(i));
        ImGui::SameLine();
      }
      ImGui::NewLine();
      ImGui::PopID();
    }
    for (size_t i = 0; i < learners_.size(); ++i) {
      LearnerLink& l = learners_[i];
      ImGui::Separator();
      ImGui::PushID(1000 + static_cast<int>(i));
      bool on = l.learning;
      const std::string label = "learning (" + l.instance + ")";
      if (ImGui::Checkbox(label.c_str(), &on)) set_learning(i, on);
      if (ImGui::Button("forget")) l.pub.publish(msgs::PpsCommand{"reset", ""});
      ImGui::SameLine();
      static char path[512] = "";
      if (path[0] == 0) std::snprintf(path, sizeof path, "%s", std::filesystem::absolute(out_ / "viewer_model.json").lexically_normal().string().c_str());
      if (ImGui::Button("save")) l.pub.publish(msgs::PpsCommand{"save", "", path});
      ImGui::SameLine();
      if (ImGui::Button("load")) l.pub.publish(msgs::PpsCommand{"load", "", path});
      ImGui::InputText("model", path, sizeof path);
      ImGui::PopID();
    }
    ImGui::Separator();
    ImGui::TextWrapped("Drag objects with the left button; ctrl+click the skin to plot a taxel; "
                       "left drag elsewhere orbits, right drag pans, wheel zooms.");
    if (drag_.active()) ImGui::Text("dragging %s", w.info(drag_.body()).name.c_str());
    ImGui::End();

    if (!plots_.empty()) {
      ImGui::SetNextWindowPos(ImVec2(8, static_cast<float>(win_h_) - 200), ImGuiCond_Once);
      ImGui::SetNextWindowSize(ImVec2(420, 190), ImGuiCond_Once);
      ImGui::Begin("activations");
      for (size_t i = 0; i < plots_.size(); ++i) {
        const auto& p = plots_[i];
        std::vector<float> v;
        v.reserve(p.samples.size());
        for (const auto& s : p.samples) v.push_back(static_cast<float>(s.second));
        if (v.empty()) v.push_back(0.0f);
        char overlay[96];
        std::snprintf(overlay, sizeof overlay, "%s  %.2f", overlay_->label(p.taxel).c_str(), overlay_->activation(p.taxel));
        ImGui::PushID(static_cast<int>(i));
        ImGui::PlotLines("##a", v.data(), static_cast<int>(v.size()), 0, overlay, 0.0f, 1.0f,
                         ImVec2(ImGui::GetContentRegionAvail().x, 60));
        const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
        const float y = hi.y - (hi.y - lo.y) * static_cast<float>(threshold_);
        ImGui::GetWindowDrawList()->AddLine(ImVec2(lo.x, y), ImVec2(hi.x, y), IM_COL32(255, 80, 80, 255), 1.5f);
        ImGui::PopID();
      }
      ImGui::TextDisabled("last %.0f s; red: threshold %.2f", kPlotWindowS, threshold_);
      ImGui::End();
    }

    if (!cameras_.empty()) {
      ImGui::SetNextWindowPos(ImVec2(static_cast<float>(win_w_) - 440, static_cast<float>(win_h_) - 220), ImGuiCond_Once);
      ImGui::Begin("eye cameras", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
      for (size_t i = 0; i < cameras_.size(); ++i) {
        CameraPanel& c = cameras_[i];
        upload(c);
        if (!c.texture) continue;
        if (i % 2) ImGui::SameLine();
        const float scale = 200.0f / std::max(c.width, 1);
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(c.texture)),
                     ImVec2(c.width * scale, c.height * scale));
      }
      ImGui::End();
    }
  }

  static void upload(CameraPanel& c) {
    if (!c.dirty || !c.latest) return;
    c.dirty = false;
    if (!c.texture) {
      glGenTextures(1, &c.texture);
      glBindTexture(GL_TEXTURE_2D, c.texture);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glBindTexture(GL_TEXTURE_2D, c.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, c.latest->step / 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, c.latest->width, c.latest->height, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, c.latest->data.data());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    c.width = c.latest->width;
    c.height = c.latest->height;
  }

  // ---------------------------------------------------------------- log
  void write_log_line(double wall_s) {
    if (!log_) return;
    const world::PhysicsWorld& w = sim_->world();
    nlohmann::json j;
    j["frame"] = frames_;
    j["t"] = w.time();
    j["wall_s"] = wall_s;
    double mean_dt = 0;
    for (double d : frame_times_) mean_dt += d;
    j["fps"] = mean_dt > 0 ? frame_times_.size() / mean_dt : 0.0;
    j["playing"] = playing_;
    j["speed"] = speed_;
    j["drag"] = drag_.active() ? nlohmann::json(w.info(drag_.body()).name) : nlohmann::json(nullptr);
    nlohmann::json objects = nlohmann::json::object();
    for (const auto id : w.body_ids()) {
      const auto& info = w.info(id);
      if (info.kind != world::BodyKind::kObject || info.motion == world::Motion::kStatic) continue;
      const Vec3 p = w.pose(id).translation();
      objects[info.name] = {p.x(), p.y(), p.z()};
    }
    j["objects"] = objects;
    nlohmann::json act = nlohmann::json::object(), pr = nlohmann::json::object();
    for (size_t pi = 0; pi < overlay_->parts().size(); ++pi) {
      act[overlay_->parts()[pi].name] = overlay_->max_activation(static_cast<int>(pi));
      pr[overlay_->parts()[pi].name] = overlay_->max_pressure(static_cast<int>(pi));
    }
    j["max_activation"] = act;
    j["max_pressure"] = pr;
    nlohmann::json sel = nlohmann::json::object();
    for (const auto& p : plots_) {
      Vec3 q, n;
      overlay_->taxel_W(w, p.taxel, q, n);
      sel[overlay_->label(p.taxel)] = {{"activation", overlay_->activation(p.taxel)},
                                       {"p_W", {q.x(), q.y(), q.z()}},
                                       {"n_W", {n.x(), n.y(), n.z()}}};
    }
    j["selected"] = sel;
    nlohmann::json ctl = nlohmann::json::object();
    for (const auto& c : controllers_) ctl[c.instance] = {{"behaviour", c.behaviour}, {"mode", c.mode}};
    j["controllers"] = ctl;
    nlohmann::json learn = nlohmann::json::object();
    for (const auto& l : learners_) learn[l.instance] = l.learning;
    j["learning"] = learn;
    log_ << j.dump() << "\n";
    log_.flush();
  }

  enum class Gesture { kNone, kOrbit, kPan, kDrag };

  ViewerOptions o_;
  world::WorldSpec spec_;
  std::filesystem::path out_;
  std::unique_ptr<runner::Simulation> sim_;
  std::unique_ptr<world::WorldScene> scene_;
  std::unique_ptr<SkinOverlay> overlay_;
  std::vector<bus::Subscription<msgs::TaxelActivations>> subs_act_;
  std::vector<bus::Subscription<msgs::SkinPressure>> subs_pressure_;
  std::vector<bus::Subscription<msgs::Image>> subs_image_;
  std::vector<std::pair<size_t, bus::Subscription<msgs::ControllerState>>> subs_state_;
  std::vector<ControllerLink> controllers_;
  std::vector<LearnerLink> learners_;
  std::vector<CameraPanel> cameras_;
  std::vector<PlotSeries> plots_;
  double threshold_ = 0.4;

  std::vector<ScriptEvent> script_;
  size_t next_event_ = 0;
  bool frame_event_pending_ = false;
  bool close_requested_ = false;
  bool reset_requested_ = false;
  std::string save_screenshot_next_frame_;
  int screenshot_count_ = 0;

  GLFWwindow* window_ = nullptr;
  bool glfw_ = false;
  bool egl_in_use_ = false;
  bool imgui_ = false;
  std::unique_ptr<render::Renderer> renderer_;
  std::string gl_renderer_;
  int fb_w_ = 0, fb_h_ = 0, win_w_ = 0, win_h_ = 0;
  OrbitCamera camera_;
  ObjectDrag drag_;
  Gesture gesture_ = Gesture::kNone;
  Eigen::Vector2d cursor_ = Eigen::Vector2d::Zero();

  bool playing_ = true;
  bool step_once_ = false;
  double speed_ = 1.0;
  double sim_budget_ = 0.0;
  double rtf_sim_ = 0.0, rtf_wall_ = 0.0;
  bool panels_ = true;
  bool cones_ = false;
  int64_t frames_ = 0;
  std::deque<double> frame_times_;
  std::ofstream log_;
};

}  // namespace

int run_viewer(const ViewerOptions& options) {
  Viewer v(options);
  return v.run();
}

}  // namespace periskin::viewer
