// Real-robot mode end to end on loopback: a test "robot" made only of the wire library
// publishes synthetic encoders, compensated skin, stimulus events and a replay of a real
// /skinManager/skin_events:o recording; the adapter injects the encoders into the sim's
// robot and publishes everything on the bus topics the plugins use, and the robot receives
// the joint velocity commands and the aggregated PPS events.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/bus/msgs/joint_states.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/robot/sim_robot.h"
#include "plugins/yarp/adapter/event_bottles.h"
#include "plugins/yarp/test/adapter/adapter_support.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/rpc_client.h"

namespace periskin::yarp::test {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(YarpAdapterReal, ATestRobotDrivesTheSimulationAndReceivesCommands) {
  PERISKIN_REQUIRE_SHARED();
  auto ns = start_name_server();
  PortOptions o;
  o.name_server = NameServerAddress{"127.0.0.1", ns->port()};
  // The "robot".
  // Every skin part of the recording.
  const std::vector<std::string> parts = {"left_hand", "left_forearm", "right_hand", "right_forearm",
                                          "right_upper_arm", "torso"};
  OutputPort arm_state("/icub/left_arm/state:o", o), torso_state("/icub/torso/state:o", o),
      skin_events("/skinManager/skin_events:o", o), stimuli("/robot/events:o", o);
  std::vector<std::unique_ptr<OutputPort>> skin;
  for (const auto& p : parts) {
    skin.push_back(std::make_unique<OutputPort>("/icub/skin/" + p + "_comp", o));
    skin.back()->open();
  }
  OutputPort& hand_skin = *skin[0];
  InputPort commands("/robot/left_arm/command:i", o), aggreg("/robot/pps_events_aggreg:i", o);
  for (PortCore* p : std::initializer_list<PortCore*>{&arm_state, &torso_state, &skin_events, &stimuli,
                                                      &commands, &aggreg}) {
    p->open();
  }

  const auto world = write_world(
      "real",
      "name_server_port: " + std::to_string(ns->port()) +
          ", joint_parts: [torso, left_arm],"
          " skin_parts: [left_hand, left_forearm, right_hand, right_forearm, right_upper_arm, torso],"
          " pps_parts: [left_forearm], events_port: /robot/events:o, stimulus_objects: [ball],"
          " startup_wait_s: 0",
      true,
      "  - name: ball\n    sphere: {radius: 0.05}\n    position: [0, 0, 3]\n    mass: 0.1\n"
      "    stimulus: true\n");
  auto sim = make_sim(world);
  auto joints = sim->bus().subscribe<msgs::JointStates>("robot/icub/joints");
  auto hand_pressure = sim->bus().subscribe<msgs::SkinPressure>("skin/left_hand/pressure");
  std::vector<bus::Subscription<msgs::SkinContacts>> contacts;
  for (const auto& p : parts) contacts.push_back(sim->bus().subscribe<msgs::SkinContacts>("skin/" + p + "/contacts"));
  auto sources = sim->bus().subscribe<msgs::StimulusSources>("stimulus/yarp/sources");
  auto activations = sim->bus().advertise<msgs::TaxelActivations>("pps/left_forearm/activations");
  // The robot side wires the adapter's outputs to itself.
  commands.connect_from("/periskin/left_arm/command:o");
  aggreg.connect_from("/periskin/pps_events_aggreg:o");
  ASSERT_TRUE(arm_state.wait_for_connections(1, 2000));
  ASSERT_TRUE(skin_events.wait_for_connections(1, 2000));

  robot::SimRobot& icub = sim->world().robot("icub");
  const int elbow = icub.kinematics().dof_index("l_elbow");
  const int torso_yaw = icub.kinematics().dof_index("torso_yaw");

