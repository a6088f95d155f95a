// approach_recede: one sphere that approaches a point of the skin along a straight line at
// constant speed, turns at a closest distance and recedes the same way (paper Fig S2: the
// 2D D x TTC representation falls silent as soon as the object recedes, the distance-only
// one stays active until it leaves the 0.2 m field). It also records, on the same time base,
// the object's distance and the activation of one taxel on each of the given activation
// topics, and plots them together.
//
// Frames: target and direction in the world frame W; the sphere's centre is at
//   target + d(t) * direction, d from start_distance_m down to closest_distance_m and back.
// Motion: a kinematic sphere flagged stimulus (commanded twist; no contacts needed).
// Phase: PreStep (drive), PostStep (record), at the plugin's rate (default every step).
// Parameters:
//   target              vec3 m   the point approached (a taxel on the skin)     [0, 0, 0]
//   direction           vec3     from the target toward the start (unit-ised)   [0, 0, 1]
//   start_distance_m    m        where the sphere starts and ends               0.3
//   closest_distance_m  m        where it turns                                 0.03
//   speed_mps           m/s      constant speed                                 0.1
//   start_time_s        s        the approach begins                            0.5
//   radius_m            m        sphere radius                                  0.01
//   activation_topics   list     msgs::TaxelActivations topics to record        []
//   taxel               int      the representative id recorded on each topic   0
// Topics in: the activation_topics. Topics out: stimulus/events (msgs::ObjectEvent:
//   "turned" at the closest point).
// Output: <out>/<instance>_timeline.csv (t,series,value: series "distance_m" and one per
//   topic; from 1 s before start_time_s on) and its plot <out>/<instance>_timeline.png.
#include <cmath>
#include <sstream>

#include "engine/bus/msgs/object_event.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/atomic_file.h"
#include "engine/core/log.h"
#include "engine/plugin/registry.h"
#include "engine/runner/plot_script.h"

