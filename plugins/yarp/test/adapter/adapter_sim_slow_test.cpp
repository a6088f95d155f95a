// The simulator as an iCub, end to end on loopback with our own name server: a client made
// only of the wire library reads the encoder, skin, skin_events and aggregated PPS streams,
// commands joints through /icubSim/<part>/command:i and switches the controller's behaviour
// through /icubSim/rpc:i; 1000 malformed messages do not stop the run; bad params are
// refused with clear errors.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <atomic>
#include <cmath>
#include <random>
#include <thread>

#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/core/error.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/robot/sim_robot.h"
#include "plugins/yarp/adapter/event_bottles.h"
#include "plugins/yarp/test/adapter/adapter_support.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/rpc_client.h"

namespace periskin::yarp::test {
namespace {

std::string ns_params(const NameServer& ns) {
  return "name_server_port: " + std::to_string(ns.port());
}

PortOptions client_options(const NameServer& ns) {
  PortOptions o;
  o.name_server = NameServerAddress{"127.0.0.1", ns.port()};
  return o;
}

/// The newest message that arrives within timeout_ms while the simulation steps.
std::optional<Message> latest_while_stepping(runner::Simulation& sim, InputPort& in, int steps) {
  std::optional<Message> last;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    while (auto m = in.read()) last = std::move(m);
  }
  for (int k = 0; k < 50 && !last; ++k) last = in.read_wait(20);
  while (auto m = in.read()) last = std::move(m);
  return last;
}

TEST(YarpAdapterSim, PublishesEncodersSkinAndEventsAndTakesCommands) {
  auto ns = start_name_server();
  const auto world = write_world("sim", ns_params(*ns) +
                                            ", skin_parts: [left_forearm], pps_parts: [left_forearm]");
  auto sim = make_sim(world);
  auto behaviour = sim->bus().subscribe<msgs::ControllerBehaviour>("controller/controller/behaviour");
  auto learner = sim->bus().subscribe<msgs::PpsCommand>("pps/command");
  auto pressure = sim->bus().advertise<msgs::SkinPressure>("skin/left_forearm/pressure");
  auto contacts = sim->bus().advertise<msgs::SkinContacts>("skin/left_forearm/contacts");
  auto activations = sim->bus().advertise<msgs::TaxelActivations>("pps/left_forearm/activations");

  const PortOptions o = client_options(*ns);
  InputPort arm("/client/left_arm:i", o), torso("/client/torso:i", o), skin("/client/skin:i", o),
      events("/client/skin_events:i", o), aggreg("/client/aggreg:i", o);
  for (auto* p : {&arm, &torso, &skin, &events, &aggreg}) p->open();
  arm.connect_from("/icubSim/left_arm/state:o");
  torso.connect_from("/icubSim/torso/state:o");
  skin.connect_from("/icubSim/skin/left_forearm_comp");
  events.connect_from("/skinManager/skin_events:o");
  aggreg.connect_from("/icubSim/pps_events_aggreg:o");

  // Encoders: 16 left-arm joints in degrees, the home posture, hand joints 0.
  auto m = latest_while_stepping(*sim, arm, 20);
  ASSERT_TRUE(m);
  std::vector<double> q = m->bottle.to_doubles();
  ASSERT_EQ(q.size(), 16u);
  EXPECT_NEAR(q[0], -30.0, 2.0);
  EXPECT_NEAR(q[1], 30.0, 2.0);
  EXPECT_NEAR(q[3], 45.0, 2.0);
  for (int j = 7; j < 16; ++j) EXPECT_EQ(q[j], 0.0);
  ASSERT_TRUE(m->stamp);
  m = latest_while_stepping(*sim, torso, 1);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bottle.size(), 3u);

