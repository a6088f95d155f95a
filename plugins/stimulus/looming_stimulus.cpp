// looming: objects presented one after another toward a chosen body part of a robot, as a
// human experimenter would (Roncone et al. 2016: learning from external objects, and the
// unseen object of the avoidance / reaching demonstrations).
//
// Does: for each approach, spawns a kinematic object (sphere, box, cylinder or capsule, size
// and orientation drawn at random) at a random start in a cone around the part's normal, at
// a random distance from a landing point drawn near the target point; moves it in a straight
// line at a random constant speed until its surface is `stop_distance` from the landing
// point (negative: it presses in), holds it there for `hold_s`, then either takes it away
// (motion `approach`) or moves it back to the start at the same speed (`approach_retreat`);
// pauses; next. The landing point is fixed in the world when the approach starts (the
// experimenter aims at where the part was; a part that moves away is missed).
// Senses (for the records): the object's distance to the part and the physics contacts
// between the object and the robot's links.
//
// Frames: target, normal in the part's frame F (a link or named frame of `robot`); motion
// and records in the world W. Objects are kinematic bodies marked `stimulus` (the skin
// senses them). Randomness: ctx.rng() (same world and seed, same approaches).
// Phase: PreStep (spawn, move, remove), PostStep (records), Finish (CSV files).
// Parameters:
//   robot                string       robot name                                ("icub")
//   frame                string       body part frame F        (required unless `targets`)
//   target               vec3 m       target point on the part's surface, in F ([0,0,0])
//   normal               vec3         outward surface normal at the target, in F ([0,0,1])
//   body_part            string       label in the records                 (= frame)
//   targets              map          several body parts instead of frame/target/normal/
//                                     body_part: {label: {frame, target, normal}}     ({})
//   target_order         string       alternate | random (with targets)     ("alternate")
//   count                int          approaches                       [1, 100000] (10)
//   start_delay_s        double s     before the first approach                  (0.5)
//   pause_s              double s     between approaches                         (1.0)
//   start_distance       [min, max] m start distance from the landing point  ([0.3, 0.5])
//   cone_half_angle_deg  double deg   start directions within this cone around the normal
//                                     (uniform over the solid angle)      [0, 89] (30)
//   landing_radius       double m     landing point within this distance of the target, in
//                                     the tangent plane (uniform over the disk)      (0.02)
//   speed                [min, max] m/s  approach speed                    ([0.1, 0.2])
//   motion               string       approach | approach_retreat   ("approach_retreat")
//   hold_s               double s     time at the landing point                  (0.3)
//   stop_distance        double m     object surface to landing point at the end of the
//                                     approach (< 0: presses in)   [-0.05, 1] (-0.005)
//   shapes               string list  drawn per approach: sphere, box, cylinder, capsule
//                                                                         ([sphere])
//   size                 [min, max] m radius (sphere, cylinder, capsule) or half edge (box);
//                                     cylinders and capsules are 2 x size long ([0.02, 0.04])
//   stimulus             bool         mark the objects as skin stimuli           (true)
//   controller           string       a controller instance whose choices are recorded
//                                     (reaching: did the object touch the part the PPS
//                                     activation selected?); "" = none            ("")
// Topics out: stimulus/events (msgs::ObjectEvent: "spawned", "landed", "contact",
//   "retreating", "removed", with the object's position).
// Records, per approach (summary.json `approaches`, and <out>/<instance>_approaches.csv):
//   body_part; min_distance_m: the smallest distance between the object's surface and the
//   part's surface over the approach, along the line from the object's centre through the
//   moving target point (ray cast, minus the object's extent along the ray; 0 on contact); min_target_distance_m:
//   the same to the target point; contact: the object touched the part's link (physics
//   contacts); robot_contact: it touched any link of the robot; speed_mps / measured_speed_mps;
//   landing_offset_m (landing point to target). With `controller`: selected_part (the part
//   of the controller's first active command during the approach, "" if none) and
//   selected_contact (the object touched that part's link). <out>/<instance>_distances.csv: t, approach,
//   distance to the part at 100 Hz, and its plot <out>/<instance>_distances.png.
#include <cmath>
#include <sstream>

