// timeline: rows per taxel from the skin, learner and controller topics, time above the
// threshold, and located errors for bad taxel names.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_stimuli.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"

namespace periskin::test {
namespace {

// Publishes, for part "p", taxel 3: a stimulus at D = 0.2 - 0.1 t, activation t / 2 (<= 1),
// a contact on taxel 3 from t = 1.5 s; and a controller state of chain "p+q" moving at
// 0.1 m/s from t = 1 s.
class TimelineSource : public plugin::Plugin {
 public:
  static plugin::Schema schema() { return {}; }
  void configure(plugin::ConfigureContext& ctx) override {
    stimuli_ = ctx.bus().advertise<msgs::SkinStimuli>("skin/p/stimuli");
    contacts_ = ctx.bus().advertise<msgs::SkinContacts>("skin/p/contacts");
    act_ = ctx.bus().advertise<msgs::TaxelActivations>("pps/p/activations");
    state_ = ctx.bus().advertise<msgs::ControllerState>("controller/ctl/state");
  }
  void post_step(plugin::PostStepContext& ctx) override {
    const double t = ctx.t();
    msgs::SkinStimuli s;
    s.part = "p";
    msgs::TaxelStimulus x;
    x.taxel = x.representative = 3;
    x.D = 0.2 - 0.1 * t;
    s.stimuli.push_back(x);
    x.taxel = 4;  // another taxel: not recorded
    x.D = 0.01;
    s.stimuli.push_back(x);
    stimuli_.publish(s);
    msgs::SkinContacts c;
    c.part = "p";
    if (t >= 1.5) c.contacts.push_back(msgs::SkinContact{{3, 4}});
    contacts_.publish(c);
    msgs::TaxelActivations a;
    a.part = "p";
    a.taxel_ids = {3, 5};
    a.activation = {std::min(1.0, t / 2), 0.9};
    act_.publish(a);
    msgs::ControllerState st;
    st.chain = "p+q";
    st.active = t >= 1.0;
    st.v_W = st.active ? Eigen::Vector3d(0, 0.1, 0) : Eigen::Vector3d::Zero();
    state_.publish(st);
  }

 private:
  bus::Publisher<msgs::SkinStimuli> stimuli_;
  bus::Publisher<msgs::SkinContacts> contacts_;
  bus::Publisher<msgs::TaxelActivations> act_;
  bus::Publisher<msgs::ControllerState> state_;
};
PERISKIN_PLUGIN(TimelineSource, "test_timeline_source", "test: timeline inputs")

std::filesystem::path write_world(const std::string& name, const std::string& timeline_params,
                                  bool with_controller = true) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin_timeline_test";
  std::filesystem::create_directories(dir);
  std::string text = "name: " + name + "\nseed: 1\nduration: 2.0\nphysics: {time_step: 0.01}\nplugins:\n"
                     "  - type: test_timeline_source\n    name: src\n"
                     "  - type: timeline\n    name: tl\n    priority: 10\n    params: {" + timeline_params + "}\n";
  if (with_controller) text += "  - type: controller\n    name: ctl\n    params: {parts: [p]}\n";
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

TEST(timeline, RowsFollowTheTopics) {
  const auto file = write_world("timeline_rows", "taxels: [p/3], controller: ctl, threshold: 0.4", false);
  // No controller instance in this world: the parameter names a missing instance.
  try {
    runner::Simulation sim(world::load_world_file(file), file.parent_path() / "out_rows");
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controller"), std::string::npos) << e.what();
  }
  const auto file2 = write_world("timeline_rows2", "taxels: [p/3], threshold: 0.4", false);
  const auto out = file2.parent_path() / "out_rows2";
  runner::Simulation sim(world::load_world_file(file2), out);
  sim.run(2.0);
  sim.finish();
  std::ifstream in(out / "tl.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "t,taxel,distance_m,activation,part_contact,taxel_contact,controller_speed_mps,controller_active");
  int rows = 0, contacts = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[8];
    for (auto& x : f) std::getline(ss, x, ',');
    const double t = std::stod(f[0]);
    EXPECT_EQ(f[1], "p/3");
    EXPECT_NEAR(std::stod(f[2]), 0.2 - 0.1 * t, 1e-6) << line;
    EXPECT_NEAR(std::stod(f[3]), std::min(1.0, t / 2), 1e-6) << line;
    EXPECT_EQ(f[4] == "1", t >= 1.5 - 1e-9) << line;
    contacts += f[5] == "1";
    ++rows;
  }
  EXPECT_EQ(rows, 200);
  EXPECT_GT(contacts, 40);
  const auto s = sim.summary()["plugins"]["tl"]["taxels"]["p/3"];
  EXPECT_NEAR(s["max_activation"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(s["time_above_threshold_s"].get<double>(), 2.0 - 0.8, 0.02);
}

TEST(timeline, BadTaxelNamesAreNamed) {
  for (const char* bad : {"taxels: [p3]", "taxels: [p/x]", "taxels: [/3]", "taxels: []"}) {
    const auto file = write_world("timeline_bad", bad, false);
    try {
      runner::Simulation sim(world::load_world_file(file), file.parent_path() / "out_bad");
      ADD_FAILURE() << "expected an error for " << bad;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("taxels"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace periskin::test
