// The adapter's Bottle layouts: skin_events, stimulus events, aggregated PPS events, joint
// commands, RPC behaviour commands, port names, iCub part tables; and every line of a real
// /skinManager/skin_events:o recording decodes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "plugins/yarp/adapter/behaviour_command.h"
#include "plugins/yarp/adapter/event_bottles.h"
#include "plugins/yarp/adapter/icub_parts.h"
#include "plugins/yarp/adapter/joint_command.h"
#include "plugins/yarp/adapter/port_names.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "tests/support/test_paths.h"

namespace periskin::yarp {
namespace {

TEST(AdapterParts, IcubJointAndSkinTables) {
  EXPECT_EQ(icub_part_joints("left_arm").size(), 16u);
  EXPECT_EQ(icub_part_joints("left_arm")[3], "l_elbow");
  EXPECT_EQ(icub_part_joints("torso").front(), "torso_pitch");
  EXPECT_EQ(icub_part_joints("head").size(), 6u);
  EXPECT_THROW(icub_part_joints("left_leg_x"), core::InputError);
  ASSERT_TRUE(find_skin_part("l_forearm"));
  EXPECT_EQ(find_skin_part("left_forearm")->skin_part, 2);
  EXPECT_EQ(find_skin_part(6)->port_name, "right_upper_arm");
  EXPECT_EQ(find_skin_part("chest")->port_name, "torso");
  EXPECT_FALSE(find_skin_part("left_foot"));
  EXPECT_FALSE(find_skin_part(0));
}

TEST(AdapterBottles, SkinEventsRoundTrip) {
  msgs::SkinContacts in;
  in.part = "left_forearm";
  msgs::SkinContact c;
  c.taxels = {3, 4, 5};
  c.cop_P = Vec3(0.01, -0.02, 0.03);
  c.geo_center_P = Vec3(0.011, -0.021, 0.031);
  c.normal_P = Vec3(0, 0, 1);
  c.force = 1.5;
  c.pressure = 42.0;
  in.contacts.push_back(c);
  Bottle b;
  int id = 7;
  append_skin_events(b, *find_skin_part("left_forearm"), in, id);
  EXPECT_EQ(id, 8);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(format_text(b.at(0).as_list().at(0).as_list()), "7 3 4 2");
  // Through the binary codec too, as it travels.
  const Bottle back = decode_bottle(encode_bottle(b));
  const auto d = decode_skin_events(back);
  EXPECT_EQ(d.skipped, 0);
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_EQ(d.parts[0].part, "left_forearm");
  ASSERT_EQ(d.parts[0].contacts.size(), 1u);
  const auto& o = d.parts[0].contacts[0];
  EXPECT_EQ(o.taxels, c.taxels);
  EXPECT_TRUE(o.cop_P.isApprox(c.cop_P));
  EXPECT_NEAR(o.force, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(o.pressure, 42.0);
}

TEST(AdapterBottles, TheOriginalTextExampleDecodes) {
  const Bottle b = parse_text(
      "((1848 4 2 6) (0.06 -0.029 0.009) (-0.464 0.002 -0.004) (0 0 0) (0.06 -0.029 0.009) "
      "(0.998 -0.005 0.008) (47) 9.30)");
  const auto d = decode_skin_events(b);
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_EQ(d.parts[0].part, "right_upper_arm");
  EXPECT_EQ(d.parts[0].contacts[0].taxels, std::vector<int>{47});
  EXPECT_NEAR(d.parts[0].contacts[0].pressure, 9.30, 1e-12);
}

TEST(AdapterBottles, MalformedEntriesAreSkippedNotThrown) {
  for (const char* text : {"1 2 3", "(1 2)", "((1 2 3 99) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (1) 3)",
                           "((1 3 4 2) (0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (1) 3)",
                           "((1 3 4 2) (0 0 0) (0 0 0) (0 0 0) (0 0 0) (0 0 1) (a) 3)"}) {
    const auto d = decode_skin_events(parse_text(text));
    EXPECT_TRUE(d.parts.empty()) << text;
    EXPECT_GT(d.skipped, 0) << text;
  }
  EXPECT_EQ(decode_stimuli(parse_text("(1 2 3) (1 2 3 4 5 6 7 8 9 10)")).skipped, 2);
  EXPECT_EQ(decode_aggreg(parse_text("(2 1 2 3)")).skipped, 1);
}

TEST(AdapterBottles, StimuliAndAggregRoundTrip) {
  const auto s = decode_stimuli(parse_text("(0.1 0.2 0.3 -0.1 0 0 0.05 \"ball\" 0.8) (0 0 0.5 0 0 0 -1 \"pt\")"));
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_TRUE(s.events[0].p_R.isApprox(Vec3(0.1, 0.2, 0.3)));
  EXPECT_EQ(s.events[0].source, "ball");
  EXPECT_DOUBLE_EQ(s.events[0].threat, 0.8);
  EXPECT_DOUBLE_EQ(s.events[1].radius, -1.0);
  EXPECT_EQ(decode_stimuli(encode_stimuli(s.events)).events.size(), 2u);

  AggregEvent a;
  a.part = *find_skin_part("right_forearm");
  a.p_F = Vec3(1, 2, 3);
  a.n_F = Vec3(0, 1, 0);
  a.p_R = Vec3(4, 5, 6);
  a.n_R = Vec3(1, 0, 0);
  a.activation = 0.7;
  const Bottle b = encode_aggreg({a});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.at(0).as_list().size(), 15u);
  EXPECT_EQ(b.at(0).as_list().at(0).as_int(), 5);
  EXPECT_EQ(b.at(0).as_list().at(14).as_string(), "r_forearm");
  const auto d = decode_aggreg(decode_bottle(encode_bottle(b)));
  ASSERT_EQ(d.events.size(), 1u);
  EXPECT_TRUE(d.events[0].p_R.isApprox(a.p_R));
  EXPECT_DOUBLE_EQ(d.events[0].activation, 0.7);
}

TEST(AdapterBottles, EveryLineOfTheSkinEventsRecordingDecodes) {
  PERISKIN_REQUIRE_SHARED();
  std::ifstream f(test::shared_dir() / "reference/pps-original/skin_events_dataSetPlayer_data.log");
  ASSERT_TRUE(f);
  std::string line;
  int lines = 0, contacts = 0, skipped = 0;
  while (std::getline(f, line)) {
    std::istringstream ss(line);
    long seq;
    double t;
    ss >> seq >> t;
    std::string rest;
    std::getline(ss, rest);
    const auto d = decode_skin_events(parse_text(rest));
    for (const auto& p : d.parts) contacts += static_cast<int>(p.contacts.size());
    skipped += d.skipped;
    ++lines;
  }
  EXPECT_GT(lines, 3000);
  EXPECT_GT(contacts, 100);
  EXPECT_EQ(skipped, 0);
}

TEST(AdapterCommands, JointCommands) {
  auto c = parse_joint_command(parse_text("[vel] 1 2.5 -3"), 16);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->mode, JointCommand::Mode::kVelocity);
  EXPECT_EQ(c->values, (std::vector<double>{1, 2.5, -3}));
  c = parse_joint_command(parse_text("pos 10"), 16);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->mode, JointCommand::Mode::kPosition);
  std::string why;
  EXPECT_FALSE(parse_joint_command(parse_text("[vel] 1 2 3 4"), 3, &why));
  EXPECT_NE(why.find("3 joints"), std::string::npos);
  EXPECT_FALSE(parse_joint_command(parse_text("[jmp] 1"), 3));
  EXPECT_FALSE(parse_joint_command(parse_text("[vel]"), 3));
  EXPECT_FALSE(parse_joint_command(parse_text("[vel] \"x\""), 3));
  EXPECT_FALSE(parse_joint_command(Bottle{}, 3));
  const auto e = encode_joint_command(*parse_joint_command(parse_text("[vel] 1 2"), 3));
  EXPECT_EQ(format_text(e), "[vel] 1.0 2.0");
}