#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/object_event.h"
#include "engine/core/atomic_file.h"
#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/plot_script.h"
#include "plugins/stimulus/shape_extent.h"

namespace periskin::plugins {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A unit vector orthogonal to n.
Vec3 orthogonal(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(a).normalized();
}

}  // namespace

class LoomingStimulus : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("robot", ParamType::kString, "robot name").def(std::string("icub"));
    s.add("frame", ParamType::kString, "body part frame F (or give `targets`)").def(std::string(""));
    s.add("target", ParamType::kVec3, "target point on the part, in F")
        .unit("m").range(-10, 10).def_node(YAML::Load("[0, 0, 0]"));
    s.add("normal", ParamType::kVec3, "outward surface normal at the target, in F")
        .range(-1e3, 1e3).def_node(YAML::Load("[0, 0, 1]"));
    s.add("body_part", ParamType::kString, "label in the records (default: the frame)")
        .def(std::string(""));
    s.add("targets", ParamType::kMap,
          "several body parts: {label: {frame, target, normal}}, presented in turn or at random")
        .def_node(YAML::Load("{}"));
    s.add("target_order", ParamType::kString, "alternate or random (with `targets`)")
        .choices({"alternate", "random"}).def(std::string("alternate"));
    s.add("count", ParamType::kInt, "approaches").range(1, 100000).def(10);
    s.add("start_delay_s", ParamType::kDouble, "before the first approach").unit("s").range(0, 1e6).def(0.5);
    s.add("pause_s", ParamType::kDouble, "between approaches").unit("s").range(0, 1e6).def(1.0);
    s.add("start_distance", ParamType::kDoubleList, "[min, max] start distance from the landing point")
        .unit("m").range(0.01, 10).def_node(YAML::Load("[0.3, 0.5]"));
    s.add("cone_half_angle_deg", ParamType::kDouble, "start directions within this cone around the normal")
        .unit("deg").range(0, 89).def(30.0);
    s.add("landing_radius", ParamType::kDouble, "landing point within this distance of the target")
        .unit("m").range(0, 1).def(0.02);
    s.add("speed", ParamType::kDoubleList, "[min, max] approach speed")
        .unit("m/s").range(1e-4, 10).def_node(YAML::Load("[0.1, 0.2]"));
    s.add("motion", ParamType::kString, "approach or approach_retreat")
        .choices({"approach", "approach_retreat"}).def(std::string("approach_retreat"));
    s.add("hold_s", ParamType::kDouble, "time at the landing point").unit("s").range(0, 1e6).def(0.3);
    s.add("stop_distance", ParamType::kDouble,
          "object surface to landing point at the end of the approach (< 0 presses in)")
        .unit("m").range(-0.05, 1).def(-0.005);
    s.add("shapes", ParamType::kStringList, "shapes drawn per approach: sphere, box, cylinder, capsule")
        .def_node(YAML::Load("[sphere]"));
    s.add("size", ParamType::kDoubleList, "[min, max] radius or half edge")
        .unit("m").range(0.001, 1).def_node(YAML::Load("[0.02, 0.04]"));
    s.add("stimulus", ParamType::kBool, "mark the objects as skin stimuli").def(true);
    s.add("controller", ParamType::kString,
          "controller instance whose selected body part is recorded per approach ('' = none)")
        .def(std::string(""));
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    const robot::SimRobot& r = ctx.robot_param("robot");
    robot_ = r.name();
    const world::Located targets = P.get_node("targets");
    if (targets.node.size() > 0) {
      if (P.given("frame")) P.fail("frame", "either `frame` or `targets`, not both");
      for (const auto& kv : targets.node) {
        const std::string label = kv.first.Scalar();
        world::MapReader m(targets.child(kv.second, label), {"frame", "target", "normal"});
        Target t;
        t.label = label;
        t.frame = m.get("frame").as_string();
        if (!r.kinematics().has_frame(t.frame)) {
          m.get("frame").fail("a frame of robot '" + robot_ + "' (" + t.frame + " is none)");
        }
        if (m.has("target")) t.p_FT = m.at("target").as_vec3();
        if (m.has("normal")) {
          t.n_F = m.at("normal").as_vec3();
          if (t.n_F.norm() < 1e-9) m.at("normal").fail("a nonzero direction");
        }
        m.finish();
        t.n_F.normalize();
        t.body = part_body(ctx.world(), r, t.frame);
        if (t.body < 0) m.get("frame").fail("a frame on a link with collision geometry");
        targets_.push_back(t);
      }
    } else {
      Target t;
      t.frame = P.get_string("frame");
      if (t.frame.empty()) P.fail("frame", "a body part frame (or `targets`)");
      if (!r.kinematics().has_frame(t.frame)) {
        P.fail("frame", "a frame of robot '" + robot_ + "' (" + t.frame + " is none)");
      }
      t.p_FT = P.get_vec3("target");
      t.n_F = P.get_vec3("normal");
      if (t.n_F.norm() < 1e-9) P.fail("normal", "a nonzero direction");
      t.n_F.normalize();
      t.label = P.get_string("body_part");
      if (t.label.empty()) t.label = t.frame;
      t.body = part_body(ctx.world(), r, t.frame);
      if (t.body < 0) P.fail("frame", "a frame on a link with collision geometry");
      targets_.push_back(t);
    }
    random_targets_ = P.get_string("target_order") == "random";
    count_ = static_cast<int>(P.get_int("count"));
    start_delay_ = P.get_double("start_delay_s");
    pause_ = P.get_double("pause_s");
    start_distance_ = range(P, "start_distance");
    cone_ = P.get_double("cone_half_angle_deg") * kPi / 180.0;
    landing_radius_ = P.get_double("landing_radius");
    speed_ = range(P, "speed");
    retreat_ = P.get_string("motion") == "approach_retreat";
    hold_ = P.get_double("hold_s");
    stop_distance_ = P.get_double("stop_distance");
    for (const auto& s : P.get_strings("shapes")) {
      if (s == "sphere") shapes_.push_back(world::ShapeType::kSphere);
      else if (s == "box") shapes_.push_back(world::ShapeType::kBox);
      else if (s == "cylinder") shapes_.push_back(world::ShapeType::kCylinder);
      else if (s == "capsule") shapes_.push_back(world::ShapeType::kCapsule);
      else P.fail("shapes", "sphere, box, cylinder or capsule ('" + s + "' is none)");
    }
    if (shapes_.empty()) P.fail("shapes", "at least one shape");
    size_ = range(P, "size");
    stimulus_ = P.get_bool("stimulus");
    rng_ = std::make_unique<core::RngStream>(ctx.rng());
    events_ = ctx.bus().advertise<msgs::ObjectEvent>("stimulus/events");
    prefix_ = ctx.instance_name();
    next_start_ = start_delay_;
    controller_ = ctx.instance_param("controller", "controller");
    if (!controller_.empty()) {
      controller_states_ = ctx.bus().subscribe<msgs::ControllerState>("controller/" + controller_ + "/state");
    }
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    auto& w = ctx.world();
    const double t = ctx.t(), dt = w.time_step();
    if (!current_ && static_cast<int>(records_.size()) < count_ && t + 1e-9 >= next_start_) {
      spawn(ctx);
    }
    if (!current_) return;
    Approach& a = records_.back();
    const Vec3 p = w.pose(a.id).translation();
    switch (phase_) {
      case Phase::kApproach:
      case Phase::kRetreat: {
        const Vec3 goal = phase_ == Phase::kApproach ? a.p_goal_W : a.p_start_W;
        const Vec3 d = goal - p;
        const double remaining = d.norm();
        if (remaining < 1e-9) {
          w.set_velocity(a.id, Vec3::Zero(), Vec3::Zero());
          if (phase_ == Phase::kApproach) {
            phase_ = Phase::kHold;
            a.t_landed = t;
            events_.publish({a.name, "landed", p});
            phase_t0_ = t;
          } else {
            remove(ctx, a, p);
          }
        } else {
          const double v = std::min(a.speed, remaining / dt);
          w.set_velocity(a.id, d / remaining * v, Vec3::Zero());
        }
        break;
      }
      case Phase::kHold:
        w.set_velocity(a.id, Vec3::Zero(), Vec3::Zero());
        if (t - phase_t0_ + 1e-9 >= hold_) {
          if (retreat_) {
            phase_ = Phase::kRetreat;
            events_.publish({a.name, "retreating", p});
            const Vec3 d = a.p_start_W - p;
            w.set_velocity(a.id, d.normalized() * std::min(a.speed, d.norm() / dt), Vec3::Zero());
          } else {
            remove(ctx, a, p);
          }
        }
        break;
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    std::vector<bus::Envelope<msgs::ControllerState>> states;
    if (controller_states_.valid()) states = controller_states_.take();
    if (!current_) return;
    const auto& w = ctx.world();
    Approach& a = records_.back();
    for (const auto& e : states) {
      if (e.msg->active && a.selected_part.empty() && e.stamp.t >= a.t_start) {
        a.selected_part = e.msg->part;
        const robot::SimRobot& r = w.robot(robot_);
        if (r.kinematics().has_frame(e.msg->frame)) a.selected_body = part_body(w, r, e.msg->frame);
      }
    }
    const Target& tg = targets_[a.target];
    const Pose X_WO = w.pose(a.id);
    const Vec3 c = X_WO.translation();
    const Vec3 p_T = w.frame_pose(robot_, tg.frame) * tg.p_FT;
    const Vec3 to_T = p_T - c;
    const double dT = to_T.norm();
    const Vec3 u = dT > 1e-12 ? Vec3(to_T / dT) : Vec3(-(w.frame_pose(robot_, tg.frame).linear() * tg.n_F));
    const double h = shape_extent(a.shape, X_WO.linear(), u);
    const double d_target = std::max(0.0, dT - h);
    double d_surface = d_target;
    const world::RayHit hit = w.ray_cast(c, c + u * (dT + 0.05), a.id);
    if (hit.hit && w.info(hit.body).robot == robot_) d_surface = std::max(0.0, hit.distance - h);
    bool touching = false, touching_robot = false;
    for (const auto& cp : w.contacts()) {
      const world::BodyId other = cp.a == a.id ? cp.b : (cp.b == a.id ? cp.a : -1);
      if (other < 0) continue;
      if (other == tg.body) touching = true;
      if (other == a.selected_body && a.selected_body >= 0 && !a.selected_contact) {
        a.selected_contact = true;
      }
      if (w.info(other).kind == world::BodyKind::kRobotLink && w.info(other).robot == robot_) touching_robot = true;
    }
    if (touching) {
      d_surface = 0.0;
      if (!a.contact) {
        a.contact = true;
        a.t_contact = ctx.t();
        events_.publish({a.name, "contact", c});
      }
    }
    a.robot_contact = a.robot_contact || touching_robot;
    if (d_surface < a.min_distance) {
      a.min_distance = d_surface;
      a.t_min = ctx.t();
    }
    a.min_target_distance = std::min(a.min_target_distance, d_target);
    if (phase_ == Phase::kApproach) {
      a.t_reach = ctx.t();
      a.p_reach_W = c;
    }
    if (ctx.t() + 1e-9 >= next_sample_) {
      next_sample_ = ctx.t() + 0.01;
      samples_.push_back({ctx.t(), static_cast<int>(records_.size()) - 1, d_surface, d_target});
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    std::ostringstream csv;
    csv.precision(10);
    csv << "approach,name,shape,body_part,t_start,speed_mps,measured_speed_mps,"
           "min_distance_m,min_target_distance_m,t_min,contact,robot_contact,landing_offset_m\n";
    for (size_t i = 0; i < records_.size(); ++i) {
      const auto& a = records_[i];
      csv << i << ',' << a.name << ',' << world::to_string(a.shape.type) << ','
          << targets_[a.target].label << ',' << a.t_start << ',' << a.speed << ',' << measured_speed(a) << ',' << a.min_distance << ','
          << a.min_target_distance << ',' << a.t_min << ',' << (a.contact ? 1 : 0) << ','
          << (a.robot_contact ? 1 : 0) << ',' << a.landing_offset << '\n';
    }
    core::write_file_atomic(ctx.output_dir() / (prefix_ + "_approaches.csv"), csv.str());
    std::ostringstream d;
    d.precision(8);
    d << "t,approach,distance_m,target_distance_m\n";
    for (const auto& s : samples_) d << s.t << ',' << s.approach << ',' << s.d << ',' << s.d_target << '\n';
    const auto distances_csv = ctx.output_dir() / (prefix_ + "_distances.csv");
    core::write_file_atomic(distances_csv, d.str());
    runner::run_plot_script("plot_timeseries.py",
                            {distances_csv.string(), (ctx.output_dir() / (prefix_ + "_distances.png")).string(),
                             "--x", "t", "--y", "distance_m", "--group", "approach", "--title",
                             "looming: object distance to the body part", "--xlabel", "t (s)",
                             "--ylabel", "distance (m)"});
  }

  nlohmann::json summary() const override {
    nlohmann::json list = nlohmann::json::array();
    int contacts = 0;
    for (const auto& a : records_) {
      contacts += a.contact ? 1 : 0;
      list.push_back({{"body_part", targets_[a.target].label},
                      {"object", a.name},
                      {"shape", world::to_string(a.shape.type)},
                      {"min_distance_m", a.min_distance},
                      {"min_target_distance_m", a.min_target_distance},
                      {"contact", a.contact},
                      {"robot_contact", a.robot_contact},
                      {"t_start", a.t_start},
                      {"speed_mps", a.speed},
                      {"measured_speed_mps", measured_speed(a)},
                      {"landing_offset_m", a.landing_offset},
                      {"completed", a.completed}});
      if (!controller_.empty()) {
        list.back()["selected_part"] = a.selected_part;
        list.back()["selected_contact"] = a.selected_contact;
      }
    }
    return {{"approaches", list},
            {"count", records_.size()},
            {"contacts", contacts},
            {"contact_rate", records_.empty() ? 0.0 : double(contacts) / records_.size()}};
  }

 private:
  enum class Phase { kApproach, kHold, kRetreat };
  struct Target {
    std::string label, frame;
    Vec3 p_FT = Vec3::Zero(), n_F = Vec3::UnitZ();
    world::BodyId body = -1;  ///< the link F is fixed in
  };
  struct Approach {
    std::string name;
    int target = 0;
    world::BodyId id = -1;
    world::ShapeSpec shape;
    double speed = 0.0;
    double t_start = 0.0, t_landed = -1.0, t_reach = 0.0, t_min = 0.0, t_contact = -1.0;
    Vec3 p_start_W = Vec3::Zero(), p_goal_W = Vec3::Zero(), p_reach_W = Vec3::Zero();
    double landing_offset = 0.0;
    double min_distance = 1e300, min_target_distance = 1e300;
    bool contact = false, robot_contact = false, completed = false;
    std::string selected_part;          ///< the controller's choice (with `controller`)
    world::BodyId selected_body = -1;   ///< the link of its frame
    bool selected_contact = false;
  };
  struct Sample {
    double t;
    int approach;
    double d, d_target;
  };

  world::BodyId part_body(const world::PhysicsWorld& w, const robot::SimRobot& r,
                          const std::string& frame) const {
    const auto id = w.find(robot_ + "/" + r.model().links[r.kinematics().frame_body(frame)].name);
    return id ? *id : -1;
  }

  static std::vector<double> range(const plugin::Params& P, const std::string& name) {
    const auto v = P.get_doubles(name);
    if (v.size() != 2 || v[0] > v[1]) P.fail(name, "[min, max] with min <= max");
    return v;
  }

  double measured_speed(const Approach& a) const {
    const double T = a.t_reach - a.t_start;
    return T > 0 ? (a.p_reach_W - a.p_start_W).norm() / T : 0.0;
  }

  void spawn(plugin::PreStepContext& ctx) {
    auto& w = ctx.world();
    core::RngStream& rng = *rng_;
    Approach a;
    a.name = prefix_ + "_" + std::to_string(records_.size());
    a.target = random_targets_ ? static_cast<int>(rng.below(targets_.size()))
                               : static_cast<int>(records_.size() % targets_.size());
    const Target& tg = targets_[a.target];
    a.shape.type = shapes_[rng.below(shapes_.size())];
    const double size = rng.uniform(size_[0], size_[1] + 1e-15);
    a.shape.radius = size;
    a.shape.size = Vec3::Constant(2.0 * size);
    a.shape.length = 2.0 * size;
    a.speed = rng.uniform(speed_[0], speed_[1] + 1e-15);
    // Landing point: target + offset in the tangent plane.
    const Pose X_WF = w.frame_pose(robot_, tg.frame);
    const Vec3 n_W = X_WF.linear() * tg.n_F;
    const Vec3 e1 = orthogonal(n_W), e2 = n_W.cross(e1);
    const double rho = landing_radius_ * std::sqrt(rng.uniform()), phi = 2 * kPi * rng.uniform();
    const Vec3 landing = X_WF * tg.p_FT + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
    a.landing_offset = rho;
    // Start direction: uniform over the cone's solid angle.
    const double cos_t = 1.0 - rng.uniform() * (1.0 - std::cos(cone_));
    const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t)), psi = 2 * kPi * rng.uniform();
    const Vec3 u = cos_t * n_W + sin_t * (std::cos(psi) * e1 + std::sin(psi) * e2);
    const double dist = rng.uniform(start_distance_[0], start_distance_[1] + 1e-15);
    // Orientation: uniform random rotation (spheres too, harmlessly).
    Quat qr(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    qr.normalize();
    const Mat3 R = qr.toRotationMatrix();
    const double h = shape_extent(a.shape, R, -u);
    a.p_goal_W = landing + (h + stop_distance_) * u;
    a.p_start_W = landing + std::max(dist, h + stop_distance_ + 0.01) * u;
    world::ObjectSpec o;
    o.name = a.name;
    o.shape = a.shape;
    o.motion = world::Motion::kKinematic;
    o.X_WB = make_pose(a.p_start_W, R);
    o.stimulus = stimulus_;
    o.rgba = Eigen::Vector4d(0.9, 0.4, 0.7, 1.0);
    a.id = w.add_object(o);
    a.t_start = ctx.t();
    a.p_reach_W = a.p_start_W;
    events_.publish({a.name, "spawned", a.p_start_W});
    records_.push_back(a);
    current_ = true;
    phase_ = Phase::kApproach;
  }

  void remove(plugin::PreStepContext& ctx, Approach& a, const Vec3& p) {
    events_.publish({a.name, "removed", p});
    ctx.world().remove_body(a.id);
    a.completed = true;
    current_ = false;
    next_start_ = ctx.t() + pause_;
  }

  std::string robot_, prefix_;
  std::vector<Target> targets_;
  bool random_targets_ = false;
  int count_ = 10;
  double start_delay_ = 0.5, pause_ = 1.0, cone_ = 0.5, landing_radius_ = 0.02, hold_ = 0.3;
  double stop_distance_ = -0.005;
  std::vector<double> start_distance_, speed_, size_;
  bool retreat_ = true, stimulus_ = true;
  std::vector<world::ShapeType> shapes_;
  std::unique_ptr<core::RngStream> rng_;
  bus::Publisher<msgs::ObjectEvent> events_;
  std::vector<Approach> records_;
  bool current_ = false;
  Phase phase_ = Phase::kApproach;
  double phase_t0_ = 0.0, next_start_ = 0.0, next_sample_ = 0.0;
  std::vector<Sample> samples_;
  std::string controller_;
  bus::Subscription<msgs::ControllerState> controller_states_;
};

PERISKIN_PLUGIN(LoomingStimulus, "looming",
                "presents objects one after another toward a body part, approach or approach-retreat")

}  // namespace periskin::plugins