  // Skin: the bus's 384 values arrive as a Vector; skin events in the skinContactList layout.
  msgs::SkinPressure p;
  p.part = "left_forearm";
  for (int i = 0; i < 384; ++i) p.values.push_back(i % 256);
  pressure.publish(p);
  msgs::SkinContacts c;
  c.part = "left_forearm";
  msgs::SkinContact k;
  k.taxels = {10, 11, 12};
  k.cop_P = Vec3(0.01, 0.02, 0.03);
  k.pressure = 60;
  k.force = 2.0;
  c.contacts.push_back(k);
  contacts.publish(c);
  msgs::TaxelActivations a;
  a.part = "left_forearm";
  a.robot = "icub";
  a.frame = "l_forearm_dh_frame";
  a.taxel_ids = {3, 15};
  a.activation = {0.2, 0.6};
  a.p_F = {Vec3(0.1, 0, 0), Vec3(0.2, 0, 0)};
  a.n_F = {Vec3(0, 0, 1), Vec3(0, 0, 1)};
  activations.publish(a);
  m = latest_while_stepping(*sim, skin, 1);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bottle.to_doubles(), p.values);
  m = latest_while_stepping(*sim, events, 0);
  ASSERT_TRUE(m);
  const auto d = decode_skin_events(m->bottle);
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_EQ(d.parts[0].contacts.at(0).taxels, k.taxels);
  EXPECT_DOUBLE_EQ(d.parts[0].contacts.at(0).pressure, 60);
  m = latest_while_stepping(*sim, aggreg, 0);
  ASSERT_TRUE(m);
  const auto ag = decode_aggreg(m->bottle);
  ASSERT_EQ(ag.events.size(), 1u);
  EXPECT_EQ(ag.events[0].part.skin_part, 2);
  EXPECT_DOUBLE_EQ(ag.events[0].activation, 0.6);
  EXPECT_NEAR(ag.events[0].p_F.x(), 0.175, 1e-12);  // activation-weighted

  // A position command to the elbow through the streaming command port.
  OutputPort cmd("/client/left_arm/command:o", o);
  cmd.open();
  cmd.connect("/icubSim/left_arm/command:i");
  cmd.write(Bottle{Value::vocab32("pos"), Value::float64(-30), Value::float64(30), Value::float64(0),
                   Value::float64(80)});
  ASSERT_TRUE(cmd.flush(2000));
  m = latest_while_stepping(*sim, arm, 1500);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->bottle.to_doubles()[3], 80.0, 3.0);

  // The behaviour switch over RPC reaches the controller's bus topic during the run.
  const auto rpc_contact = NameClient("127.0.0.1", ns->port()).query("/icubSim/rpc:i");
  ASSERT_TRUE(rpc_contact);
  RpcClient rpc(*rpc_contact);
  auto reply = rpc.call(Bottle{Value::string("set"), Value::string("behaviour"), Value::string("reach")});
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->at(0).as_vocab(), "ok");
  sim->step();
  auto got = behaviour.take();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].msg->behaviour, "reach");
  reply = rpc.call(Bottle{Value::string("get"), Value::string("behaviour")});
  EXPECT_EQ(reply->at(1).as_string(), "reach");
  reply = rpc.call(Bottle{Value::string("set"), Value::string("behaviour"), Value::string("dance")});
  EXPECT_EQ(reply->at(0).as_vocab(), "fail");
  sim->step();
  EXPECT_TRUE(behaviour.take().empty());
  // Learner commands go to pps/command.
  reply = rpc.call(Bottle{Value::string("learning"), Value::string("off")});
  EXPECT_EQ(reply->at(0).as_vocab(), "ok");
  sim->step();
  auto lc = learner.take();
  ASSERT_EQ(lc.size(), 1u);
  EXPECT_EQ(lc[0].msg->action, "learning_off");
  const auto s = sim->summary()["plugins"]["yarp"];
  EXPECT_EQ(s["behaviour_switches"], 1);
  EXPECT_GE(s["commands"].get<int>(), 1);
}

Value random_value(std::mt19937& rng, int depth) {
  std::uniform_int_distribution<int> kind(0, depth > 2 ? 4 : 5);
  switch (kind(rng)) {
    case 0: return Value::int32(static_cast<int32_t>(rng()));
    case 1: return Value::float64(std::uniform_real_distribution<double>(-1e6, 1e6)(rng));
    case 2: return Value::string(std::string(rng() % 20, static_cast<char>('a' + rng() % 26)));
    case 3: return Value::vocab32(rng() % 2 ? "vel" : "pos");
    case 4: return Value::float64(rng() % 2 ? NAN : INFINITY);
    default: {
      Bottle b;
      for (unsigned i = 0, n = rng() % 5; i < n; ++i) b.add(random_value(rng, depth + 1));
      return Value::list(std::move(b));
    }
  }
}

