// pps: the peripersonal-space learner on the bus. Every representative ("virtual") taxel of
// the configured skin parts learns, from the skin's stimulus states and contact events, the
// probability of being touched as a function of distance D and time to contact TTC
// (Roncone et al. 2016, "Data collection for learning"), and reports its activation.
// The representation, learning rule and analysis are periskin_pps_core (plugins/pps/*.h);
// README.md, "The learner plugin", documents every parameter.
//
// Frames: stimuli arrive in each taxel's frame T (p_TS [m], v_TS_T [m/s]; +z outward);
//   outputs are in the part's attachment frame F (p_F, n_F: each representative's
//   position and normal, from the same position file the skin uses, offset X_FP).
// Phase: PostStep at the block's rate_hz (give it the skin's rate and a larger priority
//   than the skin, so each update sees the skin's newest messages).
// Parameters (SI): parts {<part>: {layout, frame, position, rpy|rpy_deg}}, model,
//   representation, learning, buffer_window_s (3 s), buffer_max_samples, min_buffered_samples,
//   idle_clear_s, pressure_threshold (7), min_taxels (3), stimulus_radius_m, distance_offset_m,
//   noise_sd_m, velocity_noise_sd_mps, aggregate_threshold, topic_prefix, model_out,
//   histograms_out, plot_taxels, trace.
// Topics in: skin/<part>/stimuli, skin/<part>/contacts, <prefix>/command (msgs::PpsCommand).
// Topics out: <prefix>/<part>/activations (msgs::TaxelActivations), <prefix>/<part>/
//   learning_events (msgs::PpsLearningEvent), <prefix>/<part>/aggregate (msgs::PpsAggregate).
// Outputs at finish: the learned model (atomic), the histogram CSV, landscape plots of the
//   chosen taxels, optionally the activation trace CSV; summary.json: offsets per taxel and
//   part (offset_analysis.h), sample and learning counts.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "engine/bus/msgs/pps_aggregate.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/bus/msgs/pps_learning_event.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_stimuli.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/plugin/registry.h"
#include "engine/skin/skin_layout.h"
#include "plugins/pps/aggregate.h"
#include "plugins/pps/events_csv.h"
#include "plugins/pps/landscape_plot.h"
#include "plugins/pps/learning_rule.h"
#include "plugins/pps/model_file.h"
#include "plugins/pps/offset_analysis.h"