TEST(AdapterCommands, BehaviourRpc) {
  auto r = handle_behaviour_command(parse_text("set behaviour reach"), "avoid");
  ASSERT_TRUE(r.set);
  EXPECT_EQ(*r.set, "reach");
  EXPECT_EQ(r.reply.at(0).as_vocab(), "ok");
  r = handle_behaviour_command(parse_text("set behavior catching"), "avoid");
  EXPECT_EQ(*r.set, "reach");
  r = handle_behaviour_command(parse_text("get behaviour"), "off");
  EXPECT_FALSE(r.set);
  EXPECT_EQ(r.reply.at(1).as_string(), "off");
  r = handle_behaviour_command(parse_text("set behaviour dance"), "avoid");
  EXPECT_FALSE(r.set);
  EXPECT_EQ(r.reply.at(0).as_vocab(), "fail");
  EXPECT_EQ(handle_behaviour_command(parse_text("42"), "avoid").reply.at(0).as_vocab(), "fail");
  r = handle_behaviour_command(parse_text("learning off"), "avoid");
  EXPECT_EQ(*r.learner_action, "learning_off");
  r = handle_behaviour_command(parse_text("reset l_forearm"), "avoid");
  EXPECT_EQ(*r.learner_action, "reset");
  EXPECT_EQ(r.learner_part, "l_forearm");
  EXPECT_EQ(*handle_behaviour_command(parse_text("clear"), "avoid").learner_action, "clear_buffers");
  EXPECT_FALSE(handle_behaviour_command(parse_text("learning maybe"), "avoid").learner_action);
}

TEST(AdapterNames, PortNamesAndPrefixes) {
  EXPECT_TRUE(valid_port_prefix("/icubSim"));
  EXPECT_TRUE(valid_port_name("/skinManager/skin_events:o"));
  EXPECT_FALSE(valid_port_prefix("icubSim"));
  EXPECT_FALSE(valid_port_prefix("/icubSim/"));
  EXPECT_FALSE(valid_port_prefix("/icub Sim"));
  EXPECT_FALSE(valid_port_prefix("/"));
  EXPECT_FALSE(valid_port_name("//a"));
}

}  // namespace
}  // namespace periskin::yarp
