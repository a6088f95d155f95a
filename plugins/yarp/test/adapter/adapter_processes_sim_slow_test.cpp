// The simulator as an iCub, end to end with separate processes on loopback: our name server
// (`periskin yarp-nameserver`), a `periskin run` of an iCub world (skin on the left forearm,
// a looming object pressing it, the controller, the yarp adapter), `periskin yarp-read`
// processes reading /icubSim/skin/left_forearm_comp, /icubSim/left_arm/state:o and
// /icubSim/torso/state:o, and a `periskin yarp-rpc` process switching the controller from
// avoidance to reaching during the run. The values read are checked against the run's own
// recording (ground_truth joints, skin pressure), the pressed taxels against the skin layout,
// the switch against the controller's state CSV and summary.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "engine/skin/skin_layout.h"
#include "plugins/yarp/test/adapter/process_support.h"
#include "plugins/yarp/wire/name_client.h"

namespace periskin::yarp::test {
namespace {

using namespace std::chrono_literals;

constexpr double kDeg = 180.0 / M_PI;

// The looming target: taxel 231 of robots/icub's left forearm skin (l_forearm_dh_frame).
const Vec3 kTarget(-0.032328, -0.064375, -0.010997);

std::filesystem::path write_sim_world(const std::filesystem::path& dir, int ns_port) {
  const auto src = periskin::test::source_dir();
  const auto file = dir / "world.yaml";
  std::ofstream f(file);
  f << "name: yarp_processes_sim\nseed: 3\nduration: 7.0\n"
    << "physics: {time_step: 0.001, substeps: 1}\n"
    << "objects:\n  - {name: marker, sphere: {radius: 0.01}, motion: static, position: [1, 1, 0]}\n"
    << "robots:\n  - name: icub\n    urdf: " << (src / "robots/icub/icub.urdf").string() << "\n"
    << "    control: motor\n"
    << "    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 0.7854,"
       " r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854, torso_yaw: 0.1}\n"
    << "plugins:\n"
    // One sphere pressing the forearm from 3.5 s (after the readers are connected) for 1.5 s.
    << "  - type: looming\n    name: loom\n    params: {frame: l_forearm_dh_frame, target: [-0.032328, -0.064375, -0.010997],"
       " normal: [-0.873728, 0, -0.486415], count: 1, start_delay_s: 3.0, hold_s: 1.5, speed: [0.4, 0.4],"
       " start_distance: [0.2, 0.2], cone_half_angle_deg: 0, landing_radius: 0.0, size: [0.02, 0.02],"
       " stop_distance: -0.004, motion: approach_retreat}\n"
    << "  - type: skin\n    rate_hz: 50\n    params:\n      parts:\n"
    << "        l_forearm: {layout: " << (src / "robots/icub/skin/left_forearm.txt").string()
    << ", frame: icub/l_forearm_dh_frame}\n"
    << "  - type: controller\n    name: ctl\n    rate_hz: 100\n    params: {parts: [l_forearm], behaviour: avoid}\n"
    << "  - type: yarp\n    params: {name_server_port: " << ns_port
    << ", joint_parts: [torso, left_arm], skin_parts: [l_forearm], controller: ctl}\n"
    << "  - type: ground_truth\n    params: {contacts: false, bodies: [marker]}\n"
    << "  - type: recorder\n    params: {topics: [robot/icub/joints, skin/l_forearm/pressure]}\n";
  return file;
}

/// The recorded message of `topic` nearest to time t (within tol), or nullptr.
const nlohmann::json* recorded_at(const std::vector<nlohmann::json>& rec, const std::string& topic, double t,
                                  double tol) {
  const nlohmann::json* best = nullptr;
  double best_dt = tol;
  for (const auto& r : rec) {
    if (r.value("topic", "") != topic) continue;
    const double dt = std::abs(r["t"].get<double>() - t);
    if (dt <= best_dt) best_dt = dt, best = &r;
  }
  return best;
}

std::vector<double> numbers(const nlohmann::json& bottle) {
  std::vector<double> v;
  for (const auto& x : bottle) v.push_back(x.get<double>());
  return v;
}

TEST(YarpProcessesSim, ReadersAndRpcAsSeparateProcessesSeeTheSimulatedIcub) {
  if (!std::filesystem::exists(periskin_exe())) GTEST_SKIP() << periskin_exe() << " not built";
  const auto dir = fresh_dir("processes_sim");
  auto ns = start_name_server_process(dir);
  ASSERT_GT(ns.port, 0) << ns.process->output();
  const auto world = write_sim_world(dir, ns.port);
  ChildProcess run(periskin_exe(), {"run", world.string(), "--out", (dir / "out").string(), "--realtime", "--no-progress"},
                   dir / "run.log");
  // The readers start once the adapter's ports are registered.
  NameClient names("127.0.0.1", ns.port, 2000);
  bool up = false;
  for (int i = 0; i < 3000 && !up; ++i) {
    up = names.query("/skinManager/skin_events:o").has_value();  // the adapter's last port
    if (!up) {
      ASSERT_FALSE(run.wait(20ms)) << "periskin run ended early:\n" << run.output();
    }
  }
  ASSERT_TRUE(up) << run.output();
  const std::vector<std::string> common = {"--nameserver", ns.address(), "--json"};
  auto reader = [&](const std::string& port, const std::string& file, std::vector<std::string> extra) {
    std::vector<std::string> args = {"yarp-read"};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back(port);
    return std::make_unique<ChildProcess>(periskin_exe(), args, dir / file);
  };
  auto skin = reader("/icubSim/skin/left_forearm_comp", "skin.jsonl", {"--timeout", "100"});
  auto arm = reader("/icubSim/left_arm/state:o", "arm.jsonl", {"--count", "20", "--timeout", "60"});
  auto torso = reader("/icubSim/torso/state:o", "torso.jsonl", {"--count", "20", "--timeout", "60"});
  ASSERT_EQ(arm->wait(60s).value_or(-1), 0) << arm->output();
  ASSERT_EQ(torso->wait(60s).value_or(-1), 0) << torso->output();

  // Switch avoidance to reaching over RPC while the run goes on.
  ChildProcess rpc(periskin_exe(), {"yarp-rpc", "--nameserver", ns.address(), "/icubSim/rpc:i", "set", "behaviour", "reach"},
                   dir / "rpc.log");
  ASSERT_EQ(rpc.wait(30s).value_or(-1), 0) << rpc.output();
  EXPECT_NE(rpc.output().find("[ok]"), std::string::npos) << rpc.output();
  ChildProcess get(periskin_exe(), {"yarp-rpc", "--nameserver", ns.address(), "/icubSim/rpc:i", "get", "behaviour"},
                   dir / "get.log");
  ASSERT_EQ(get.wait(30s).value_or(-1), 0) << get.output();
  EXPECT_NE(get.output().find("reach"), std::string::npos) << get.output();
  ASSERT_FALSE(run.wait(0ms)) << "the run ended before the switch; it must happen during the run";

  ASSERT_EQ(run.wait(120s).value_or(-1), 0) << run.output();
  // The skin reader stops when the run's port goes away.
  ASSERT_EQ(skin->wait(20s).value_or(-1), 0) << skin->output();

  const auto rec = read_json_lines(dir / "out/topics.jsonl");
  ASSERT_FALSE(rec.empty());

  // Encoders: degrees, iCub order, equal to the run's joint positions at the same time.
  const std::vector<std::string> arm_joints = {"l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow",
                                               "l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw"};
  const std::vector<std::string> torso_joints = {"torso_pitch", "torso_roll", "torso_yaw"};
  auto check_encoders = [&](const std::filesystem::path& file, const std::vector<std::string>& joints, size_t size) {
    const auto msgs = read_json_lines(file);
    ASSERT_EQ(msgs.size(), 20u) << file;
    for (const auto& m : msgs) {
      ASSERT_TRUE(m["stamp"].is_object()) << m.dump();
      const auto q = numbers(m["bottle"]);
      ASSERT_EQ(q.size(), size) << m.dump();
      const double t = m["stamp"]["time"].get<double>();
      const auto* r = recorded_at(rec, "robot/icub/joints", t, 1e-4);
      ASSERT_NE(r, nullptr) << "no recorded joints at t = " << t;
      const auto& names_rec = (*r)["msg"]["names"];
      const auto& q_rec = (*r)["msg"]["q"];
      for (size_t i = 0; i < joints.size(); ++i) {
        size_t k = 0;
        while (k < names_rec.size() && names_rec[k] != joints[i]) ++k;
        ASSERT_LT(k, names_rec.size()) << joints[i];
        EXPECT_NEAR(q[i], q_rec[k].get<double>() * kDeg, 1e-9) << joints[i] << " at t = " << t;
      }
    }
    return;
  };
  check_encoders(dir / "arm.jsonl", arm_joints, 16);
  check_encoders(dir / "torso.jsonl", torso_joints, 3);
  const auto arm_msgs = read_json_lines(dir / "arm.jsonl");
  ASSERT_FALSE(arm_msgs.empty());
  EXPECT_NEAR(arm_msgs[0]["bottle"][0].get<double>(), -30.0, 1.0);  // the home posture, degrees
  EXPECT_NEAR(arm_msgs[0]["bottle"][3].get<double>(), 45.0, 1.0);
  EXPECT_NEAR(read_json_lines(dir / "torso.jsonl")[0]["bottle"][2].get<double>(), 0.1 * kDeg, 0.5);

  // Skin: zero before the touch; the pressed taxels at the looming target; every message equal
  // to the skin plugin's pressure of the same time.
  const auto skin_msgs = read_json_lines(dir / "skin.jsonl");
  ASSERT_GT(skin_msgs.size(), 50u);
  const skin::SkinLayout layout = skin::load_skin_layout(periskin::test::source_dir() / "robots/icub/skin/left_forearm.txt");
  double peak = 0;
  std::vector<double> peak_values;
  int zero_before = 0, compared = 0;
  for (const auto& m : skin_msgs) {
    const auto v = numbers(m["bottle"]);
    ASSERT_EQ(static_cast<int>(v.size()), layout.channels());
    const double t = m["stamp"]["time"].get<double>();
    double sum = 0;
    for (double x : v) sum += x;
    if (t < 3.0) {
      EXPECT_EQ(sum, 0.0) << "pressure before the object arrives, t = " << t;
      ++zero_before;
    }
    if (const auto* r = recorded_at(rec, "skin/l_forearm/pressure", t, 1e-4)) {
      EXPECT_EQ(v, numbers((*r)["msg"]["values"])) << "t = " << t;
      ++compared;
    }
    if (sum > peak) peak = sum, peak_values = v;
  }
  EXPECT_GT(zero_before, 10);
  EXPECT_GT(compared, static_cast<int>(skin_msgs.size()) * 9 / 10);
  ASSERT_GT(peak, 0.0) << "no pressure read on /icubSim/skin/left_forearm_comp";
  int pressed = 0;
  for (int id = 0; id < layout.channels(); ++id) {
    if (peak_values[static_cast<size_t>(id)] <= 0) continue;
    ++pressed;
    const int k = layout.index_of(id);
    ASSERT_GE(k, 0) << "pressure on channel " << id << ", which has no taxel";
    const auto& taxel = layout.taxels()[static_cast<size_t>(k)];
    EXPECT_FALSE(taxel.thermal) << id;
    EXPECT_LT((taxel.p_PT - kTarget).norm(), 0.03) << "channel " << id << " pressed, far from the object";
  }
  EXPECT_GE(pressed, 1);
  RecordProperty("pressed_taxels", pressed);

  // The switch happened during the run, once, from avoid to reach.
  std::ifstream summary_file(dir / "out/summary.json");
  const auto summary = nlohmann::json::parse(summary_file);
  const auto& plugins = summary["plugins"];
  EXPECT_EQ(plugins["yarp"].value("behaviour_switches", -1), 1) << plugins["yarp"].dump();
  EXPECT_EQ(plugins["ctl"].value("behaviour", ""), "reach") << plugins["ctl"].dump();
  std::ifstream csv(dir / "out/ctl_state.csv");
  ASSERT_TRUE(csv);
  std::string line;
  std::getline(csv, line);
  std::vector<std::pair<double, std::string>> rows;
  while (std::getline(csv, line)) {
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    rows.emplace_back(std::stod(line.substr(0, c1)), line.substr(c2 + 1, c3 - c2 - 1));
  }
  ASSERT_GT(rows.size(), 100u);
  EXPECT_EQ(rows.front().second, "avoid");
  EXPECT_EQ(rows.back().second, "reach");
  int changes = 0;
  double t_switch = -1;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].second != rows[i - 1].second) ++changes, t_switch = rows[i].first;
  }
  EXPECT_EQ(changes, 1);
  EXPECT_GT(t_switch, 0.0);
  EXPECT_LT(t_switch, 7.0);
  RecordProperty("switch_time_s", std::to_string(t_switch));
}

}  // namespace
}  // namespace periskin::yarp::test
