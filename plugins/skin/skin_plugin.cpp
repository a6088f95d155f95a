// skin: proximity (receptive-field ray casts against stimuli) and touch (contacts to
// pressure and contact events) for every configured skin part. See README.md.
//
// Senses: stimulus bodies (world objects with `stimulus: true`, with a primitive shape)
//   inside the taxels' receptive fields (unless world_stimuli is false), and spheres
//   published as msgs::StimulusSources on the `sources` topics (double_touch's fingertip,
//   the vision trackers' estimates); contact points on each part's body.
// Frames: part frame P = attachment frame F composed with the offset X_FP; taxel frames T
//   (engine/skin/taxel_frame.h); W for world fields.
// Phase: PostStep at rate_hz (default 50 Hz).
// Topics in: the `sources` topics (msgs::StimulusSources, the latest message of each, its
//   points moved on by v_W to the update time; older than source_timeout_s: ignored).
// Topics out, per part: skin/<part>/proximity (msgs::SkinProximity), skin/<part>/stimuli
//   (msgs::SkinStimuli), skin/<part>/pressure (msgs::SkinPressure), skin/<part>/contacts
//   (msgs::SkinContacts); the last two not with publish_touch: false (real-robot mode, where
//   an adapter publishes the robot's own skin on those topics).
#include <chrono>
#include <cmath>
#include <deque>

#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/skin_proximity.h"
#include "engine/bus/msgs/skin_stimuli.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/runner/rate_schedule.h"
#include "engine/skin/frame_resolver_registry.h"
#include "engine/skin/proximity_sensor.h"
#include "engine/skin/skin_layout.h"
#include "engine/skin/touch_sensor.h"

