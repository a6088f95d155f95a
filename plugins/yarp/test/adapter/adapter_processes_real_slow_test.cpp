// Real-robot mode end to end with separate processes and the actual plugins: this test
// process plays the iCub (ports of the wire library only) and `periskin run` runs the lab's
// world file worlds/real_icub.yaml (yarp adapter, skin for proximity, PPS learner,
// controller), with only the duration, the paths and the name server's port changed.
//
// The "robot" serves /icub/<part>/state:o (the home posture, the head nodding),
// /icub/skin/<part>_comp and /skinManager/skin_events:o replaying the recording
// ../shared/reference/pps-original/skin_events_dataSetPlayer_data.log (2.5x faster), and
// /visuoTactileWrapper/events:o with a ball in the original `(x y z vx vy vz radius "src"
// threat)` format that approaches each touched spot of the left forearm during the second
// before its touch (on the model's skin layout: the same taxel ids). After the replay it
// switches learning off over RPC and brings the ball toward the most touched spot three
// times without touching. It reads the adapter's /periskin/left_arm/command:o and
// /periskin/pps_events_aggreg:o. Checked: zero velocity commands before any stimulus;
// learning events in summary.json; non-zero commands and aggregated events when the
// learned threat comes close.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"
#include "engine/skin/skin_layout.h"
#include "plugins/yarp/adapter/event_bottles.h"
#include "plugins/yarp/test/adapter/process_support.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/rpc_client.h"

namespace periskin::yarp::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kSpeedup = 2.5;        // log time / wall time
constexpr double kLinePeriod = 0.02;    // the recording's period (s of log time)
constexpr double kApproachS = 1.0;      // wall s of approach before a touch
constexpr double kBallSpeed = 0.3;      // m/s (wall clock) along the normal
constexpr double kBallRadius = 0.05;    // as worlds/real_icub.yaml's ball
constexpr double kHoldS = 0.2;          // at the touched spot after the touch

/// worlds/real_icub.yaml with the test's name server, duration and absolute paths.
std::filesystem::path lab_world(const std::filesystem::path& dir, int ns_port, double duration) {
  const auto src = periskin::test::source_dir();
  YAML::Node w = YAML::LoadFile((src / "worlds/real_icub.yaml").string());
  w["duration"] = duration;
  w["robots"][0]["urdf"] = (src / "robots/icub/icub.urdf").string();
  for (auto p : w["plugins"]) {
    const std::string type = p["type"].as<std::string>();
    if (type == "yarp") p["params"]["name_server_port"] = ns_port;
    if (type == "skin" || type == "pps") {
      for (auto part : p["params"]["parts"]) {
        const auto layout = part.second["layout"].as<std::string>();
        part.second["layout"] = (src / "worlds" / layout).lexically_normal().string();
      }
    }
  }
  const auto file = dir / "real_icub.yaml";
  std::ofstream(file) << w;
  return file;
}

struct Touch {
  double wall_s = 0;  ///< when the recording touches (wall time from the replay's start)
  Vec3 p_R, n_R;      ///< the touched taxels' centre and normal, root frame
  int representative = -1;
};

struct Received {
  double wall_s;
  std::vector<double> values;
};