namespace periskin::plugins {
namespace {

constexpr const char* kPartKeys[] = {"layout", "frame", "position", "rpy", "rpy_deg", "normalize_normals"};

pps::RepresentationParams preset(const std::string& name) {
  if (name == "original_2014") return pps::RepresentationParams::original_2014();
  if (name == "original_head_2d") return pps::RepresentationParams::original_head_2d();
  if (name == "distance_only") return pps::RepresentationParams::distance_only();
  return pps::RepresentationParams::paper();
}

}  // namespace

class PpsPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("parts", ParamType::kMap,
          "skin parts by the skin plugin's part name: {layout: the part's position file, frame: "
          "attachment frame (default the file's frameName), position: [x,y,z] m, rpy: [r,p,y] rad "
          "(or rpy_deg), normalize_normals} - the same values as the skin block");
    s.add("model", ParamType::kString, "initial model file (.json ours or the original .ini); '' = empty")
        .def(std::string(""));
    s.add("representation", ParamType::kString, "representation preset of an empty model")
        .choices({"paper", "original_2014", "original_head_2d", "distance_only"}).def(std::string("paper"));
    s.add("learning", ParamType::kBool, "learn from contacts (false: exploitation only)").def(true);
    s.add("buffer_window_s", ParamType::kDouble, "samples this long before a contact train")
        .unit("s").range(1e-3, 3600).def(3.0);
    s.add("buffer_max_samples", ParamType::kInt, "cap per taxel buffer (0 = none)").range(0, 1000000).def(0);
    s.add("min_buffered_samples", ParamType::kInt, "a contact trains if a buffer holds this many")
        .range(1, 1000000).def(1);
    s.add("idle_clear_s", ParamType::kDouble, "clear a buffer after this long without samples (0 = off)")
        .unit("s").range(0, 3600).def(0.0);
    s.add("pressure_threshold", ParamType::kDouble, "a contact's mean pressure must exceed this")
        .range(0, 255).def(7.0);
    s.add("min_taxels", ParamType::kInt, "a contact needs at least this many active taxels").range(1, 100000).def(3);
    s.add("stimulus_radius_m", ParamType::kDouble, "stimulus radius subtracted from z (< 0: a point)")
        .unit("m").range(-1, 10).def(-1.0);
    s.add("distance_offset_m", ParamType::kDouble, "systematic error added to every D (paper Fig 3: -0.1)")
        .unit("m").range(-10, 10).def(0.0);
    s.add("noise_sd_m", ParamType::kDouble, "Gaussian noise per axis on every measured p_TS")
        .unit("m").range(0, 10).def(0.0);
    s.add("velocity_noise_sd_mps", ParamType::kDouble, "Gaussian noise per axis on every measured v_TS_T")
        .unit("m/s").range(0, 100).def(0.0);
    s.add("aggregate_threshold", ParamType::kDouble, "activation above which a taxel joins the aggregate")
        .range(0, 1).def(pps::kAggregateThresholdPaper);
    s.add("topic_prefix", ParamType::kString, "output topics <prefix>/<part>/..., command <prefix>/command")
        .def(std::string("pps"));
    s.add("model_out", ParamType::kString, "where the learned model goes ('' = <out>/pps_model.json, "
          "<out>/<instance>_model.json for other instance names; 'none' = not saved)").def(std::string(""));
    s.add("plot_taxels", ParamType::kStringList, "taxels whose landscape is plotted: '<part>/<id>' or '<id>'")
        .def_node(YAML::Load("[]"));
    s.add("trace", ParamType::kBool, "write <out>/<instance>_trace.csv (t, part, taxel, D, TTC, activation)")
        .def(false);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    instance_ = ctx.instance_name();
    const auto base = ctx.world_spec().file.empty() ? std::filesystem::path() : ctx.world_spec().file.parent_path();
    // Model: from a file or empty with a preset.
    const std::string model_file = P.get_string("model");
    if (!model_file.empty()) {
      std::filesystem::path f = model_file;
      if (f.is_relative()) f = base / f;
      if (!std::filesystem::exists(f)) P.fail("model", "an existing model file ('" + f.string() + "' is not)");
      try {
        model_ = pps::load_model_any(f);
      } catch (const core::Error& e) {
        P.fail("model", std::string("a valid model file: ") + e.what());
      }
      model_source_ = f.string();
    } else {
      model_ = pps::PpsModel(preset(P.get_string("representation")));
    }
    // Learner and geometry.
    lp_.buffer_window_s = P.get_double("buffer_window_s");
    lp_.buffer_max_samples = static_cast<int>(P.get_int("buffer_max_samples"));
    lp_.min_buffered_samples = static_cast<int>(P.get_int("min_buffered_samples"));
    lp_.idle_clear_s = P.get_double("idle_clear_s");
    lp_.learning_enabled = P.get_bool("learning");
    lp_.contact.pressure_threshold = P.get_double("pressure_threshold");
    lp_.contact.min_taxels = static_cast<int>(P.get_int("min_taxels"));
    geometry_.stimulus_radius_m = P.get_double("stimulus_radius_m");
    geometry_.distance_offset_m = P.get_double("distance_offset_m");
    geometry_.rf.shape = pps::ReceptiveFieldShape::kNone;  // the skin already decided what is inside the field
    noise_sd_m_ = P.get_double("noise_sd_m");
    velocity_noise_sd_mps_ = P.get_double("velocity_noise_sd_mps");
    noise_ = std::make_unique<core::RngStream>(ctx.rng("noise"));
    aggregate_threshold_ = P.get_double("aggregate_threshold");
    prefix_ = P.get_string("topic_prefix");
    if (prefix_.empty() || prefix_.back() == '/') P.fail("topic_prefix", "a topic name prefix such as 'pps'");
    trace_ = P.get_bool("trace");
    if (trace_) trace_csv_ << "t,part,taxel,object,d_m,ttc_s,activation\n";
    output_dir_ = ctx.output_dir();
    const std::string mo = P.get_string("model_out");
    if (mo == "none") {
      model_out_.clear();
    } else if (mo.empty()) {
      model_out_ = output_dir_ / (instance_ == "pps" ? std::string("pps_model.json") : instance_ + "_model.json");
    } else {
      model_out_ = std::filesystem::path(mo).is_relative() ? output_dir_ / mo : std::filesystem::path(mo);
    }

