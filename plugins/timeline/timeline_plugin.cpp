// timeline: the paper's Figs 10-11 for chosen taxels — over time, the stimulus distance to
// each taxel with the controller's speed shaded, the taxel's PPS activation with the
// controller's threshold, and the skin contacts of its part shaded.
//
// Senses (bus only): skin/<part>/stimuli (msgs::SkinStimuli: D of every stimulus in the
//   taxel's receptive field; the nearest is recorded), <pps_prefix>/<part>/activations
//   (msgs::TaxelActivations), skin/<part>/contacts (msgs::SkinContacts: any contact on the
//   part, and whether it covers the taxel), controller/<controller>/state
//   (msgs::ControllerState: |v_W| of the chain whose parts include the taxel's part).
// Frames: D in the taxel frame T (+z outward normal, eq. 1); speeds in the world W.
// Phase: PostStep at the plugin's rate (give it the skin's rate and a priority after the
//   pps learner and the controller, so that each row sees the newest messages).
// Parameters:
//   taxels      string list  `<part>/<representative id>` recorded                (required)
//   pps_prefix  string       topic prefix of the learner                          ("pps")
//   controller  string       controller instance ('' = none)                       ("")
//   threshold   double       line drawn on the activation panels [0, 1]           (0.4)
//   plot_window_s  [start, end] s  time span drawn ([] = the whole run; the CSV has all) ([])
// Output: <out>/<instance>.csv — t, taxel, distance_m (nearest stimulus D, empty when none
//   is in the field), activation, part_contact (0/1), taxel_contact (0/1),
//   controller_speed_mps, controller_active (0/1) — one row per taxel per update; and
//   <out>/<instance>.png (tools/plot/pps_timeline.py). summary: per taxel rows,
//   max_activation, time_above_threshold_s.
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_stimuli.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/atomic_file.h"
#include "engine/plugin/registry.h"
#include "engine/runner/plot_script.h"

