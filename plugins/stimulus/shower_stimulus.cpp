// shower: the single-taxel Monte Carlo stimulus (Roncone et al. 2016, "Monte Carlo
// simulation of a single taxel", Fig 15): objects thrown one after another from a start
// zone above a target point on a skin surface toward landing points scattered around it,
// at constant speed, each pressing on the skin for a moment after it lands, then removed.
//
// Frames: target and normal in the world frame W; the start zone and the landing points
//   are drawn in the target frame (origin at the target, +z = normal).
// Motion: each object is a dynamic sphere flagged stimulus (so that its landing is a
//   physics contact the skin turns into pressure; kinematic bodies make no contacts with
//   static ones). Every PreStep it gets its constant velocity toward the landing point and
//   a force cancelling gravity, so it flies straight at constant speed; after it lands the
//   same velocity presses it on the skin for dwell_s; then it is removed and the next one
//   starts (after gap_s).
// Randomness: the plugin's stream (world seed, instance name): same seed, same shower.
// Phase: PreStep (spawn, drive, remove), at the plugin's rate (default every step).
// Parameters (paper = the paper's text; measured = the original data Fig2.mat/Fig3.mat):
//   count              int      objects thrown                       500 (both)
//   target             vec3 m   the virtual taxel on the skin        [0, 0, 0]
//   normal             vec3     outward skin normal at the target    [0, 0, 1]
//   start_distance_m   [min,max] m  |start - target|, uniform         [0.25, 0.30] (measured)
//   start_polar_max_deg deg     polar angle from the normal, uniform in [0, max]   45 (measured)
//   landing            string   half_normal: radius |N(0, sigma)|, uniform azimuth (measured);
//                               gaussian: x, y ~ N(0, sigma) each (paper)          half_normal
//   landing_sigma_m    m        0.025 (measured) / 0.05 (paper)                    0.025
//   speed_mps          [min,max] m/s uniform: [0.05, 0.07] measured Fig 2, [0.02, 0.12] Fig 3,
//                               [0.05, 0.15] paper                                 [0.05, 0.07]
//   radius_m           m        sphere radius                                      0.005
//   mass_kg            kg       sphere mass (sets the pressure it makes)           0.1
//   dwell_s            s        pressing time after landing (>= 2 skin periods)    0.15
//   gap_s              s        pause between objects                              0
//   start_time_s       s        first throw                                        0
// Measurement noise and systematic offsets are the learner's (pps plugin: noise_sd_m,
// velocity_noise_sd_mps, distance_offset_m), not the stimulus's.
// Topics out: stimulus/events (msgs::ObjectEvent: "thrown" at the start point, "landed" at
//   the landing point, "removed").
// Output: <out>/<instance>_throws.csv (index,t_start,t_land,x0,y0,z0,x,y,z,landing_radius_m,
//   speed_mps; landing point in W); summary: thrown, landed, mean/max landing radius, the
//   time the last object left (s).
#include <cmath>
#include <sstream>

#include "engine/bus/msgs/object_event.h"
#include "engine/core/atomic_file.h"
#include "engine/plugin/registry.h"

