// drop: releases spheres one after another from random points of a zone and reports when
// each comes to rest — the engine's first stimulus plugin and the default world's action.
//
// Frames: zone and positions in the world frame W (m). Randomness: the plugin's own stream
// from the world seed (same seed, same drops).
// Phase: PreStep (spawns), PostStep (watches), at the plugin's rate (default every step).
// Parameters:
//   count         int        spheres to drop                         [1, 10000]   (10)
//   interval      double s   time between releases                   [0.001, 3600] (0.25)
//   zone_center   vec3 m     centre of the release zone                   ([0, 0, 1])
//   zone_size     vec3 m     edge lengths of the release box    [0, 100] ([0.2, 0.2, 0])
//   radius        double list m  [min, max] sphere radius        [0.001, 10] ([0.02, 0.04])
//   density       double kg/m^3  sphere density                   [1, 1e5]      (500)
//   rest_speed    double m/s  below this speed for 0.1 s = at rest [0, 10]     (0.01)
//   stimulus      bool       mark the spheres as skin stimuli                  (true)
// Topics out: stimulus/events (msgs::ObjectEvent: "released", "rested").
// Output: <out>/<instance>_drops.csv (name,t_release,x0,y0,z0,t_rest,x,y,z),
//         <out>/<instance>_heights.csv (t,name,z: every sphere's height at 100 Hz) and its
//         plot <out>/<instance>_heights.png.
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/bus/msgs/object_event.h"
#include "engine/core/atomic_file.h"
#include "engine/plugin/registry.h"
#include "engine/runner/plot_script.h"