    // Parts.
    const world::Located parts = P.get_node("parts");
    if (!parts.node.IsMap() || parts.node.size() == 0) P.fail("parts", "a map of at least one skin part");
    for (auto it = parts.node.begin(); it != parts.node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      const world::Located at = parts.child(it->second, name);
      if (name.empty() || name.find('/') != std::string::npos) at.fail("a skin part name without '/'");
      if (!at.node.IsMap()) at.fail("a map {layout, frame, position, rpy}");
      check_skin_has_part(ctx, name, at);
      world::MapReader r(at, std::vector<std::string>(std::begin(kPartKeys), std::end(kPartKeys)));
      r.finish();
      configure_part(ctx, name, r, at, base);
    }
    learner_ = std::make_unique<pps::PpsLearner>(model_, lp_);
    model_.update_caches();
    initial_model_ = model_;
    command_sub_ = ctx.bus().subscribe<msgs::PpsCommand>(prefix_ + "/command");

    // Taxels to plot: checked now, drawn at finish.
    for (const auto& s : P.get_strings("plot_taxels")) {
      std::string part = parts_.size() == 1 ? parts_[0].name : "";
      std::string id_text = s;
      if (const auto slash = s.find('/'); slash != std::string::npos) {
        part = s.substr(0, slash);
        id_text = s.substr(slash + 1);
      }
      const int pi = model_.part_index(part);
      char* end = nullptr;
      const long id = std::strtol(id_text.c_str(), &end, 10);
      if (pi < 0 || id_text.empty() || *end != '\0' || model_.parts()[pi].index_of(static_cast<int>(id)) < 0) {
        P.fail("plot_taxels", "'<part>/<representative id>' of a configured part ('" + s + "' is not)");
      }
      plots_.push_back({pi, model_.parts()[pi].index_of(static_cast<int>(id))});
    }
  }

  // A simulation reset: back to the initial model (file or empty), buffers and contact state
  // cleared, learning as configured.
  void reset(plugin::ResetContext&) override {
    model_ = initial_model_;
    learner_->clear_buffers();
    learner_->set_learning_enabled(lp_.learning_enabled);
    for (auto& p : parts_) {
      p.in_contact = false;
      std::fill(p.activation.begin(), p.activation.end(), 0.0);
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    for (const auto& c : command_sub_.take()) apply_command(*c.msg);
    for (auto& part : parts_) {
      // Stimuli and contacts in publication order (the skin publishes stimuli first).
      auto stimuli = part.stimuli_sub.take();
      auto contacts = part.contacts_sub.take();
      size_t si = 0, ci = 0;
      while (si < stimuli.size() || ci < contacts.size()) {
        const bool take_stimuli = ci == contacts.size() ||
                                  (si < stimuli.size() && stimuli[si].stamp.seq < contacts[ci].stamp.seq);
        if (take_stimuli) {
          on_stimuli(part, stimuli[si].stamp.t, *stimuli[si].msg);
          ++si;
        } else {
          on_contacts(part, contacts[ci].stamp.t, *contacts[ci].msg);
          ++ci;
        }
      }
      publish(part, ctx.t());
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    nlohmann::json meta = {{"learned_by", "periskin pps plugin"},
                           {"instance", instance_},
                           {"initial_model", model_source_},
                           {"sim_time_s", ctx.t()}};
    if (!model_out_.empty()) {
      std::filesystem::create_directories(model_out_.parent_path());
      pps::save_model(model_, model_out_, meta);
    }
    const auto hist = ctx.output_dir() / (instance_ + "_histograms.csv");
    core::write_file_atomic(hist, pps::histograms_csv(model_));
    if (trace_) core::write_file_atomic(ctx.output_dir() / (instance_ + "_trace.csv"), trace_csv_.str());
    if (!plots_.empty()) {
      const auto dir = ctx.output_dir() / (instance_ + "_landscapes");
      std::filesystem::create_directories(dir);
      for (const auto& [pi, ti] : plots_) {
        const auto& part = model_.parts()[pi];
        const std::string title = instance_ + ": " + part.name + " taxel " + std::to_string(part.taxels[ti].id);
        try {
          for (const auto& png : pps::plot_landscape(model_, pi, ti, dir, title)) plot_files_.push_back(png.string());
        } catch (const core::Error& e) {
          core::log().warn("{}: landscape plot failed (the CSVs are written): {}", instance_, e.what());
        }
      }
      core::log().info("{}: landscape plots in {}", instance_, dir.string());
    }
    if (!model_out_.empty()) core::log().info("{}: learned model {}", instance_, model_out_.string());
  }

  nlohmann::json summary() const override {
    const auto offsets = pps::model_offsets(model_);
    const auto part_offs = pps::part_offsets(offsets);
    nlohmann::json taxels = nlohmann::json::object();
    const bool one_part = parts_.size() == 1;
    for (const auto& t : offsets) {
      if (!configured(t.part)) continue;
      nlohmann::json e = {{"part", t.part}, {"valid", t.valid}, {"total_weight", t.total_weight}};
      if (t.valid) {
        e["regression_offset_m"] = t.offset_m;
        e["slope_m_per_s"] = t.slope_m_per_s;
        e["width_m"] = t.width_m;
      }
      taxels[one_part ? std::to_string(t.taxel_id) : t.part + "/" + std::to_string(t.taxel_id)] = e;
    }
    nlohmann::json parts = nlohmann::json::object();
    for (const auto& p : parts_) {
      nlohmann::json j = {{"frame", p.frame},
                          {"robot", p.robot},
                          {"representatives", p.repr_ids.size()},
                          {"samples", p.samples},
                          {"positive_samples", p.positive_samples},
                          {"negative_samples", p.negative_samples},
                          {"contact_onsets", p.contact_onsets},
                          {"learning_events", p.learning_events},
                          {"max_activation", p.max_activation}};
      for (const auto& po : part_offs) {
        if (po.part != p.name) continue;
        j["offset_taxels"] = po.taxels;
        j["mean_offset_m"] = po.mean_m;
        j["sd_offset_m"] = po.sd_m;
      }
      // Widths (the landscape's breadth across its ridge) as a mean over the part.
      double w = 0.0;
      int n = 0;
      for (const auto& t : offsets) {
        if (t.part == p.name && t.valid) {
          w += t.width_m;
          ++n;
        }
      }
      if (n) j["mean_width_m"] = w / n;
      parts[p.name] = j;
    }
    nlohmann::json out = {{"taxels", taxels},
                          {"parts", parts},
                          {"learning", learner_ ? learner_->learning_enabled() : false},
                          {"modality", model_.params().modality == pps::Modality::kDistanceOnly ? "1d" : "2d"},
                          {"model_out", model_out_.string()},
                          {"plots", plot_files_}};
    return out;
  }

 private:
  struct Part {
    std::string name;
    int model_index = -1;
    std::string robot, frame;
    std::vector<int> repr_ids;          // model order
    std::vector<Vec3> p_F, n_F;         // per representative
    std::map<int, int> index_of_repr;   // representative id -> model taxel index
    std::vector<int> representative_of; // physical id -> representative id (-1)
    std::vector<double> activation;
    bus::Subscription<msgs::SkinStimuli> stimuli_sub;
    bus::Subscription<msgs::SkinContacts> contacts_sub;
    bus::Publisher<msgs::TaxelActivations> activations_pub;
    bus::Publisher<msgs::PpsLearningEvent> events_pub;
    bus::Publisher<msgs::PpsAggregate> aggregate_pub;
    bool in_contact = false;
    uint64_t samples = 0, positive_samples = 0, negative_samples = 0;
    int64_t contact_onsets = 0, learning_events = 0;
    double max_activation = 0.0;
  };

  bool configured(const std::string& part) const {
    return std::any_of(parts_.begin(), parts_.end(), [&](const Part& p) { return p.name == part; });
  }

  // With skin plugin blocks in the world, the part must be one of theirs (the learner
  // would otherwise wait for topics nobody publishes). Without (a replay), no check.
  static void check_skin_has_part(plugin::ConfigureContext& ctx, const std::string& name, const world::Located& at) {
    std::vector<std::string> known;
    bool any_skin = false;
    for (const auto& ps : ctx.world_spec().plugins) {
      if (ps.type != "skin") continue;
      any_skin = true;
      const YAML::Node parts = ps.params ? ps.params["parts"] : YAML::Node();
      if (!parts || !parts.IsMap()) continue;
      for (auto it = parts.begin(); it != parts.end(); ++it) {
        const std::string k = it->first.as<std::string>();
        if (k == name) return;
        known.push_back(k);
      }
    }
    if (!any_skin) return;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    at.fail("a part of the world's skin plugin (its parts: " + list + ")");
  }

  void configure_part(plugin::ConfigureContext& ctx, const std::string& name, world::MapReader& r,
                      const world::Located& at, const std::filesystem::path& base) {
    Part part;
    part.name = name;
    skin::LayoutOptions lo;
    if (r.has("normalize_normals")) lo.normalize_normals = r.at("normalize_normals").as_bool();
    const world::Located layout_at = r.get("layout");
    std::filesystem::path file = layout_at.as_string();
    if (file.is_relative()) file = base / file;
    if (!std::filesystem::exists(file)) layout_at.fail("an existing skin position file ('" + file.string() + "' is not)");
    const skin::SkinLayout layout = skin::load_skin_layout(file, lo);
    std::string frame;
    if (r.has("frame")) {
      frame = r.at("frame").as_string();
    } else if (!layout.frame_name().empty()) {
      frame = layout.frame_name();
    } else {
      at.fail("a 'frame' (the position file has no frameName)");
    }
    // "<robot>/<frame>" for a robot's frame, else a world object's name.
    const auto slash = frame.find('/');
    if (slash != std::string::npos && ctx.world().has_robot(frame.substr(0, slash))) {
      part.robot = frame.substr(0, slash);
      part.frame = frame.substr(slash + 1);
    } else {
      part.frame = frame;
    }
    const Vec3 pos = r.has("position") ? r.at("position").as_vec3() : Vec3::Zero();
    Vec3 rpy = Vec3::Zero();
    if (r.has("rpy") && r.has("rpy_deg")) r.at("rpy_deg").fail("either rpy or rpy_deg, not both");
    if (r.has("rpy")) rpy = r.at("rpy").as_vec3();
    if (r.has("rpy_deg")) rpy = r.at("rpy_deg").as_vec3() * (M_PI / 180.0);
    const Pose X_FP = make_pose(pos, rotation_from_rpy(rpy));

    // The layout's representatives, and the model part (added empty or checked).
    std::vector<int> reprs;
    for (const auto& [rid, members] : layout.representatives()) {
      if (rid >= 0 && layout.index_of(rid) >= 0) reprs.push_back(rid);
    }
    if (reprs.empty()) layout_at.fail("a position file with representative taxels (taxel2Repr)");
    part.representative_of.assign(static_cast<size_t>(layout.channels()), -1);
    for (const auto& t : layout.taxels()) {
      if (t.id >= 0 && t.id < layout.channels()) part.representative_of[static_cast<size_t>(t.id)] = t.representative;
    }
    part.model_index = model_.part_index(name);
    if (part.model_index < 0) {
      if (!model_source_.empty()) {
        std::string have;
        for (const auto& p : model_.parts()) have += (have.empty() ? "" : ", ") + p.name;
        ctx.params().fail("model", "a model with part '" + name + "' (" + model_source_ + " has: " + have + ")");
      }
      model_.add_part(name, reprs, part.representative_of);
      part.model_index = model_.part_index(name);
    }
    const pps::PartModel& pm = model_.parts()[static_cast<size_t>(part.model_index)];
    for (int rid : reprs) {
      if (pm.index_of(rid) < 0) {
        ctx.params().fail("model", "part '" + name + "' with representative " + std::to_string(rid) +
                                       " of " + file.string());
      }
    }
    for (size_t k = 0; k < pm.taxels.size(); ++k) {
      const int rid = pm.taxels[k].id;
      const int li = layout.index_of(rid);
      if (li < 0) {
        ctx.params().fail("model", "representatives that are taxels of " + file.string() + " (part '" + name +
                                       "' has " + std::to_string(rid) + ")");
      }
      const auto& tx = layout.taxels()[static_cast<size_t>(li)];
      part.repr_ids.push_back(rid);
      part.p_F.push_back(X_FP * tx.p_PT);
      part.n_F.push_back(X_FP.linear() * tx.n_P);
      part.index_of_repr[rid] = static_cast<int>(k);
    }
    part.activation.assign(part.repr_ids.size(), 0.0);
    for (const auto& p : parts_) {
      if (p.name == name) at.fail("a part configured once");
    }
    part.stimuli_sub = ctx.bus().subscribe<msgs::SkinStimuli>("skin/" + name + "/stimuli");
    part.contacts_sub = ctx.bus().subscribe<msgs::SkinContacts>("skin/" + name + "/contacts");
    part.activations_pub = ctx.bus().advertise<msgs::TaxelActivations>(prefix_ + "/" + name + "/activations");
    part.events_pub = ctx.bus().advertise<msgs::PpsLearningEvent>(prefix_ + "/" + name + "/learning_events");
    part.aggregate_pub = ctx.bus().advertise<msgs::PpsAggregate>(prefix_ + "/" + name + "/aggregate");
    parts_.push_back(std::move(part));
  }

  void apply_command(const msgs::PpsCommand& c) {
    if (!c.part.empty() && !configured(c.part)) {
      core::log().warn("{}: command '{}' for unknown part '{}' ignored", instance_, c.action, c.part);
      return;
    }
    if (c.action == "learning_on") {
      learner_->set_learning_enabled(true);
    } else if (c.action == "learning_off") {
      learner_->set_learning_enabled(false);
    } else if (c.action == "clear_buffers") {
      learner_->clear_buffers();
    } else if (c.action == "reset") {
      learner_->reset(true);
    } else if (c.action == "save" || c.action == "load") {
      save_or_load(c);
    } else {
      core::log().warn("{}: unknown command '{}' ignored (learning_on, learning_off, clear_buffers, reset, save, load)",
                       instance_, c.action);
    }
  }

  // Commands "save" and "load" (msgs::PpsCommand): the model to or from a file at run time.
  // A load must keep every configured part with the same representatives in the same order
  // (the parts' indices into the model stay valid); buffers are cleared after a load.
  void save_or_load(const msgs::PpsCommand& c) {
    if (c.path.empty()) {
      core::log().warn("{}: command '{}' without a path ignored", instance_, c.action);
      return;
    }
    const std::filesystem::path f = std::filesystem::path(c.path).is_relative() ? output_dir_ / c.path
                                                                                  : std::filesystem::path(c.path);
    try {
      if (c.action == "save") {
        if (f.has_parent_path()) std::filesystem::create_directories(f.parent_path());
        pps::save_model(model_, f, {{"learned_by", "periskin pps plugin"}, {"instance", instance_},
                                    {"initial_model", model_source_}, {"saved_by", "command save"}});
        core::log().info("{}: model saved to {}", instance_, f.string());
        return;
      }
      pps::PpsModel loaded = pps::load_model_any(f);
      for (const auto& p : parts_) {
        const int li = loaded.part_index(p.name);
        bool same = li == p.model_index;
        if (same) {
          const auto& a = loaded.parts()[static_cast<size_t>(li)].taxels;
          const auto& b = model_.parts()[static_cast<size_t>(p.model_index)].taxels;
          same = a.size() == b.size();
          for (size_t k = 0; same && k < a.size(); ++k) same = a[k].id == b[k].id;
        }
        if (!same) {
          core::log().warn("{}: load {} refused: part '{}' is missing or has other representatives",
                           instance_, f.string(), p.name);
          return;
        }
      }
      model_ = std::move(loaded);
      model_.update_caches();
      learner_->clear_buffers();
      model_source_ = f.string();
      core::log().info("{}: model loaded from {}", instance_, f.string());
    } catch (const core::Error& e) {
      core::log().warn("{}: command '{}' failed: {}", instance_, c.action, e.what());
    }
  }

  // One skin update's stimuli: the measured sample of each representative (its own taxel's
  // entries; noise applied here) feeds the learner's buffer and the activation.
  void on_stimuli(Part& part, double t, const msgs::SkinStimuli& m) {
    std::fill(part.activation.begin(), part.activation.end(), 0.0);
    for (const auto& s : m.stimuli) {
      if (s.taxel != s.representative) continue;
      const auto it = part.index_of_repr.find(s.taxel);
      if (it == part.index_of_repr.end()) continue;
      Vec3 p = s.p_TS, v = s.v_TS_T;
      if (noise_sd_m_ > 0.0) {
        for (int i = 0; i < 3; ++i) p[i] += noise_->normal(0.0, noise_sd_m_);
      }
      if (velocity_noise_sd_mps_ > 0.0) {
        for (int i = 0; i < 3; ++i) v[i] += noise_->normal(0.0, velocity_noise_sd_mps_);
      }
      const auto sample = pps::stimulus_sample(p, v, geometry_);
      if (!sample) continue;
      const int k = it->second;
      const double a = model_.activation(part.model_index, k, sample->d, sample->ttc);
      part.activation[static_cast<size_t>(k)] = std::max(part.activation[static_cast<size_t>(k)], a);
      if (learner_->learning_enabled()) {
        learner_->observe(part.model_index, k, t, sample->d, sample->ttc);
        ++part.samples;
      }
      if (trace_) {
        trace_csv_ << t << ',' << part.name << ',' << s.taxel << ',' << s.object << ',' << sample->d << ','
                   << (std::isfinite(sample->ttc) ? std::to_string(sample->ttc) : std::string("inf")) << ','
                   << a << '\n';
      }
    }
    for (double a : part.activation) part.max_activation = std::max(part.max_activation, a);
  }

  // Contact events: a qualifying contact (mean pressure above the threshold, at least
  // min_taxels taxels, some with a representative) trains once, at its onset; the part must
  // be free of qualifying contacts for one skin update before the next one trains.
  void on_contacts(Part& part, double t, const msgs::SkinContacts& m) {
    std::set<int> touched_taxels, touched_reprs;
    for (const auto& c : m.contacts) {
      if (!(c.pressure > lp_.contact.pressure_threshold) || static_cast<int>(c.taxels.size()) < lp_.contact.min_taxels) {
        continue;
      }
      for (int id : c.taxels) {
        if (id < 0 || id >= static_cast<int>(part.representative_of.size())) continue;
        const int rid = part.representative_of[static_cast<size_t>(id)];
        if (rid < 0 || !part.index_of_repr.count(rid)) continue;
        touched_taxels.insert(id);
        touched_reprs.insert(rid);
      }
    }
    const bool now = !touched_reprs.empty();
    const bool onset = now && !part.in_contact;
    part.in_contact = now;
    if (!onset) return;
    ++part.contact_onsets;
    const auto ev = learner_->on_contact(part.model_index, t, std::vector<int>(touched_reprs.begin(), touched_reprs.end()));
    if (!ev) return;
    ++part.learning_events;
    part.positive_samples += ev->positive_samples;
    part.negative_samples += ev->negative_samples;
    msgs::PpsLearningEvent out;
    out.part = part.name;
    out.t = t;
    out.touched_taxels.assign(touched_taxels.begin(), touched_taxels.end());
    out.positive_taxels = ev->positive_taxels;
    out.negative_taxels = ev->negative_taxels;
    out.positive_samples = ev->positive_samples;
    out.negative_samples = ev->negative_samples;
    part.events_pub.publish(std::move(out));
  }

  void publish(Part& part, double /*t*/) {
    msgs::TaxelActivations a;
    a.part = part.name;
    a.robot = part.robot;
    a.frame = part.frame;
    a.taxel_ids = part.repr_ids;
    a.activation = part.activation;
    a.p_F.assign(part.p_F.begin(), part.p_F.end());
    a.n_F.assign(part.n_F.begin(), part.n_F.end());
    part.activations_pub.publish(std::move(a));
    std::vector<pps::TaxelActivation> ta(part.repr_ids.size());
    for (size_t k = 0; k < ta.size(); ++k) ta[k] = {part.p_F[k], part.n_F[k], part.activation[k]};
    const pps::PartAggregate g = pps::aggregate(ta, aggregate_threshold_);
    msgs::PpsAggregate m;
    m.part = part.name;
    m.robot = part.robot;
    m.frame = part.frame;
    m.active = g.active;
    m.p_F = g.p_L;
    m.n_F = g.n_L;
    m.max_activation = *std::max_element(part.activation.begin(), part.activation.end());
    m.num_active = g.num_active;
    m.threshold = aggregate_threshold_;
    part.aggregate_pub.publish(std::move(m));
  }

  std::string instance_;
  pps::PpsModel model_, initial_model_;
  std::string model_source_;
  pps::LearnerParams lp_;
  pps::GeometryParams geometry_;
  std::unique_ptr<pps::PpsLearner> learner_;
  double noise_sd_m_ = 0.0, velocity_noise_sd_mps_ = 0.0;
  std::unique_ptr<core::RngStream> noise_;
  double aggregate_threshold_ = pps::kAggregateThresholdPaper;
  std::string prefix_;
  bool trace_ = false;
  std::ostringstream trace_csv_;
  std::filesystem::path output_dir_, model_out_;
  std::vector<Part> parts_;
  std::vector<std::pair<int, int>> plots_;
  std::vector<std::string> plot_files_;
  bus::Subscription<msgs::PpsCommand> command_sub_;
};

PERISKIN_PLUGIN(PpsPlugin, "pps", "peripersonal-space learner: per-taxel D x TTC activations learned from skin contacts")

}  // namespace periskin::plugins