TEST(YarpProcessesReal, ARobotProcessDrivesTheLabWorldAndReceivesTheControllersCommands) {
  PERISKIN_REQUIRE_SHARED();
  if (!std::filesystem::exists(periskin_exe())) GTEST_SKIP() << periskin_exe() << " not built";
  const auto src = periskin::test::source_dir();
  const auto dir = fresh_dir("processes_real");
  auto ns = start_name_server_process(dir);
  ASSERT_GT(ns.port, 0) << ns.process->output();

  // The recording, and where its left-forearm touches are on the model: the taxels' layout
  // positions, brought into the root frame at the home posture the robot reports.
  std::vector<std::string> lines;
  {
    std::ifstream log(periskin::test::shared_dir() / "reference/pps-original/skin_events_dataSetPlayer_data.log");
    ASSERT_TRUE(log);
    std::string line;
    while (std::getline(log, line)) lines.push_back(line);
  }
  ASSERT_GT(lines.size(), 3000u);
  const skin::SkinLayout forearm = skin::load_skin_layout(src / "robots/icub/skin/left_forearm.txt");
  const robot::RobotModel model = robot::load_robot_model(src / "robots/icub/icub.urdf");
  const robot::Kinematics kin(model);
  Eigen::VectorXd q = kin.zero_configuration();
  const std::vector<double> arm_deg = {-30, 30, 0, 45, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  q[kin.dof_index("l_shoulder_pitch")] = q[kin.dof_index("r_shoulder_pitch")] = -30 * M_PI / 180;
  q[kin.dof_index("l_shoulder_roll")] = q[kin.dof_index("r_shoulder_roll")] = 30 * M_PI / 180;
  q[kin.dof_index("l_elbow")] = q[kin.dof_index("r_elbow")] = 45 * M_PI / 180;
  const Pose X_RF = kin.frame_pose(q, "l_forearm_dh_frame");
  std::vector<Bottle> events(lines.size());
  std::vector<Touch> touches;
  std::map<int, int> touches_of;  // representative -> touches
  bool in_contact = false;
  for (size_t k = 0; k < lines.size(); ++k) {
    std::istringstream ss(lines[k]);
    long seq;
    double t;
    ss >> seq >> t;
    std::string rest;
    std::getline(ss, rest);
    events[k] = parse_text(rest);
    Vec3 p = Vec3::Zero(), n = Vec3::Zero();
    int count = 0, repr = -1;
    for (const auto& part : decode_skin_events(events[k]).parts) {
      if (part.part != "left_forearm") continue;
      for (const auto& c : part.contacts) {
        if (!(c.pressure > 7) || c.taxels.size() < 3) continue;  // the learner's default criteria
        for (int id : c.taxels) {
          const int i = forearm.index_of(id);
          if (i < 0) continue;
          const auto& tx = forearm.taxels()[static_cast<size_t>(i)];
          p += tx.p_PT, n += tx.n_P, ++count, repr = tx.representative;
        }
      }
    }
    if (count > 0 && !in_contact) {
      Touch touch;
      touch.wall_s = static_cast<double>(k) * kLinePeriod / kSpeedup;
      touch.p_R = X_RF * (p / count);
      touch.n_R = X_RF.linear() * n.normalized();
      touch.representative = repr;
      touches.push_back(touch);
      ++touches_of[repr];
    }
    in_contact = count > 0;
  }
  ASSERT_GE(touches.size(), 8u);
  // The spot touched most often is the threat of the last phase.
  Touch threat = touches.front();
  int most = 0;
  for (const auto& t : touches) {
    if (touches_of[t.representative] > most) most = touches_of[t.representative], threat = t;
  }

  // The robot's ports.
  PortOptions o;
  o.name_server = NameServerAddress{"127.0.0.1", ns.port};
  const std::vector<std::pair<std::string, size_t>> joint_parts = {
      {"torso", 3}, {"left_arm", 16}, {"right_arm", 16}, {"head", 6}};
  std::vector<std::unique_ptr<OutputPort>> state;
  for (const auto& [part, n] : joint_parts) state.push_back(std::make_unique<OutputPort>("/icub/" + part + "/state:o", o));
  const std::vector<std::string> skin_parts = {"left_forearm", "left_hand", "right_forearm", "right_hand"};
  std::vector<std::unique_ptr<OutputPort>> comp;
  std::vector<int> channels;
  for (const auto& part : skin_parts) {
    comp.push_back(std::make_unique<OutputPort>("/icub/skin/" + part + "_comp", o));
    channels.push_back(skin::load_skin_layout(src / ("robots/icub/skin/" + part + ".txt")).channels());
  }
  OutputPort skin_events("/skinManager/skin_events:o", o), stimuli("/visuoTactileWrapper/events:o", o);
  InputPort commands("/robot/left_arm/command:i", o), aggreg("/robot/avoidance/data:i", o);
  std::mutex mutex;
  // Wall time 0 of the replay: set once (read by the ports' threads) before anything is
  // connected; the replay starts 1 s after the run's ports are up.
  Clock::time_point start;
  auto since_start = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::vector<Received> got_commands;
  std::vector<std::pair<double, DecodedAggreg>> got_aggreg;
  commands.set_callback([&](const Message& m) {
    std::lock_guard<std::mutex> lock(mutex);
    Received r{since_start(), {}};
    for (size_t i = 1; i < m.bottle.size(); ++i) r.values.push_back(m.bottle.at(i).as_double());
    if (m.bottle.size() > 0 && m.bottle.at(0).is_vocab() && m.bottle.at(0).as_vocab() == "vel") got_commands.push_back(r);
  });
  aggreg.set_callback([&](const Message& m) {
    std::lock_guard<std::mutex> lock(mutex);
    got_aggreg.emplace_back(since_start(), decode_aggreg(m.bottle));
  });
  for (auto& p : state) p->open();
  for (auto& p : comp) p->open();
  skin_events.open();
  stimuli.open();
  commands.open();
  aggreg.open();

  // The lab's world, run as its own process.
  const double duration = lines.size() * kLinePeriod / kSpeedup + 12.0;
  const auto world = lab_world(dir, ns.port, duration);
  ChildProcess run(periskin_exe(), {"run", world.string(), "--out", (dir / "out").string(), "--no-progress"},
                   dir / "run.log");
  // One frame of the robot at wall time w (s since the replay started): encoders, the ball,
  // and (when given) a line of the recording with the compensated skin it implies.
  int64_t frame = 0;
  auto write_encoders = [&](double w, const Stamp& stamp) {
    for (size_t j = 0; j < joint_parts.size(); ++j) {
      std::vector<double> deg(joint_parts[j].second, 0.0);
      if (joint_parts[j].first == "left_arm" || joint_parts[j].first == "right_arm") deg = arm_deg;
      if (joint_parts[j].first == "head") deg[0] = 5 * std::sin(w);
      state[j]->write_vector(deg, stamp);
    }
  };
  auto write_frame = [&](double w, const Bottle* line_events, const Vec3& ball, const Vec3& ball_v) {
    const Stamp stamp{static_cast<std::int32_t>(frame++), w};
    write_encoders(w, stamp);
    if (line_events) {
      skin_events.write(*line_events, stamp);
      const auto decoded = decode_skin_events(*line_events);
      for (size_t s = 0; s < skin_parts.size(); ++s) {
        std::vector<double> values(static_cast<size_t>(channels[s]), 0.0);
        for (const auto& part : decoded.parts) {
          if (part.part != skin_parts[s]) continue;
          for (const auto& c : part.contacts) {
            for (int id : c.taxels) {
              if (id >= 0 && id < channels[s]) values[static_cast<size_t>(id)] = std::min(255.0, c.pressure);
            }
          }
        }
        comp[s]->write_vector(values, stamp);
      }
    }
    StimulusEvent e;
    e.p_R = ball;
    e.v_R = ball_v;
    e.radius = kBallRadius;
    e.source = "ball";
    e.threat = ball_v.norm() > 0 ? 1.0 : 0.0;
    stimuli.write(encode_stimuli({e}), stamp);
  };
  const Vec3 far_away(-1.5, 0, 1.5);  // out of every receptive field

  // The robot streams its encoders from before the run starts (the adapter waits for them
  // at reset: the controller's home posture is the robot's).
  NameClient names("127.0.0.1", ns.port, 2000);
  bool up = false;
  for (int i = 0; i < 3000 && !up; ++i) {
    up = names.query("/periskin/events:i").has_value();  // the adapter's last port
    if (!up) {
      write_encoders(0.0, Stamp{static_cast<std::int32_t>(frame++), 0.0});
      ASSERT_FALSE(run.wait(20ms)) << "periskin run ended early:\n" << run.output();
    }
  }
  ASSERT_TRUE(up) << run.output();
  start = Clock::now() + 1s;
  commands.connect_from("/periskin/left_arm/command:o");
  aggreg.connect_from("/periskin/pps_events_aggreg:o");
  while (Clock::now() < start) {
    write_encoders(0.0, Stamp{static_cast<std::int32_t>(frame++), 0.0});
    std::this_thread::sleep_for(10ms);
  }


  // Phase 1: the replay; the ball approaches each touched spot along its normal.
  size_t next_touch = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    const double w = static_cast<double>(k) * kLinePeriod / kSpeedup;
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(w)));
    while (next_touch < touches.size() && touches[next_touch].wall_s < w - kHoldS) ++next_touch;
    Vec3 ball = far_away, v = Vec3::Zero();
    if (next_touch < touches.size()) {
      const Touch& t = touches[next_touch];
      const double ahead = t.wall_s - w;  // > 0: approaching; <= 0: holding at the spot
      if (ahead <= kApproachS) {
        const double d = std::max(0.0, ahead) * kBallSpeed;
        ball = t.p_R + t.n_R * (kBallRadius + d);
        if (ahead > 0) v = -kBallSpeed * t.n_R;
      }
    }
    write_frame(w, &events[k], ball, v);
  }
  const double replay_end = since_start();

  // Phase 2: exploitation. Learning off over RPC, then three approaches to the threat's spot
  // that stop 3 cm short of it.
  {
    const auto rpc_contact = names.query("/periskin/rpc:i");
    ASSERT_TRUE(rpc_contact);
    RpcClient rpc(*rpc_contact);
    const auto reply = rpc.call(parse_text("learning off"));
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->at(0).as_vocab(), "ok") << format_text(*reply);
  }
  std::vector<std::pair<double, double>> threat_windows;
  double w = replay_end;
  for (int a = 0; a < 3; ++a) {
    const double d0 = 0.3, d1 = 0.03;
    const double t0 = w;
    for (double d = d0; d > d1; d -= kBallSpeed * 0.01, w += 0.01) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(w)));
      write_frame(w, nullptr, threat.p_R + threat.n_R * (kBallRadius + d), -kBallSpeed * threat.n_R);
    }
    threat_windows.emplace_back(t0, w);
    for (double end = w + 1.5; w < end; w += 0.01) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(w)));
      write_frame(w, nullptr, far_away, Vec3::Zero());
    }
  }
  ASSERT_EQ(run.wait(std::chrono::seconds(static_cast<int>(duration) + 60)).value_or(-1), 0) << run.output();

  // The robot received velocity commands all along: zero before any stimulus came near,
  // non-zero while the learned threat approached.
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_FALSE(got_commands.empty());
  const double first_approach = touches.front().wall_s - kApproachS;
  int quiet = 0, active = 0;
  double max_quiet = 0, max_active = 0;
  for (const auto& c : got_commands) {
    EXPECT_EQ(c.values.size(), 16u);
    double m = 0;
    for (double v : c.values) m = std::max(m, std::abs(v));
    if (c.wall_s < first_approach - 1.0) ++quiet, max_quiet = std::max(max_quiet, m);
    for (const auto& [a, b] : threat_windows) {
      if (c.wall_s >= a && c.wall_s <= b + 0.5) ++active, max_active = std::max(max_active, m);
    }
  }
  RecordProperty("commands", static_cast<int>(got_commands.size()));
  RecordProperty("max_command_deg_s", std::to_string(max_active));
  EXPECT_GT(quiet, 100) << "commands before the first stimulus";
  EXPECT_EQ(max_quiet, 0.0) << "the arm was commanded before any stimulus";
  EXPECT_GT(active, 20);
  EXPECT_GT(max_active, 1.0) << "no velocity command while the learned threat approached (deg/s)";
  EXPECT_LE(max_active, 30.0 + 1e-9) << "above the world's max_command_deg_s (default 30 deg/s)";
  // Aggregated PPS events for the original avoidance module, on the left forearm near the threat.
  int near_threat = 0;
  double max_activation = 0;
  for (const auto& [t, d] : got_aggreg) {
    for (const auto& e : d.events) {
      if (e.part.port_name != "left_forearm") continue;
      max_activation = std::max(max_activation, e.activation);
      if (t >= replay_end && (e.p_R - threat.p_R).norm() < 0.05) ++near_threat;
    }
  }
  EXPECT_GT(near_threat, 5);
  EXPECT_GT(max_activation, 0.4);

  // The learner learned from the robot's touches; the controller handled the threats.
  std::ifstream summary_file(dir / "out/summary.json");
  ASSERT_TRUE(summary_file);
  const auto summary = nlohmann::json::parse(summary_file);
  const auto& plugins = summary["plugins"];
  const auto& lf = plugins["pps"]["parts"]["left_forearm"];
  EXPECT_GE(lf.value("learning_events", 0), static_cast<int>(touches.size()) / 2) << lf.dump();
  EXPECT_GT(lf.value("positive_samples", 0), 0) << lf.dump();
  EXPECT_GT(lf.value("max_activation", 0.0), 0.4) << lf.dump();
  EXPECT_GT(plugins["controller"].value("approaches_handled", 0), 0) << plugins["controller"].dump();
  EXPECT_EQ(plugins["yarp"].value("mode", ""), "real");
  // Every line reached the adapter (a writer drops a message only when the reader is busy).
  EXPECT_GE(plugins["yarp"].value("skin_event_messages", 0), static_cast<int>(lines.size()) * 95 / 100)
      << plugins["yarp"].dump();
  EXPECT_EQ(plugins["yarp"].value("bad_events", -1), 0);
  RecordProperty("learning_events", lf.value("learning_events", 0));
}

}  // namespace
}  // namespace periskin::yarp::test