namespace periskin::plugins {

class ShowerStimulus : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("count", ParamType::kInt, "objects thrown, one after another").range(1, 1000000).def(500);
    s.add("target", ParamType::kVec3, "the virtual taxel's point on the skin (W)").unit("m")
        .range(-1e4, 1e4).def_node(YAML::Load("[0, 0, 0]"));
    s.add("normal", ParamType::kVec3, "outward skin normal at the target (W)")
        .range(-1, 1).def_node(YAML::Load("[0, 0, 1]"));
    s.add("start_distance_m", ParamType::kDoubleList, "[min, max] distance of the start point from the target")
        .unit("m").range(1e-3, 100).def_node(YAML::Load("[0.25, 0.30]"));
    s.add("start_polar_max_deg", ParamType::kDouble, "start points within this angle of the normal")
        .unit("deg").range(0, 89).def(45.0);
    s.add("landing", ParamType::kString, "landing distribution around the target")
        .choices({"half_normal", "gaussian"}).def(std::string("half_normal"));
    s.add("landing_sigma_m", ParamType::kDouble, "landing scatter sigma").unit("m").range(0, 10).def(0.025);
    s.add("speed_mps", ParamType::kDoubleList, "[min, max] constant speed, uniform")
        .unit("m/s").range(1e-4, 100).def_node(YAML::Load("[0.05, 0.07]"));
    s.add("radius_m", ParamType::kDouble, "sphere radius").unit("m").range(1e-4, 1).def(0.005);
    s.add("mass_kg", ParamType::kDouble, "sphere mass").unit("kg").range(1e-6, 1e3).def(0.1);
    s.add("dwell_s", ParamType::kDouble, "pressing time after landing").unit("s").range(0, 100).def(0.15);
    s.add("gap_s", ParamType::kDouble, "pause between objects").unit("s").range(0, 1e4).def(0.0);
    s.add("start_time_s", ParamType::kDouble, "time of the first throw").unit("s").range(0, 1e6).def(0.0);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& p = ctx.params();
    count_ = static_cast<int>(p.get_int("count"));
    target_W_ = p.get_vec3("target");
    const Vec3 n = p.get_vec3("normal");
    if (n.norm() < 1e-6) p.fail("normal", "a non-zero direction");
    n_W_ = n.normalized();
    // Target frame: z = the normal, x any perpendicular direction.
    const Vec3 helper = std::abs(n_W_.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    x_W_ = (helper - helper.dot(n_W_) * n_W_).normalized();
    y_W_ = n_W_.cross(x_W_);
    start_distance_ = p.get_doubles("start_distance_m");
    if (start_distance_.size() != 2 || start_distance_[0] > start_distance_[1])
      p.fail("start_distance_m", "[min, max] with min <= max");
    polar_max_ = p.get_double("start_polar_max_deg") * M_PI / 180.0;
    gaussian_ = p.get_string("landing") == "gaussian";
    sigma_ = p.get_double("landing_sigma_m");
    speed_ = p.get_doubles("speed_mps");
    if (speed_.size() != 2 || speed_[0] > speed_[1]) p.fail("speed_mps", "[min, max] with min <= max");
    radius_ = p.get_double("radius_m");
    if (start_distance_[0] <= 2.0 * radius_) p.fail("start_distance_m", "start points farther than the sphere's diameter");
    mass_ = p.get_double("mass_kg");
    dwell_ = p.get_double("dwell_s");
    gap_ = p.get_double("gap_s");
    next_start_ = p.get_double("start_time_s");
    gravity_W_ = ctx.world().spec().gravity;
    rng_ = std::make_unique<core::RngStream>(ctx.rng());
    events_ = ctx.bus().advertise<msgs::ObjectEvent>("stimulus/events");
    prefix_ = ctx.instance_name();
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    auto& w = ctx.world();
    const double t = ctx.t();
    if (active_ >= 0 && t + 1e-9 >= throws_[active_].t_land + dwell_) {
      if (w.exists(body_)) w.remove_body(body_);
      events_.publish({throws_[active_].name, "removed", throws_[active_].landing_W});
      last_removed_t_ = t;
      active_ = -1;
      next_start_ = t + gap_;
    }
    if (active_ < 0 && static_cast<int>(throws_.size()) < count_ && t + 1e-9 >= next_start_) start(w, t);
    if (active_ < 0) return;
    Throw& th = throws_[active_];
    if (!th.landed && t + 1e-9 >= th.t_land) {
      th.landed = true;
      events_.publish({th.name, "landed", th.landing_W});
    }
    w.set_velocity(body_, th.v_W, Vec3::Zero());
    w.apply_force(body_, -mass_ * gravity_W_, w.pose(body_).translation());
  }

  void finish(plugin::FinishContext& ctx) override {
    std::ostringstream csv;
    csv.precision(12);
    csv << "index,t_start,t_land,x0,y0,z0,x,y,z,landing_radius_m,speed_mps\n";
    for (size_t i = 0; i < throws_.size(); ++i) {
      const auto& th = throws_[i];
      csv << i << ',' << th.t_start << ',' << th.t_land << ',' << th.start_W.x() << ',' << th.start_W.y() << ','
          << th.start_W.z() << ',' << th.landing_W.x() << ',' << th.landing_W.y() << ',' << th.landing_W.z() << ','
          << th.landing_radius << ',' << th.speed << '\n';
    }
    core::write_file_atomic(ctx.output_dir() / (prefix_ + "_throws.csv"), csv.str());
  }

