// --set INSTANCE.PARAM=VALUE overrides of plugin parameters.
#include "engine/world/world_override.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace periskin::world {
namespace {

WorldSpec spec_with_plugins() {
  WorldSpec s;
  s.file = "w.yaml";
  PluginSpec a;
  a.type = "controller";
  a.name = "ctl";
  a.params = YAML::Load("{behaviour: avoid, speed: 0.1}");
  PluginSpec b;
  b.type = "pps";
  b.name = "pps";
  s.plugins = {a, b};
  return s;
}

TEST(WorldOverride, SetsScalarsListsAndNestedKeys) {
  WorldSpec s = spec_with_plugins();
  apply_param_override(s, "ctl.behaviour=off");
  apply_param_override(s, "ctl.parts=[l_forearm, r_hand]");
  apply_param_override(s, "pps.parts.l_forearm.layout=a/b.txt");
  EXPECT_EQ(s.plugins[0].params["behaviour"].as<std::string>(), "off");
  EXPECT_EQ(s.plugins[0].params["speed"].as<double>(), 0.1);  // untouched
  EXPECT_EQ(s.plugins[0].params["parts"].size(), 2u);
  EXPECT_EQ(s.plugins[1].params["parts"]["l_forearm"]["layout"].as<std::string>(), "a/b.txt");
  apply_param_override(s, "ctl.speed=0.25");
  EXPECT_EQ(s.plugins[0].params["speed"].as<double>(), 0.25);
}

TEST(WorldOverride, BadAssignmentsAreNamed) {
  struct Case {
    const char* text;
    const char* expect;
  };
  for (const Case& c : {Case{"ctl.behaviour", "no '='"}, Case{"ctl=off", "no parameter name"},
                        Case{"nope.speed=1", "no plugin instance 'nope'"},
                        Case{"ctl..speed=1", "an empty name"}, Case{"ctl.speed=[1, 2", "not valid YAML"},
                        Case{"ctl.speed.x=1", "'speed' is not a map"}}) {
    WorldSpec s = spec_with_plugins();
    try {
      apply_param_override(s, c.text);
      ADD_FAILURE() << "no error for " << c.text;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.text), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace periskin::world