namespace periskin::plugins {
namespace {

constexpr const char* kPartKeys[] = {"layout", "frame", "position", "rpy", "rpy_deg", "normalize_normals",
                                     "thermal_offsets", "thermal_ids", "rays", "range", "half_angle_deg",
                                     "contact_radius"};

std::vector<int> as_ints(const world::Located& at) {
  std::vector<int> out;
  for (double v : at.as_doubles(0, 100000)) {
    if (v != std::floor(v) || v < 0 || v > 1e7) at.fail("a list of channel ids (integers >= 0)");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace

class SkinPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("parts", ParamType::kMap,
          "skin parts by name: {layout: file, frame: body or robot frame, position: [x,y,z] m, "
          "rpy: [r,p,y] rad (or rpy_deg), normalize_normals, thermal_offsets, thermal_ids, and "
          "per-part rays, range, half_angle_deg, contact_radius}");
    s.add("half_angle_deg", ParamType::kDouble, "receptive-field cone half-angle from the normal")
        .unit("deg").range(0.0, 90.0).def(50.0);
    s.add("range", ParamType::kDouble, "receptive-field length from the taxel").unit("m").range(1e-4, 10.0).def(0.2);
    s.add("rays", ParamType::kInt, "rays per taxel (1: the normal only)").range(1, 1000).def(1);
    s.add("stimulus_point", ParamType::kString, "the stimulus point d refers to (D, TTC, p_TS)")
        .choices({"center", "nearest"}).def(std::string("center"));
    s.add("stimulus_velocity", ParamType::kString, "v_TS_T relative to the moving taxel, or the stimulus's own")
        .choices({"relative", "world"}).def(std::string("relative"));
    s.add("contact_radius", ParamType::kDouble, "a contact point presses taxels this close").unit("m")
        .range(1e-4, 1.0).def(0.01);
    s.add("pressure_gain", ParamType::kDouble, "taxel value per newton at the contact point").unit("1/N")
        .range(0.0, 1e6).def(50.0);
    s.add("contact_threshold", ParamType::kDouble, "taxels above this value form contact events")
        .range(0.0, 255.0).def(7.0);
    s.add("neighbor_distance", ParamType::kDouble, "active taxels closer than this join one contact")
        .unit("m").range(0.0, 1.0).def(0.015);
    s.add("noise_sd", ParamType::kDouble, "Gaussian noise on taxel values (0..255 units)").range(0.0, 255.0).def(0.0);
    s.add("dead_fraction", ParamType::kDouble, "fraction of taxels that read 0 (drawn once, seeded)")
        .range(0.0, 1.0).def(0.0);
    s.add("latency", ParamType::kDouble, "outputs are published this long after they are sensed")
        .unit("s").range(0.0, 10.0).def(0.0);
    s.add("publish_stimuli", ParamType::kBool, "publish skin/<part>/stimuli").def(true);
    s.add("world_stimuli", ParamType::kBool, "sense the world's stimulus bodies").def(true);
    s.add("sources", ParamType::kStringList,
          "topics of msgs::StimulusSources whose points (spheres) are sensed as stimuli")
        .def(std::vector<std::string>{});
    s.add("source_timeout_s", ParamType::kDouble, "a sources message older than this is ignored")
        .unit("s").range(0.0, 1e6).def(0.2);
    s.add("source_extrapolation", ParamType::kBool,
          "move each source on by its velocity from its message's time to the update time").def(true);
    s.add("publish_touch", ParamType::kBool,
          "publish skin/<part>/{pressure,contacts} (false: a real robot's adapter publishes them)").def(true);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    // Without a rate_hz in its world-file block the skin runs at 50 Hz (iCub skin rate).
    for (const auto& ps : ctx.world_spec().plugins) {
      if ((ps.name.empty() ? ps.type : ps.name) == ctx.instance_name() && ps.rate_hz == 0.0) {
        default_rate_ = std::make_unique<runner::RateSchedule>(
            std::min(kDefaultRateHz, 1.0 / ctx.world().time_step()), ctx.world().time_step());
      }
    }
    h_ = ctx.world().time_step() / ctx.world().spec().substeps;
    const auto resolver = skin::make_frame_resolver(ctx.world());
    const auto base = ctx.world_spec().file.empty() ? std::filesystem::path() : ctx.world_spec().file.parent_path();
    skin::ProximityOptions prox;
    prox.rf.half_angle = P.get_double("half_angle_deg") * M_PI / 180.0;
    prox.rf.range = P.get_double("range");
    prox.rf.rays = static_cast<int>(P.get_int("rays"));
    prox.point = P.get_string("stimulus_point") == "nearest" ? skin::StimulusPoint::kNearest : skin::StimulusPoint::kCenter;
    prox.relative_velocity = P.get_string("stimulus_velocity") == "relative";
    prox.states = P.get_bool("publish_stimuli");
    const bool publish_touch = P.get_bool("publish_touch");
    skin::TouchOptions touch;
    touch.contact_radius = P.get_double("contact_radius");
    touch.gain = P.get_double("pressure_gain");
    touch.threshold = P.get_double("contact_threshold");
    touch.neighbor_distance = P.get_double("neighbor_distance");
    touch.noise_sd = P.get_double("noise_sd");
    const double dead_fraction = P.get_double("dead_fraction");
    latency_ = P.get_double("latency");
    point_name_ = P.get_string("stimulus_point");
    velocity_name_ = P.get_string("stimulus_velocity");
    noise_ = std::make_unique<core::RngStream>(ctx.rng("noise"));
    world_stimuli_ = P.get_bool("world_stimuli");
    source_timeout_ = P.get_double("source_timeout_s");
    source_extrapolation_ = P.get_bool("source_extrapolation");
    for (const auto& topic : P.get_strings("sources")) {
      if (topic.empty()) P.fail("sources", "non-empty topic names");
      sources_.push_back({ctx.bus().subscribe<msgs::StimulusSources>(topic, 16), nullptr, 0.0});
    }
    core::RngStream dead_rng = ctx.rng("dead");

    const world::Located parts = P.get_node("parts");
    if (parts.node.size() == 0) P.fail("parts", "at least one skin part");
    for (auto it = parts.node.begin(); it != parts.node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      const world::Located at = parts.child(it->second, name);
      if (name.empty() || name.find('/') != std::string::npos) at.fail("a part name without '/'");
      if (!at.node.IsMap()) at.fail("a map {layout, frame, ...}");
      world::MapReader r(at, std::vector<std::string>(std::begin(kPartKeys), std::end(kPartKeys)));
      r.finish();
      Part part;
      part.name = name;
      // Layout.
      skin::LayoutOptions lo;
      if (r.has("normalize_normals")) lo.normalize_normals = r.at("normalize_normals").as_bool();
      if (r.has("thermal_offsets")) lo.thermal_module_offsets = as_ints(r.at("thermal_offsets"));
      if (r.has("thermal_ids")) lo.thermal_ids = as_ints(r.at("thermal_ids"));
      const world::Located layout_at = r.get("layout");
      std::filesystem::path file = layout_at.as_string();
      if (file.is_relative()) file = base / file;
      if (!std::filesystem::exists(file)) layout_at.fail("an existing skin position file ('" + file.string() + "' is not)");
      part.layout = std::make_unique<skin::SkinLayout>(skin::load_skin_layout(file, lo));
      // Attachment.
      skin::SkinAttachment attach;
      // The frame: as given, else the position file's frameName.
      if (r.has("frame")) {
        attach.frame = r.at("frame").as_string();
      } else if (!part.layout->frame_name().empty()) {
        attach.frame = part.layout->frame_name();
      } else {
        at.fail("a 'frame' (the position file has no frameName)");
      }
      Vec3 pos = r.has("position") ? r.at("position").as_vec3() : Vec3::Zero();
      Vec3 rpy = Vec3::Zero();
      if (r.has("rpy") && r.has("rpy_deg")) r.at("rpy_deg").fail("either rpy or rpy_deg, not both");
      if (r.has("rpy")) rpy = r.at("rpy").as_vec3();
      if (r.has("rpy_deg")) rpy = r.at("rpy_deg").as_vec3() * (M_PI / 180.0);
      attach.X_FP = make_pose(pos, rotation_from_rpy(rpy));
      const auto resolved = skin::resolve_attachment(attach, *resolver);
      if (!resolved) {
        std::string known;
        for (const auto& k : resolver->known_frames()) known += (known.empty() ? "" : ", ") + k;
        (r.has("frame") ? r.at("frame") : r.get("layout"))
            .fail("a body or frame of the world for '" + attach.frame + "' (known: " + known + ")");
      }
      part.attach = *resolved;
      part.frame = attach.frame;
      // Sensors.
      skin::ProximityOptions po = prox;
      if (r.has("rays")) po.rf.rays = static_cast<int>(r.at("rays").as_int(1, 1000));
      if (r.has("range")) po.rf.range = r.at("range").as_double(1e-4, 10.0, "m");
      if (r.has("half_angle_deg")) po.rf.half_angle = r.at("half_angle_deg").as_double(0.0, 90.0, "deg") * M_PI / 180.0;
      skin::TouchOptions to = touch;
      if (r.has("contact_radius")) to.contact_radius = r.at("contact_radius").as_double(1e-4, 1.0, "m");
      for (const auto& t : part.layout->taxels()) {
        if (!t.thermal && dead_fraction > 0.0 && dead_rng.uniform() < dead_fraction) to.dead.push_back(t.id);
      }
      part.dead = static_cast<int>(to.dead.size());
      part.proximity = std::make_unique<skin::ProximitySensor>(*part.layout, po);
      part.touch = std::make_unique<skin::TouchSensor>(*part.layout, to);
      part.representative.assign(static_cast<size_t>(part.layout->channels()), -1);
      for (const auto& t : part.layout->taxels()) part.representative[static_cast<size_t>(t.id)] = t.representative;
      part.proximity_pub = ctx.bus().advertise<msgs::SkinProximity>("skin/" + name + "/proximity");
      if (prox.states) part.stimuli_pub = ctx.bus().advertise<msgs::SkinStimuli>("skin/" + name + "/stimuli");
      if (publish_touch) {
        part.pressure_pub = ctx.bus().advertise<msgs::SkinPressure>("skin/" + name + "/pressure");
        part.contacts_pub = ctx.bus().advertise<msgs::SkinContacts>("skin/" + name + "/contacts");
      }
      exclude_.push_back(part.attach.body);
      parts_.push_back(std::move(part));
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    if (default_rate_ && !default_rate_->due(ctx.step())) return;
    const auto& w = ctx.world();
    const auto t0 = std::chrono::steady_clock::now();
    if (world_stimuli_) {
      skin::collect_stimuli(w, exclude_, stimuli_);
    } else {
      stimuli_.clear();
    }
    add_source_stimuli(w, ctx.t());
    Bundle bundle;
    bundle.due = ctx.t() + latency_;
    for (auto& part : parts_) {
      if (!w.exists(part.attach.body)) continue;
      const Pose X_WP = part.attach.X_WP(w);
      Vec3 v_WP, w_WP;
      part.attach.twist_WP(w, v_WP, w_WP);
      part.proximity->sense(X_WP, v_WP, w_WP, stimuli_, result_);
      // Proximity and stimulus states.
      msgs::SkinProximity prox;
      prox.part = part.name;
      prox.range = part.proximity->options().rf.range;
      prox.rays = part.proximity->options().rf.rays;
      for (const auto& h : result_.hits) {
        const auto& s = stimuli_[static_cast<size_t>(h.stimulus)];
        prox.hits.push_back({h.taxel, h.distance, s.name, s.body});
      }
      part.max_hits = std::max(part.max_hits, static_cast<int64_t>(prox.hits.size()));
      if (!prox.hits.empty() && part.first_proximity_t < 0) part.first_proximity_t = ctx.t();
      msgs::SkinStimuli states;
      states.part = part.name;
      states.point = point_name_;
      states.velocity = velocity_name_;
      for (const auto& st : result_.states) {
        const auto& s = stimuli_[static_cast<size_t>(st.stimulus)];
        msgs::TaxelStimulus m;
        m.taxel = st.taxel;
        m.representative = part.representative[static_cast<size_t>(st.taxel)];
        m.object = s.name;
        m.body = s.body;
        m.p_TS = st.p_TS;
        m.v_TS_T = st.v_TS_T;
        m.D = st.D;
        m.TTC = st.TTC;
        m.ray_distance = st.ray_distance;
        states.stimuli.push_back(std::move(m));
      }
      // Touch.
      points_.clear();
      for (const auto& c : w.contacts()) {
        if (c.a != part.attach.body && c.b != part.attach.body) continue;
        points_.push_back({c.p_W, c.impulse / h_, c.a == part.attach.body ? c.b : c.a});
      }
      part.touch->sense(X_WP, points_, noise_.get(), touch_);
      msgs::SkinPressure pressure;
      pressure.part = part.name;
      pressure.values = touch_.pressure;
      msgs::SkinContacts contacts;
      contacts.part = part.name;
      contacts.frame = part.frame;
      for (const auto& e : touch_.events) {
        msgs::SkinContact m;
        m.taxels = e.taxels;
        m.cop_P = e.cop_P;
        m.cop_W = e.cop_W;
        m.geo_center_P = e.geo_center_P;
        m.geo_center_W = e.geo_center_W;
        m.normal_P = e.normal_P;
        m.normal_W = e.normal_W;
        m.pressure = e.pressure;
        m.force = e.force;
        for (int b : e.other_bodies) m.objects.push_back(w.exists(b) ? w.info(b).name : std::to_string(b));
        contacts.contacts.push_back(std::move(m));
      }
      if (!contacts.contacts.empty() && part.first_contact_t < 0) part.first_contact_t = ctx.t();
      part.contact_events += static_cast<int64_t>(contacts.contacts.size());
      bundle.items.push_back({&part, std::move(prox), std::move(states), std::move(pressure), std::move(contacts)});
    }
    pending_.push_back(std::move(bundle));
    // Publish what is due (everything at once without latency).
    while (!pending_.empty() && pending_.front().due <= ctx.t() + 1e-12) {
      for (auto& it : pending_.front().items) {
        it.part->proximity_pub.publish(std::move(it.prox));
        if (it.part->stimuli_pub.valid()) it.part->stimuli_pub.publish(std::move(it.states));
        if (it.part->pressure_pub.valid()) it.part->pressure_pub.publish(std::move(it.pressure));
        if (it.part->contacts_pub.valid()) it.part->contacts_pub.publish(std::move(it.contacts));
      }
      pending_.pop_front();
    }
    update_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++updates_;
  }

  nlohmann::json summary() const override {
    nlohmann::json parts = nlohmann::json::object();
    for (const auto& p : parts_) {
      parts[p.name] = {{"frame", p.frame},
                       {"channels", p.layout->channels()},
                       {"taxels", p.proximity->num_taxels()},
                       {"dead_taxels", p.dead},
                       {"representatives", p.layout->representatives().size()},
                       {"max_proximity_hits", p.max_hits},
                       {"first_proximity_t", p.first_proximity_t},
                       {"first_contact_t", p.first_contact_t},
                       {"contact_events", p.contact_events}};
    }
    return {{"updates", updates_},
            {"default_rate_hz", default_rate_ ? default_rate_->rate_hz() : 0.0},
            {"mean_update_us", updates_ ? 1e6 * update_s_ / static_cast<double>(updates_) : 0.0},
            {"parts", parts}};
  }

 private:
  struct Source {
    bus::Subscription<msgs::StimulusSources> sub;
    std::shared_ptr<const msgs::StimulusSources> last;
    double t = 0.0;  // time of `last`'s publication
  };

  // The latest message of every `sources` topic, as spheres at p_W (+ v_W (t - t_msg)).
  void add_source_stimuli(const world::PhysicsWorld& w, double t) {
    for (auto& src : sources_) {
      for (auto& e : src.sub.take()) {
        src.last = e.msg;
        src.t = e.stamp.t;
      }
      if (!src.last || t - src.t > source_timeout_ + 1e-12) continue;
      const double dt = source_extrapolation_ ? t - src.t : 0.0;
      for (const auto& p : src.last->sources) {
        if (!(p.radius_m > 0.0) || !p.p_W.allFinite() || !p.v_W.allFinite()) continue;
        skin::Stimulus s;
        const auto id = p.body.empty() ? std::nullopt : w.find(p.body);
        s.body = id ? *id : -1;
        s.name = p.name;
        s.shape.type = world::ShapeType::kSphere;
        s.shape.radius = p.radius_m;
        s.X_WS = make_pose(p.p_W + dt * p.v_W);
        s.v_WS = p.v_W;
        s.bounding_radius = p.radius_m;
        stimuli_.push_back(std::move(s));
      }
    }
  }

  struct Part {
    std::string name;
    std::string frame;
    skin::ResolvedAttachment attach;
    std::unique_ptr<skin::SkinLayout> layout;
    std::unique_ptr<skin::ProximitySensor> proximity;
    std::unique_ptr<skin::TouchSensor> touch;
    std::vector<int> representative;
    int dead = 0;
    bus::Publisher<msgs::SkinProximity> proximity_pub;
    bus::Publisher<msgs::SkinStimuli> stimuli_pub;
    bus::Publisher<msgs::SkinPressure> pressure_pub;
    bus::Publisher<msgs::SkinContacts> contacts_pub;
    int64_t max_hits = 0;
    double first_proximity_t = -1.0;
    double first_contact_t = -1.0;
    int64_t contact_events = 0;
  };
  struct Item {
    Part* part;
    msgs::SkinProximity prox;
    msgs::SkinStimuli states;
    msgs::SkinPressure pressure;
    msgs::SkinContacts contacts;
  };
  struct Bundle {
    double due = 0.0;
    std::vector<Item> items;
  };

  static constexpr double kDefaultRateHz = 50.0;
  std::unique_ptr<runner::RateSchedule> default_rate_;
  double h_ = 0.0005;
  double latency_ = 0.0;
  std::string point_name_;
  std::string velocity_name_;
  std::vector<Part> parts_;
  std::vector<world::BodyId> exclude_;
  std::vector<skin::Stimulus> stimuli_;
  bool world_stimuli_ = true;
  double source_timeout_ = 0.2;
  bool source_extrapolation_ = true;
  std::vector<Source> sources_;
  std::vector<skin::TouchPoint> points_;
  skin::ProximityResult result_;
  skin::TouchResult touch_;
  std::unique_ptr<core::RngStream> noise_;
  std::deque<Bundle> pending_;
  int64_t updates_ = 0;
  double update_s_ = 0.0;
};

PERISKIN_PLUGIN(SkinPlugin, "skin", "taxel proximity (ray casts against stimuli) and touch (pressure, contact events)")

}  // namespace periskin::plugins