void send_raw(int port, const std::string& bytes) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    (void)!::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  }
  ::close(fd);
}

TEST(YarpAdapterSim, ThousandMalformedMessagesDoNotStopTheRun) {
  auto ns = start_name_server();
  auto sim = make_sim(write_world("fuzz", ns_params(*ns) + ", joint_parts: [left_arm]"));
  const auto target = *NameClient("127.0.0.1", ns->port()).query("/icubSim/left_arm/command:i");
  std::atomic<bool> done{false};
  std::thread attacker([&] {
    std::mt19937 rng(8);
    std::unique_ptr<RpcClient> client;
    for (int i = 0; i < 1000; ++i) {
      if (i % 2 == 0) {  // random bytes, sometimes behind a valid-looking magic
        std::string bytes(1 + rng() % 200, '\0');
        for (auto& ch : bytes) ch = static_cast<char>(rng());
        if (i % 4 == 0) bytes = std::string("YARP", 4) + bytes;
        send_raw(target.port, bytes);
      } else {  // well-formed Bottles without the command layout (or with bad values)
        try {
          if (!client) client = std::make_unique<RpcClient>(target);
          Bottle b;
          for (unsigned n = 0, m = rng() % 20; n < m; ++n) b.add(random_value(rng, 0));
          client->call(b);
        } catch (const std::exception&) {
          client.reset();
        }
      }
    }
    done = true;
  });
  int steps = 0;
  while (!done) {
    sim->step();
    ++steps;
  }
  attacker.join();
  // Still streaming, still obeying a good command.
  const PortOptions o = client_options(*ns);
  InputPort arm("/client/arm:i", o);
  arm.open();
  arm.connect_from("/icubSim/left_arm/state:o");
  OutputPort cmd("/client/cmd:o", o);
  cmd.open();
  cmd.connect("/icubSim/left_arm/command:i");
  cmd.write(Bottle{Value::vocab32("pos"), Value::int32(-30), Value::int32(30), Value::int32(0), Value::int32(70)});
  ASSERT_TRUE(cmd.flush(2000));
  auto m = latest_while_stepping(*sim, arm, 1500);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->bottle.to_doubles()[3], 70.0, 3.0);
  EXPECT_GT(steps, 0);
  EXPECT_GT(sim->summary()["plugins"]["yarp"]["bad_commands"].get<int>(), 100);
}

void expect_input_error(const std::filesystem::path& world, const std::string& needle) {
  try {
    make_sim(world);
    ADD_FAILURE() << "no error; expected one mentioning '" << needle << "'";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(YarpAdapterSim, BadParamsAreClearErrors) {
  auto ns = start_name_server();
  const std::string base = ns_params(*ns);
  expect_input_error(write_world("bad1", base + ", joint_parts: [left_leg_x]"), "left_leg_x");
  expect_input_error(write_world("bad2", base + ", prefix: icubSim"), "prefix");
  expect_input_error(write_world("bad3", base + ", prefix: \"/icub Sim\""), "prefix");
  expect_input_error(write_world("bad4", base + ", skin_parts: [left_foot]"), "left_foot");
  expect_input_error(write_world("bad5", base + ", robot: nao"), "nao");
  // A port nobody listens on.
  int dead_port;
  {
    auto tmp = start_name_server();
    dead_port = tmp->port();
  }
  expect_input_error(write_world("bad6", "name_server_port: " + std::to_string(dead_port)), "name server");
  // Real-robot mode without a robot on the name server.
  expect_input_error(write_world("bad7", base + ", mode: real, joint_parts: [left_arm]"), "/icub/left_arm/state:o");
}

}  // namespace
}  // namespace periskin::yarp::test