namespace periskin::plugins {

class TimelinePlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("taxels", ParamType::kStringList, "<part>/<representative id> recorded");
    s.add("pps_prefix", ParamType::kString, "topic prefix of the PPS learner").def(std::string("pps"));
    s.add("controller", ParamType::kString, "controller instance ('' = none)").def(std::string(""));
    s.add("threshold", ParamType::kDouble, "activation threshold drawn").range(0, 1).def(0.4);
    s.add("plot_window_s", ParamType::kDoubleList, "[start, end] drawn ([] = the whole run)")
        .unit("s").range(0, 1e7).def_node(YAML::Load("[]"));
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    instance_ = ctx.instance_name();
    threshold_ = P.get_double("threshold");
    window_ = P.get_doubles("plot_window_s");
    if (!window_.empty() && (window_.size() != 2 || window_[0] >= window_[1])) {
      P.fail("plot_window_s", "[] or [start, end] with start < end");
    }
    const std::string prefix = P.get_string("pps_prefix");
    for (const auto& t : P.get_strings("taxels")) {
      const size_t slash = t.rfind('/');
      char* end = nullptr;
      const long id = slash == std::string::npos ? -1 : std::strtol(t.c_str() + slash + 1, &end, 10);
      if (slash == std::string::npos || slash == 0 || id < 0 || !end || *end != '\0') {
        P.fail("taxels", "entries '<part>/<representative id>' ('" + t + "' is not)");
      }
      Taxel x;
      x.label = t;
      x.part = t.substr(0, slash);
      x.id = static_cast<int>(id);
      if (!parts_.count(x.part)) {
        Part p;
        p.stimuli = ctx.bus().subscribe<msgs::SkinStimuli>("skin/" + x.part + "/stimuli");
        p.contacts = ctx.bus().subscribe<msgs::SkinContacts>("skin/" + x.part + "/contacts");
        p.activations = ctx.bus().subscribe<msgs::TaxelActivations>(prefix + "/" + x.part + "/activations");
        parts_.emplace(x.part, std::move(p));
      }
      taxels_.push_back(x);
    }
    if (taxels_.empty()) P.fail("taxels", "at least one '<part>/<representative id>'");
    controller_ = ctx.instance_param("controller", "controller");
    if (!controller_.empty()) {
      states_ = ctx.bus().subscribe<msgs::ControllerState>("controller/" + controller_ + "/state");
    }
    csv_ << "t,taxel,distance_m,activation,part_contact,taxel_contact,controller_speed_mps,controller_active\n";
    csv_.precision(7);
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const double dt_row = last_t_ < 0 ? 0.0 : ctx.t() - last_t_;
    last_t_ = ctx.t();
    // Newest message of each part's topics.
    for (auto& [name, p] : parts_) {
      if (auto s = p.stimuli.take_latest()) p.last_stimuli = s;
      if (auto c = p.contacts.take_latest()) p.last_contacts = c;
      if (auto a = p.activations.take_latest()) p.last_activations = a;
    }
    if (states_.valid()) {
      for (const auto& e : states_.take()) chain_state_[e.msg->chain] = e.msg;
    }
    for (auto& x : taxels_) {
      const Part& p = parts_.at(x.part);
      double d = std::numeric_limits<double>::quiet_NaN();
      if (p.last_stimuli) {
        for (const auto& s : p.last_stimuli->stimuli) {
          if (s.taxel == x.id && (std::isnan(d) || std::abs(s.D) < std::abs(d))) d = s.D;
        }
      }
      double a = 0.0;
      if (p.last_activations) {
        const auto& m = *p.last_activations;
        for (size_t i = 0; i < m.taxel_ids.size(); ++i) {
          if (m.taxel_ids[i] == x.id) a = m.activation[i];
        }
      }
      bool part_contact = false, taxel_contact = false;
      if (p.last_contacts) {
        for (const auto& c : p.last_contacts->contacts) {
          part_contact = true;
          for (int t : c.taxels) taxel_contact = taxel_contact || t == x.id;
        }
      }
      double speed = 0.0;
      bool active = false;
      for (const auto& [chain, st] : chain_state_) {
        if (!chain_has_part(chain, x.part)) continue;
        speed = st->v_W.norm();
        active = st->active;
      }
      x.max_activation = std::max(x.max_activation, a);
      if (a > threshold_) x.time_above += dt_row;
      ++x.rows;
      csv_ << ctx.t() << ',' << x.label << ',';
      if (!std::isnan(d)) csv_ << d;
      csv_ << ',' << a << ',' << part_contact << ',' << taxel_contact << ',' << speed << ',' << active << '\n';
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    const auto csv = ctx.output_dir() / (instance_ + ".csv");
    core::write_file_atomic(csv, csv_.str());
    std::ostringstream th;
    th << threshold_;
    std::vector<std::string> args = {csv.string(), (ctx.output_dir() / (instance_ + ".png")).string(),
                                     "--threshold", th.str()};
    if (!window_.empty()) {
      for (const std::string& a : {std::string("--tmin"), std::to_string(window_[0]), std::string("--tmax"),
                                   std::to_string(window_[1])}) {
        args.push_back(a);
      }
    }
    runner::run_plot_script("pps_timeline.py", args);
  }

  nlohmann::json summary() const override {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& x : taxels_) {
      j["taxels"][x.label] = {{"rows", x.rows}, {"max_activation", x.max_activation},
                              {"time_above_threshold_s", x.time_above}};
    }
    j["threshold"] = threshold_;
    return j;
  }

 private:
  struct Taxel {
    std::string label, part;
    int id = -1;
    double max_activation = 0.0, time_above = 0.0;
    int rows = 0;
  };
  struct Part {
    bus::Subscription<msgs::SkinStimuli> stimuli;
    bus::Subscription<msgs::SkinContacts> contacts;
    bus::Subscription<msgs::TaxelActivations> activations;
    std::shared_ptr<const msgs::SkinStimuli> last_stimuli;
    std::shared_ptr<const msgs::SkinContacts> last_contacts;
    std::shared_ptr<const msgs::TaxelActivations> last_activations;
  };

  /// Controller chains are named by their parts joined with '+'.
  static bool chain_has_part(const std::string& chain, const std::string& part) {
    size_t start = 0;
    while (start <= chain.size()) {
      const size_t end = chain.find('+', start);
      if (chain.substr(start, end == std::string::npos ? std::string::npos : end - start) == part) return true;
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return false;
  }

  std::string instance_, controller_;
  double threshold_ = 0.4, last_t_ = -1.0;
  std::vector<double> window_;
  std::vector<Taxel> taxels_;
  std::map<std::string, Part> parts_;
  bus::Subscription<msgs::ControllerState> states_;
  std::map<std::string, std::shared_ptr<const msgs::ControllerState>> chain_state_;
  std::ostringstream csv_;
};

PERISKIN_PLUGIN(TimelinePlugin, "timeline",
                "Figs 10-11: stimulus distance, activation and contacts of chosen taxels over time")

}  // namespace periskin::plugins