namespace periskin::plugins {

class ApproachRecedeStimulus : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("target", ParamType::kVec3, "the point approached (W)").unit("m").range(-1e4, 1e4)
        .def_node(YAML::Load("[0, 0, 0]"));
    s.add("direction", ParamType::kVec3, "from the target toward the start (W)").range(-1, 1)
        .def_node(YAML::Load("[0, 0, 1]"));
    s.add("start_distance_m", ParamType::kDouble, "start (and end) distance from the target").unit("m")
        .range(1e-3, 100).def(0.3);
    s.add("closest_distance_m", ParamType::kDouble, "turning distance").unit("m").range(0, 100).def(0.03);
    s.add("speed_mps", ParamType::kDouble, "constant speed").unit("m/s").range(1e-4, 100).def(0.1);
    s.add("start_time_s", ParamType::kDouble, "the approach begins").unit("s").range(0, 1e6).def(0.5);
    s.add("radius_m", ParamType::kDouble, "sphere radius").unit("m").range(1e-4, 1).def(0.01);
    s.add("activation_topics", ParamType::kStringList, "TaxelActivations topics to record")
        .def_node(YAML::Load("[]"));
    s.add("taxel", ParamType::kInt, "representative id recorded on each topic").range(0, 10000000).def(0);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& p = ctx.params();
    target_W_ = p.get_vec3("target");
    const Vec3 dir = p.get_vec3("direction");
    if (dir.norm() < 1e-6) p.fail("direction", "a non-zero direction");
    u_W_ = dir.normalized();
    d0_ = p.get_double("start_distance_m");
    d1_ = p.get_double("closest_distance_m");
    if (d1_ >= d0_) p.fail("closest_distance_m", "less than start_distance_m");
    speed_ = p.get_double("speed_mps");
    t0_ = p.get_double("start_time_s");
    t_turn_ = t0_ + (d0_ - d1_) / speed_;
    t_end_ = t_turn_ + (d0_ - d1_) / speed_;
    taxel_ = static_cast<int>(p.get_int("taxel"));
    for (const auto& topic : p.get_strings("activation_topics")) {
      subs_.push_back({topic, ctx.bus().subscribe<msgs::TaxelActivations>(topic)});
    }
    world::ObjectSpec o;
    o.name = ctx.instance_name() + "_ball";
    o.shape.type = world::ShapeType::kSphere;
    o.shape.radius = p.get_double("radius_m");
    o.motion = world::Motion::kKinematic;
    o.X_WB = make_pose(target_W_ + d0_ * u_W_);
    o.rgba = Eigen::Vector4d(0.2, 0.7, 0.2, 1.0);
    o.stimulus = true;
    body_ = ctx.world().add_object(o);
    events_ = ctx.bus().advertise<msgs::ObjectEvent>("stimulus/events");
    prefix_ = ctx.instance_name();
    csv_ << "t,series,value\n";
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    // The velocity that brings the sphere to d(t + dt) over this step.
    const double t = ctx.t(), dt = ctx.world().time_step();
    const Vec3 now = ctx.world().pose(body_).translation();
    const Vec3 next = target_W_ + distance_at(t + dt) * u_W_;
    ctx.world().set_velocity(body_, (next - now) / dt, Vec3::Zero());
    if (!turned_ && t + dt > t_turn_) {
      turned_ = true;
      events_.publish({prefix_ + "_ball", "turned", target_W_ + d1_ * u_W_});
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const double t = ctx.t();
    if (t < t0_ - kLeadS) {  // recorded from shortly before the approach on
      for (auto& s : subs_) s.sub.take();
      return;
    }
    const double d = (ctx.world().pose(body_).translation() - target_W_).norm();
    csv_ << t << ",distance_m," << d << '\n';
    for (auto& s : subs_) {
      const auto m = s.sub.take_latest();
      if (!m) continue;
      for (size_t k = 0; k < m->taxel_ids.size(); ++k) {
        if (m->taxel_ids[k] == taxel_) csv_ << t << ',' << s.topic << ',' << m->activation[k] << '\n';
      }
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    const auto csv = ctx.output_dir() / (prefix_ + "_timeline.csv");
    const auto png = ctx.output_dir() / (prefix_ + "_timeline.png");
    core::write_file_atomic(csv, csv_.str());
    if (runner::run_plot_script("plot_timeseries.py",
                                {csv.string(), png.string(), "--x", "t", "--y", "value", "--group", "series",
                                 "--title", "approach then recede: distance (m) and taxel activation",
                                 "--xlabel", "t (s)", "--ylabel", "distance (m) / activation", "--hline", "0.2"})) {
      core::log().info("{}: plot {}", prefix_, png.string());
    }
  }

  nlohmann::json summary() const override {
    return {{"t_start_s", t0_}, {"t_turn_s", t_turn_}, {"t_end_s", t_end_}, {"closest_distance_m", d1_}};
  }

 private:
  double distance_at(double t) const {
    if (t <= t0_) return d0_;
    if (t <= t_turn_) return d0_ - speed_ * (t - t0_);
    if (t <= t_end_) return d1_ + speed_ * (t - t_turn_);
    return d0_;
  }

  static constexpr double kLeadS = 1.0;
  struct Watched {
    std::string topic;
    bus::Subscription<msgs::TaxelActivations> sub;
  };
  Vec3 target_W_ = Vec3::Zero(), u_W_ = Vec3::UnitZ();
  double d0_ = 0.3, d1_ = 0.03, speed_ = 0.1, t0_ = 0.5, t_turn_ = 0.0, t_end_ = 0.0;
  int taxel_ = 0;
  bool turned_ = false;
  std::vector<Watched> subs_;
  world::BodyId body_ = -1;
  bus::Publisher<msgs::ObjectEvent> events_;
  std::string prefix_;
  std::ostringstream csv_;
};

PERISKIN_PLUGIN(ApproachRecedeStimulus, "approach_recede",
                "moves a sphere toward a skin point and back; records its distance and taxel activations (Fig S2)")

}  // namespace periskin::plugins