  // Replay the recording (one message per line, each delivered before the next step) with
  // synthetic encoders: the elbow follows a sine, the torso yaw a ramp.
  std::ifstream log(periskin::test::shared_dir() / "reference/pps-original/skin_events_dataSetPlayer_data.log");
  ASSERT_TRUE(log);
  std::string line;
  std::map<std::string, int> sent, got;
  int k = 0;
  double max_elbow_error = 0, max_yaw_error = 0;
  while (std::getline(log, line)) {
    std::istringstream ss(line);
    long seq;
    double t;
    ss >> seq >> t;
    std::string rest;
    std::getline(ss, rest);
    const Bottle events = parse_text(rest);
    for (const auto& p : decode_skin_events(events).parts) {
      sent[p.part] += static_cast<int>(p.contacts.size());
    }
    const double elbow_deg = 50 + 20 * std::sin(0.01 * k), yaw_deg = -10 + 0.005 * k;
    std::vector<double> arm(16, 0.0), torso = {0, 0, yaw_deg};
    arm[0] = -30;
    arm[3] = elbow_deg;
    arm_state.write_vector(arm, Stamp{k, t});
    torso_state.write_vector(torso, Stamp{k, t});
    skin_events.write(events, Stamp{k, t});
    ASSERT_TRUE(arm_state.flush(2000));
    ASSERT_TRUE(torso_state.flush(2000));
    ASSERT_TRUE(skin_events.flush(2000));
    sim->step();
    max_elbow_error = std::max(max_elbow_error, std::abs(icub.joint_positions()[elbow] - elbow_deg * kDeg));
    max_yaw_error = std::max(max_yaw_error, std::abs(icub.joint_positions()[torso_yaw] - yaw_deg * kDeg));
    for (auto& sub : contacts) {
      for (const auto& e : sub.take()) got[e.msg->part] += static_cast<int>(e.msg->contacts.size());
    }
    ++k;
  }
  EXPECT_GT(k, 3000);
  EXPECT_LT(max_elbow_error, 1e-9);
  EXPECT_LT(max_yaw_error, 1e-9);
  EXPECT_EQ(sent.size(), parts.size());
  EXPECT_EQ(sent["left_forearm"], 1045);
  EXPECT_EQ(got, sent);  // every contact of the recording, on its part's topic
  const auto js = joints.take();
  ASSERT_FALSE(js.empty());
  EXPECT_NEAR(js.back().msg->q[elbow], icub.joint_positions()[elbow], 1e-12);

  // Compensated skin and stimuli reach the bus.
  std::vector<double> taxels(192, 0.0);
  taxels[5] = 200;
  hand_skin.write_vector(taxels);
  stimuli.write(parse_text("(0.1 0.2 0.3 0.0 0.0 -0.2 0.05 \"ball\" 1.0)"));
  ASSERT_TRUE(hand_skin.flush(2000));
  ASSERT_TRUE(stimuli.flush(2000));
  sim->step();
  auto p = hand_pressure.take_latest();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->values, taxels);
  auto src = sources.take_latest();
  ASSERT_TRUE(src);
  ASSERT_EQ(src->sources.size(), 1u);
  EXPECT_EQ(src->sources[0].name, "ball");
  EXPECT_TRUE(src->sources[0].p_W.isApprox(icub.root_pose() * Vec3(0.1, 0.2, 0.3)));
  EXPECT_DOUBLE_EQ(src->sources[0].radius_m, 0.05);
  // The world's stimulus object went there, so that the skin plugin senses it.
  EXPECT_TRUE(sim->world().pose(*sim->world().find("ball")).translation().isApprox(src->sources[0].p_W, 1e-9));

  // The controller's output goes back to the robot: a velocity target (here set as a
  // controller would, in PreStep after the adapter's injection) and the aggregated events.
  while (commands.read()) {
  }
  icub.set_velocity_target(elbow, 0.1);
  msgs::TaxelActivations a;
  a.part = "left_forearm";
  a.robot = "icub";
  a.frame = "l_forearm_dh_frame";
  a.taxel_ids = {3};
  a.activation = {0.9};
  a.p_F = {Vec3(0.05, 0, 0)};
  a.n_F = {Vec3(0, 0, 1)};
  activations.publish(a);
  // Encoders keep arriving; the command survives the injection.
  std::vector<double> arm(16, 0.0);
  arm[3] = 40;
  arm_state.write_vector(arm);
  ASSERT_TRUE(arm_state.flush(2000));
  sim->step();
  std::optional<Message> cmd;
  for (int i = 0; i < 50; ++i) {
    auto m = commands.read_wait(20);
    if (!m) continue;
    cmd = std::move(m);
    if (std::abs(cmd->bottle.at(4).as_double() - 0.1 / kDeg) < 1e-9) break;
  }
  ASSERT_TRUE(cmd);
  ASSERT_EQ(cmd->bottle.size(), 17u);
  EXPECT_EQ(cmd->bottle.at(0).as_vocab(), "vel");
  EXPECT_NEAR(cmd->bottle.at(4).as_double(), 0.1 / kDeg, 1e-9);  // l_elbow, deg/s
  auto ag = aggreg.read_wait(1000);
  ASSERT_TRUE(ag);
  const auto d = decode_aggreg(ag->bottle);
  ASSERT_EQ(d.events.size(), 1u);
  EXPECT_DOUBLE_EQ(d.events[0].activation, 0.9);
  EXPECT_EQ(d.events[0].part.short_name, "l_forearm");
  const Pose X_RF = icub.root_pose().inverse() * icub.frame_pose("l_forearm_dh_frame");
  EXPECT_TRUE(d.events[0].p_R.isApprox(X_RF * Vec3(0.05, 0, 0), 1e-9));
  EXPECT_EQ(sim->summary()["plugins"]["yarp"]["mode"], "real");
}

}  // namespace
}  // namespace periskin::yarp::test