namespace periskin::plugins {

class DropStimulus : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    plugin::Schema s;
    s.add("count", plugin::ParamType::kInt, "spheres to drop").range(1, 10000).def(10);
    s.add("interval", plugin::ParamType::kDouble, "time between releases")
        .unit("s").range(0.001, 3600).def(0.25);
    s.add("zone_center", plugin::ParamType::kVec3, "centre of the release zone")
        .unit("m").range(-1e4, 1e4).def_node(YAML::Load("[0, 0, 1]"));
    s.add("zone_size", plugin::ParamType::kVec3, "edge lengths of the release zone")
        .unit("m").range(0, 100).def_node(YAML::Load("[0.2, 0.2, 0]"));
    s.add("radius", plugin::ParamType::kDoubleList, "[min, max] sphere radius")
        .unit("m").range(0.001, 10).def_node(YAML::Load("[0.02, 0.04]"));
    s.add("density", plugin::ParamType::kDouble, "sphere density")
        .unit("kg/m^3").range(1, 1e5).def(500.0);
    s.add("rest_speed", plugin::ParamType::kDouble, "speed below which a sphere rests")
        .unit("m/s").range(0, 10).def(0.01);
    s.add("stimulus", plugin::ParamType::kBool, "mark spheres as skin stimuli").def(true);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& p = ctx.params();
    count_ = static_cast<int>(p.get_int("count"));
    interval_ = p.get_double("interval");
    center_ = p.get_vec3("zone_center");
    size_ = p.get_vec3("zone_size");
    radius_ = p.get_doubles("radius");
    if (radius_.size() != 2 || radius_[0] > radius_[1]) p.fail("radius", "[min, max] with min <= max");
    density_ = p.get_double("density");
    rest_speed_ = p.get_double("rest_speed");
    stimulus_ = p.get_bool("stimulus");
    rng_ = std::make_unique<core::RngStream>(ctx.rng());
    events_ = ctx.bus().advertise<msgs::ObjectEvent>("stimulus/events");
    prefix_ = ctx.instance_name();
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    const int due = std::min(count_, static_cast<int>(std::floor(ctx.t() / interval_ + 1e-9)) + 1);
    while (static_cast<int>(drops_.size()) < due) {
      Drop d;
      d.name = prefix_ + "_" + std::to_string(drops_.size());
      world::ObjectSpec o;
      o.name = d.name;
      o.shape.type = world::ShapeType::kSphere;
      o.shape.radius = rng_->uniform(radius_[0], radius_[1]);
      o.mass = density_ * 4.0 / 3.0 * M_PI * std::pow(o.shape.radius, 3);
      Vec3 p0;
      for (int i = 0; i < 3; ++i) p0[i] = center_[i] + size_[i] * (rng_->uniform() - 0.5);
      o.X_WB = make_pose(p0);
      o.rgba = Eigen::Vector4d(rng_->uniform(0.2, 1.0), rng_->uniform(0.2, 1.0), 0.2, 1.0);
      o.stimulus = stimulus_;
      o.rolling_friction = 0.001;
      d.id = ctx.world().add_object(o);
      d.t_release = ctx.t();
      d.p0 = p0;
      events_.publish({d.name, "released", p0});
      drops_.push_back(d);
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const bool sample = ctx.t() + 1e-9 >= next_sample_t_;
    if (sample) next_sample_t_ += 0.01;
    for (auto& d : drops_) {
      if (sample) heights_.push_back({ctx.t(), d.name, ctx.world().pose(d.id).translation().z()});
      if (d.rested) continue;
      if (ctx.world().linear_velocity(d.id).norm() < rest_speed_) {
        if (d.slow_since < 0) d.slow_since = ctx.t();
        if (ctx.t() - d.slow_since >= 0.1) {
          d.rested = true;
          d.t_rest = ctx.t();
          d.p_rest = ctx.world().pose(d.id).translation();
          events_.publish({d.name, "rested", d.p_rest});
        }
      } else {
        d.slow_since = -1;
      }
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    std::ostringstream csv;
    csv.precision(17);
    csv << "name,t_release,x0,y0,z0,t_rest,x,y,z\n";
    for (const auto& d : drops_) {
      csv << d.name << ',' << d.t_release << ',' << d.p0.x() << ',' << d.p0.y() << ',' << d.p0.z()
          << ',';
      if (d.rested) {
        csv << d.t_rest << ',' << d.p_rest.x() << ',' << d.p_rest.y() << ',' << d.p_rest.z();
      } else {
        csv << ",,,";
      }
      csv << '\n';
    }
    core::write_file_atomic(ctx.output_dir() / (prefix_ + "_drops.csv"), csv.str());
    std::ostringstream h;
    h.precision(10);
    h << "t,name,z\n";
    for (const auto& s : heights_) h << s.t << ',' << s.name << ',' << s.z << '\n';
    const auto heights_csv = ctx.output_dir() / (prefix_ + "_heights.csv");
    core::write_file_atomic(heights_csv, h.str());
    runner::run_plot_script("plot_timeseries.py",
                            {heights_csv.string(), (ctx.output_dir() / (prefix_ + "_heights.png")).string(),
                             "--x", "t", "--y", "z", "--group", "name", "--title",
                             "drop: sphere heights", "--xlabel", "t (s)", "--ylabel", "z (m)"});
  }

  nlohmann::json summary() const override {
    int rested = 0;
    double z_sum = 0.0;
    for (const auto& d : drops_) {
      if (d.rested) {
        ++rested;
        z_sum += d.p_rest.z();
      }
    }
    nlohmann::json j = {{"released", drops_.size()}, {"rested", rested}};
    if (rested) j["mean_rest_z_m"] = z_sum / rested;
    return j;
  }

 private:
  struct Drop {
    std::string name;
    world::BodyId id = -1;
    double t_release = 0.0;
    Vec3 p0 = Vec3::Zero();
    bool rested = false;
    double slow_since = -1.0;
    double t_rest = 0.0;
    Vec3 p_rest = Vec3::Zero();
  };
  int count_ = 0;
  double interval_ = 0.0;
  Vec3 center_, size_;
  std::vector<double> radius_;
  double density_ = 0.0;
  double rest_speed_ = 0.0;
  bool stimulus_ = true;
  std::unique_ptr<core::RngStream> rng_;
  bus::Publisher<msgs::ObjectEvent> events_;
  std::string prefix_;
  std::vector<Drop> drops_;
  struct Sample {
    double t;
    std::string name;
    double z;
  };
  std::vector<Sample> heights_;
  double next_sample_t_ = 0.0;
};

PERISKIN_PLUGIN(DropStimulus, "drop", "drops spheres from a zone and reports when they rest")

}  // namespace periskin::plugins