  nlohmann::json summary() const override {
    int landed = 0;
    double sum_r = 0.0, max_r = 0.0;
    for (const auto& th : throws_) {
      if (!th.landed) continue;
      ++landed;
      sum_r += th.landing_radius;
      max_r = std::max(max_r, th.landing_radius);
    }
    nlohmann::json j = {{"thrown", throws_.size()}, {"landed", landed}, {"requested", count_},
                        {"last_removed_t", last_removed_t_}};
    if (landed) {
      j["mean_landing_radius_m"] = sum_r / landed;
      j["max_landing_radius_m"] = max_r;
    }
    return j;
  }

 private:
  struct Throw {
    std::string name;
    double t_start = 0.0, t_land = 0.0, speed = 0.0, landing_radius = 0.0;
    Vec3 start_W = Vec3::Zero(), landing_W = Vec3::Zero(), v_W = Vec3::Zero();
    bool landed = false;
  };

  Vec3 in_world(double x, double y, double z) const { return target_W_ + x * x_W_ + y * y_W_ + z * n_W_; }

  void start(world::PhysicsWorld& w, double t) {
    Throw th;
    th.name = prefix_ + "_" + std::to_string(throws_.size());
    // Start point: distance and polar angle uniform, azimuth uniform.
    const double r0 = rng_->uniform(start_distance_[0], start_distance_[1]);
    const double polar = rng_->uniform(0.0, polar_max_);
    const double az0 = rng_->uniform(0.0, 2.0 * M_PI);
    th.start_W = in_world(r0 * std::sin(polar) * std::cos(az0), r0 * std::sin(polar) * std::sin(az0),
                          r0 * std::cos(polar));
    // Landing point on the skin plane.
    double lx = 0.0, ly = 0.0;
    if (gaussian_) {
      lx = rng_->normal(0.0, sigma_);
      ly = rng_->normal(0.0, sigma_);
    } else {
      const double rl = std::abs(rng_->normal(0.0, sigma_));
      const double az = rng_->uniform(0.0, 2.0 * M_PI);
      lx = rl * std::cos(az);
      ly = rl * std::sin(az);
    }
    th.landing_W = in_world(lx, ly, 0.0);
    th.landing_radius = std::hypot(lx, ly);
    th.speed = rng_->uniform(speed_[0], speed_[1]);
    // The centre travels to the landing point lifted by the radius (touching the skin there).
    const Vec3 end_W = th.landing_W + radius_ * n_W_;
    const Vec3 path = end_W - th.start_W;
    th.v_W = th.speed * path.normalized();
    th.t_start = t;
    th.t_land = t + path.norm() / th.speed;
    world::ObjectSpec o;
    o.name = th.name;
    o.shape.type = world::ShapeType::kSphere;
    o.shape.radius = radius_;
    o.mass = mass_;
    o.X_WB = make_pose(th.start_W);
    o.rgba = Eigen::Vector4d(0.9, 0.4, 0.1, 1.0);
    o.stimulus = true;
    o.restitution = 0.0;
    body_ = w.add_object(o);
    w.set_velocity(body_, th.v_W, Vec3::Zero());
    events_.publish({th.name, "thrown", th.start_W});
    throws_.push_back(th);
    active_ = static_cast<int>(throws_.size()) - 1;
  }

  int count_ = 0;
  Vec3 target_W_ = Vec3::Zero(), n_W_ = Vec3::UnitZ(), x_W_ = Vec3::UnitX(), y_W_ = Vec3::UnitY();
  std::vector<double> start_distance_, speed_;
  double polar_max_ = 0.0;
  bool gaussian_ = false;
  double sigma_ = 0.0, radius_ = 0.0, mass_ = 0.0, dwell_ = 0.0, gap_ = 0.0;
  double next_start_ = 0.0, last_removed_t_ = -1.0;
  Vec3 gravity_W_ = Vec3::Zero();
  std::unique_ptr<core::RngStream> rng_;
  bus::Publisher<msgs::ObjectEvent> events_;
  std::string prefix_;
  std::vector<Throw> throws_;
  int active_ = -1;
  world::BodyId body_ = -1;
};

PERISKIN_PLUGIN(ShowerStimulus, "shower", "throws objects one after another toward points scattered around a taxel (Monte Carlo, Fig 15)")

}  // namespace periskin::plugins
