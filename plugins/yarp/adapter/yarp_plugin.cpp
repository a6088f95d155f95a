// yarp: the YARP adapter. Makes the simulated robot look like an iCub to YARP software
// (simulator-as-robot), or drives the simulation's robot state and bus from a real iCub
// (real-robot mode). Everything is documented in plugins/yarp/README.md ("The adapter
// plugin"); the wire protocol is periskin_yarp_wire.
//
// Phases: Reset (real mode: the robot's first encoders, waiting at most startup_wait_s),
// PreStep (apply queued commands / inject measured state), PostStep (publish), at rate_hz. Network I/O runs on the wire library's threads: a phase only drains bounded
// queues and hands messages to non-blocking writers, so a slow or dead peer never blocks
// the physics loop.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/joint_states.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/log.h"
#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"
#include "plugins/yarp/adapter/behaviour_command.h"
#include "plugins/yarp/adapter/event_bottles.h"
#include "plugins/yarp/adapter/icub_parts.h"
#include "plugins/yarp/adapter/joint_command.h"
#include "plugins/yarp/adapter/port_names.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/rpc_server.h"

namespace periskin::plugins {

using yarp::Bottle;

class YarpPlugin : public plugin::Plugin {
 public:
  YarpPlugin() = default;
  ~YarpPlugin() override {
    // The RPC handler uses members declared after rpc_: stop it before they go.
    if (rpc_) rpc_->close();
  }
  YarpPlugin(const YarpPlugin&) = delete;
  YarpPlugin& operator=(const YarpPlugin&) = delete;

  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("mode", ParamType::kString, "sim: the simulator is the robot; real: a real robot drives it; auto: the world's mode")
        .choices({"auto", "sim", "real"}).def(std::string("auto"));
    s.add("robot", ParamType::kString, "the world's robot").def(std::string("icub"));
    s.add("prefix", ParamType::kString, "sim mode: prefix of the robot ports we publish").def(std::string("/icubSim"));
    s.add("robot_prefix", ParamType::kString, "real mode: prefix of the real robot's ports").def(std::string("/icub"));
    s.add("local_prefix", ParamType::kString, "real mode: prefix of our own ports").def(std::string("/periskin"));
    s.add("name_server_host", ParamType::kString, "yarpserver (or periskin yarp-nameserver) address").def(std::string("127.0.0.1"));
    s.add("name_server_port", ParamType::kInt, "yarpserver port").range(1, 65535).def(10000);
    s.add("host", ParamType::kString, "address our ports listen on").def(std::string("127.0.0.1"));
    s.add("advertise_host", ParamType::kString, "address registered for our ports; empty: host").def(std::string(""));
    s.add("wire_version", ParamType::kInt, "the peers' YARP major version (3 or 4: different float tags)").range(3, 4).def(3);
    s.add("joint_parts", ParamType::kStringList, "iCub joint parts: torso, left_arm, right_arm, head")
        .def_node(YAML::Load("[torso, left_arm, right_arm, head]"));
    s.add("skin_parts", ParamType::kStringList, "skin parts (bus names, e.g. left_forearm)").def_node(YAML::Load("[]"));
    s.add("skin_events_port", ParamType::kString, "sim: our skin_events output; real: the robot's skinManager output; empty: none")
        .def(std::string("/skinManager/skin_events:o"));
    s.add("events_port", ParamType::kString, "real mode: a stimulus events output to connect from (we also listen on <local_prefix>/events:i); empty: none")
        .def(std::string(""));
    s.add("stimulus_objects", ParamType::kStringList, "real mode: world objects moved to the stimuli (by source name, else in order), so that the skin senses them")
        .def_node(YAML::Load("[]"));
    s.add("pps_parts", ParamType::kStringList, "skin parts whose PPS activations are aggregated").def_node(YAML::Load("[]"));
    s.add("pps_topic_prefix", ParamType::kString, "bus prefix of the activations").def(std::string("pps"));
    s.add("pps_events_port", ParamType::kString, "aggregated PPS events output; empty: <ports prefix>/pps_events_aggreg:o").def(std::string(""));
    s.add("aggreg_threshold", ParamType::kDouble, "taxels above this activation form an aggregated event").range(0, 2).def(0.0);
    s.add("controller", ParamType::kString, "controller instance the behaviour switch goes to (controller/<name>/behaviour)")
        .def(std::string("controller"));
    s.add("behaviour", ParamType::kString, "the controller's behaviour at start (what `get behaviour` reports first)")
        .choices({"avoid", "reach", "off"}).def(std::string("avoid"));
    s.add("output", ParamType::kString, "real mode: what the controller's output is sent as")
        .choices({"aggreg", "velocity", "both"}).def(std::string("both"));
    s.add("max_command_deg_s", ParamType::kDouble,
          "real mode: velocity commands of a part are scaled down so that no joint exceeds this; 0: no limit")
        .unit("deg/s").range(0, 1000).def(30.0);
    s.add("startup_wait_s", ParamType::kDouble,
          "real mode: at reset, wait this long for the robot's first encoders (the posture the other plugins start from)")
        .unit("s").range(0, 60).def(2.0);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    const std::string mode = P.get_string("mode");
    real_ = mode == "real" || (mode == "auto" && ctx.world_spec().mode == world::RunMode::kRealRobot);
    robot_name_ = P.get_string("robot");
    if (!ctx.world().has_robot(robot_name_)) P.fail("robot", "the name of a robot of the world ('" + robot_name_ + "' is none)");
    const robot::SimRobot& robot = ctx.world().robot(robot_name_);
    prefix_ = checked_prefix(P, real_ ? "local_prefix" : "prefix");
    robot_prefix_ = checked_prefix(P, "robot_prefix");
    threshold_ = P.get_double("aggreg_threshold");
    output_ = P.get_string("output");
    behaviour_ = P.get_string("behaviour");
    startup_wait_s_ = P.get_double("startup_wait_s");
    max_command_deg_s_ = P.get_double("max_command_deg_s");

    options_.host = P.get_string("host");
    options_.advertise_host = P.get_string("advertise_host");
    options_.version = P.get_int("wire_version") == 4 ? yarp::WireVersion::kYarp4 : yarp::WireVersion::kYarp3;
    options_.name_server = yarp::NameServerAddress{P.get_string("name_server_host"),
                                                   static_cast<int>(P.get_int("name_server_port"))};
    check_name_server(P);

    for (const auto& part : P.get_strings("joint_parts")) {
      try {
        joints_.emplace_back(yarp::IcubJointPart(part, robot));
      } catch (const core::InputError& e) {
        P.fail("joint_parts", std::string("iCub joint parts of the robot: ") + e.what());
      }
    }
    for (const auto& name : P.get_strings("skin_parts")) {
      auto sp = yarp::find_skin_part(name);
      if (!sp) P.fail("skin_parts", "iCub skin parts (" + yarp::skin_part_names() + "); '" + name + "' is none");
      skins_.emplace_back(name, *sp);
    }
    for (const auto& name : P.get_strings("pps_parts")) {
      auto sp = yarp::find_skin_part(name);
      if (!sp) P.fail("pps_parts", "iCub skin parts (" + yarp::skin_part_names() + "); '" + name + "' is none");
      pps_.emplace_back(name, *sp, ctx.bus().subscribe<msgs::TaxelActivations>(P.get_string("pps_topic_prefix") + "/" + name + "/activations", 4));
    }
    skin_events_port_ = P.get_string("skin_events_port");
    if (!skin_events_port_.empty()) check_port_name(P, "skin_events_port", skin_events_port_);
    std::string aggreg_port = P.get_string("pps_events_port");
    if (aggreg_port.empty()) aggreg_port = prefix_ + "/pps_events_aggreg:o";
    check_port_name(P, "pps_events_port", aggreg_port);
    const std::string events_port = P.get_string("events_port");
    if (!events_port.empty()) check_port_name(P, "events_port", events_port);

    for (const auto& name : P.get_strings("stimulus_objects")) {
      auto id = ctx.world().find(name);
      if (!id) P.fail("stimulus_objects", "names of world objects ('" + name + "' is none)");
      stimulus_objects_.emplace_back(name, *id);
    }
    behaviour_pub_ = ctx.bus().advertise<msgs::ControllerBehaviour>("controller/" + P.get_string("controller") + "/behaviour");
    learner_pub_ = ctx.bus().advertise<msgs::PpsCommand>(P.get_string("pps_topic_prefix") + "/command");

    try {
      open_ports(ctx, aggreg_port, events_port);
    } catch (const core::InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw core::InputError("plugin '" + ctx.instance_name() + "' (yarp): " + e.what());
    }
  }

  // Real mode: the robot's posture before the other plugins reset (the controller's home is
  // the posture at its reset), waiting at most startup_wait_s for every joint part.
  void reset(plugin::ResetContext& ctx) override {
    if (!real_ || joints_.empty()) return;
    robot::SimRobot& robot = ctx.world().robot(robot_name_);
    Eigen::VectorXd q = robot.joint_positions();
    std::vector<bool> got(joints_.size(), false);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(startup_wait_s_);
    for (;;) {
      read_encoders(q, got);
      if (std::all_of(got.begin(), got.end(), [](bool g) { return g; })) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        for (std::size_t i = 0; i < joints_.size(); ++i) {
          if (!got[i]) {
            core::log().warn("yarp: no encoders from {}/{}/state:o within {} s; the run starts from the model's posture for it",
                             robot_prefix_, joints_[i].map.part(), startup_wait_s_);
          }
        }
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (std::any_of(got.begin(), got.end(), [](bool g) { return g; })) robot.reset_joint_positions(q);
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    robot::SimRobot& robot = ctx.world().robot(robot_name_);
    // Behaviour switches from the RPC port (queued by the network thread).
    std::vector<std::string> switches;
    std::vector<msgs::PpsCommand> learner;
    {
      std::lock_guard<std::mutex> lock(rpc_mutex_);
      switches.swap(pending_behaviours_);
      learner.swap(pending_learner_);
    }
    for (auto& b : switches) {
      behaviour_pub_.publish(msgs::ControllerBehaviour{b});
      ++behaviour_switches_;
    }
    for (auto& c : learner) learner_pub_.publish(std::move(c));
    if (real_) inject_measurements(ctx.world(), robot);
    else apply_commands(robot);
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const robot::SimRobot& robot = ctx.world().robot(robot_name_);
    const yarp::Stamp stamp{stamp_count_++, ctx.t()};
    if (aggreg_out_ && (!real_ || output_ != "velocity")) publish_aggreg(robot, stamp);
    if (real_) {
      if (output_ != "aggreg") {
        const Eigen::VectorXd v = robot.velocity_targets();
        for (auto& j : joints_) {
          yarp::JointCommand c;
          c.values = j.map.to_degrees(v);
          // Safety: no joint of the part above max_command_deg_s (the whole part's command
          // scaled down, so the direction is kept).
          double peak = 0;
          for (double x : c.values) peak = std::max(peak, std::abs(x));
          if (max_command_deg_s_ > 0 && peak > max_command_deg_s_) {
            for (double& x : c.values) x *= max_command_deg_s_ / peak;
            ++commands_limited_;
          }
          if (j.out) j.out->write(yarp::encode_joint_command(c), stamp);
        }
      }
      return;
    }
    const Eigen::VectorXd q = robot.joint_positions();
    for (auto& j : joints_) {
      j.out->write_vector(j.map.to_degrees(q), stamp);
      ++encoders_written_;
    }
    Bottle events;
    bool events_changed = false;
    int contact_id = next_contact_id_;
    for (auto& s : skins_) {
      if (auto p = s.pressure.take_latest()) {
        if (!p->values.empty()) s.out->write_vector(p->values, stamp);
        ++skin_written_;
      }
      if (auto c = s.contacts.take_latest()) {
        s.last_contacts = c;
        events_changed = true;
      }
      if (s.last_contacts) yarp::append_skin_events(events, s.part, *s.last_contacts, contact_id);
    }
    if (skin_events_out_ && events_changed) {
      next_contact_id_ = contact_id;
      skin_events_out_->write(events, stamp);
      ++skin_events_written_;
    }
  }

  nlohmann::json summary() const override {
    nlohmann::json j = {{"mode", real_ ? "real" : "sim"},
                        {"prefix", prefix_},
                        {"behaviour_switches", behaviour_switches_},
                        {"rpc_requests", rpc_ ? static_cast<int64_t>(rpc_->requests()) : int64_t{0}},
                        {"bad_commands", bad_commands_},
                        {"bad_events", bad_events_}};
    if (real_) {
      j["encoder_messages"] = encoders_read_;
      j["skin_messages"] = skin_read_;
      j["skin_event_messages"] = skin_events_read_;
      j["stimulus_messages"] = stimuli_read_;
      j["commands_limited"] = commands_limited_;
    } else {
      j["encoder_messages"] = encoders_written_;
      j["skin_messages"] = skin_written_;
      j["skin_event_messages"] = skin_events_written_;
      j["commands"] = commands_applied_;
    }
    j["aggreg_messages"] = aggreg_written_;
    return j;
  }

 private:
  struct JointPart {
    explicit JointPart(yarp::IcubJointPart m) : map(std::move(m)) {}
    yarp::IcubJointPart map;
    std::unique_ptr<yarp::OutputPort> out;  ///< sim: state:o; real: command:o
    std::unique_ptr<yarp::InputPort> in;    ///< sim: command:i; real: state:i
  };
  struct SkinPart {
    SkinPart(std::string n, yarp::IcubSkinPart p) : name(std::move(n)), part(std::move(p)) {}
    std::string name;  ///< bus part name
    yarp::IcubSkinPart part;
    bus::Subscription<msgs::SkinPressure> pressure;
    bus::Subscription<msgs::SkinContacts> contacts;
    std::shared_ptr<const msgs::SkinContacts> last_contacts;
    bus::Publisher<msgs::SkinPressure> pressure_pub;
    bus::Publisher<msgs::SkinContacts> contacts_pub;
    std::unique_ptr<yarp::OutputPort> out;  ///< sim: <prefix>/skin/<part>_comp
    std::unique_ptr<yarp::InputPort> in;    ///< real: from <robot_prefix>/skin/<part>_comp
  };
  struct PpsPart {
    PpsPart(std::string n, yarp::IcubSkinPart p, bus::Subscription<msgs::TaxelActivations> s)
        : name(std::move(n)), part(std::move(p)), sub(std::move(s)) {}
    std::string name;
    yarp::IcubSkinPart part;
    bus::Subscription<msgs::TaxelActivations> sub;
    std::shared_ptr<const msgs::TaxelActivations> last;
  };

  static std::string checked_prefix(const plugin::Params& P, const std::string& name) {
    const std::string p = P.get_string(name);
    if (!yarp::valid_port_prefix(p)) {
      P.fail(name, "a YARP port prefix: '/' then name characters, no spaces, no trailing '/' ('" + p + "')");
    }
    return p;
  }
  static void check_port_name(const plugin::Params& P, const std::string& name, const std::string& port) {
    if (!yarp::valid_port_name(port)) P.fail(name, "a YARP port name: '/' then name characters, no spaces ('" + port + "')");
  }

  void check_name_server(const plugin::Params& P) const {
    const auto& ns = *options_.name_server;
    try {
      yarp::NameClient(ns.host, ns.port, 2000).command("list");
    } catch (const std::exception& e) {
      P.fail("name_server_port", "a reachable YARP name server: none answers at " + ns.host + ":" +
                                     std::to_string(ns.port) + " (" + e.what() +
                                     "); start `periskin yarp-nameserver --port " + std::to_string(ns.port) +
                                     "` or yarpserver, or set name_server_host/name_server_port");
    }
  }

  std::unique_ptr<yarp::InputPort> input(const std::string& name) {
    yarp::PortOptions o = options_;
    o.max_input_queue = 64;
    auto p = std::make_unique<yarp::InputPort>(name, o);
    p->open();
    return p;
  }
  std::unique_ptr<yarp::OutputPort> output(const std::string& name) {
    auto p = std::make_unique<yarp::OutputPort>(name, options_);
    p->open();
    return p;
  }
  void subscribe_remote(yarp::InputPort& in, const std::string& remote) {
    try {
      in.connect_from(remote);
    } catch (const std::exception& e) {
      throw core::InputError("yarp: cannot read " + remote + " (" + e.what() + "): is the robot running and registered on " +
                             options_.name_server->host + ":" + std::to_string(options_.name_server->port) + "?");
    }
  }

  void open_ports(plugin::ConfigureContext& ctx, const std::string& aggreg_port, const std::string& events_port) {
    rpc_ = std::make_unique<yarp::RpcServer>(prefix_ + "/rpc:i", [this](const Bottle& req) {
      std::lock_guard<std::mutex> lock(rpc_mutex_);
      auto r = yarp::handle_behaviour_command(req, behaviour_);
      if (r.set) {
        behaviour_ = *r.set;
        pending_behaviours_.push_back(*r.set);
        if (pending_behaviours_.size() > 64) pending_behaviours_.erase(pending_behaviours_.begin());
      }
      if (r.learner_action && pending_learner_.size() < 64) {
        pending_learner_.push_back(msgs::PpsCommand{*r.learner_action, r.learner_part});
      }
      return r.reply;
    }, options_);
    rpc_->open();
    if (!pps_.empty()) aggreg_out_ = output(aggreg_port);
    if (!real_) {
      for (auto& j : joints_) {
        j.out = output(prefix_ + "/" + j.map.part() + "/state:o");
        j.in = input(prefix_ + "/" + j.map.part() + "/command:i");
      }
      for (auto& s : skins_) {
        s.pressure = ctx.bus().subscribe<msgs::SkinPressure>("skin/" + s.name + "/pressure", 4);
        s.contacts = ctx.bus().subscribe<msgs::SkinContacts>("skin/" + s.name + "/contacts", 4);
        s.out = output(prefix_ + "/skin/" + s.part.port_name + "_comp");
      }
      if (!skin_events_port_.empty() && !skins_.empty()) skin_events_out_ = output(skin_events_port_);
      return;
    }
    // Real robot: our inputs subscribe to the robot's outputs (reverse connections).
    joints_pub_ = ctx.bus().advertise<msgs::JointStates>("robot/" + robot_name_ + "/joints");
    for (auto& j : joints_) {
      j.in = input(prefix_ + "/" + j.map.part() + "/state:i");
      subscribe_remote(*j.in, robot_prefix_ + "/" + j.map.part() + "/state:o");
      if (output_ != "aggreg") j.out = output(prefix_ + "/" + j.map.part() + "/command:o");
    }
    for (auto& s : skins_) {
      s.pressure_pub = ctx.bus().advertise<msgs::SkinPressure>("skin/" + s.name + "/pressure");
      s.contacts_pub = ctx.bus().advertise<msgs::SkinContacts>("skin/" + s.name + "/contacts");
      s.in = input(prefix_ + "/skin/" + s.part.port_name + "_comp:i");
      subscribe_remote(*s.in, robot_prefix_ + "/skin/" + s.part.port_name + "_comp");
    }
    if (!skin_events_port_.empty()) {
      skin_events_in_ = input(prefix_ + "/skin_events:i");
      subscribe_remote(*skin_events_in_, skin_events_port_);
    }
    stimuli_pub_ = ctx.bus().advertise<msgs::StimulusSources>("stimulus/" + ctx.instance_name() + "/sources");
    events_in_ = input(prefix_ + "/events:i");
    if (!events_port.empty()) subscribe_remote(*events_in_, events_port);
  }

  // --- simulator as robot -----------------------------------------------------------------

  void apply_commands(robot::SimRobot& robot) {
    for (auto& j : joints_) {
      while (auto m = j.in->read()) {
        std::string why;
        auto c = yarp::parse_joint_command(m->bottle, j.map.size(), &why);
        if (!c) {
          if (bad_commands_++ < 10) core::log().warn("yarp: {}/command:i: ignoring a command: {}", j.map.part(), why);
          continue;
        }
        for (std::size_t i = 0; i < c->values.size(); ++i) {
          const int d = j.map.dof(i);
          if (d < 0 || robot.is_locked(d)) continue;
          const double v = c->values[i] * M_PI / 180.0;
          if (c->mode == yarp::JointCommand::Mode::kVelocity) robot.set_velocity_target(d, v);
          else robot.set_position_target(d, v);
        }
        ++commands_applied_;
      }
    }
  }

  // --- real robot ----------------------------------------------------------------------------

  /// The newest encoders of every joint part into q (degrees to the model's dofs); got[i]
  /// becomes true for the parts that had a well-formed message.
  void read_encoders(Eigen::VectorXd& q, std::vector<bool>& got) {
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      auto& j = joints_[i];
      std::optional<yarp::Message> latest;
      while (auto m = j.in->read()) latest = std::move(m), ++encoders_read_;
      if (!latest) continue;
      std::vector<double> deg;
      bool ok = latest->bottle.size() <= 64;
      for (const auto& v : latest->bottle) {
        if (!v.is_int() && !v.is_float()) ok = false;
        else deg.push_back(v.as_double());
      }
      if (!ok) {
        ++bad_events_;
        continue;
      }
      j.map.from_degrees(deg, q);
      got[i] = true;
    }
  }

  void inject_measurements(world::PhysicsWorld& world, robot::SimRobot& robot) {
    Eigen::VectorXd q = robot.joint_positions();
    std::vector<bool> got(joints_.size(), false);
    read_encoders(q, got);
    const bool changed = std::any_of(got.begin(), got.end(), [](bool g) { return g; });
    if (changed) {
      // Injection makes the measured positions the targets: keep the velocity commands a
      // controller gave (at its own rate) so that they are still sent in PostStep.
      const Eigen::VectorXd v = robot.velocity_targets();
      robot.reset_joint_positions(q);
      for (int d = 0; d < v.size(); ++d) {
        if (v[d] != 0.0 && !robot.is_locked(d)) robot.set_velocity_target(d, v[d]);
      }
    }
    if (!joints_.empty()) {
      msgs::JointStates js;
      js.robot = robot_name_;
      js.names = robot.kinematics().dof_names();
      const Eigen::VectorXd qn = robot.joint_positions();
      js.q.assign(qn.data(), qn.data() + qn.size());
      js.v.assign(qn.size(), 0.0);
      js.tau.assign(qn.size(), 0.0);
      joints_pub_.publish(std::move(js));
    }
    for (auto& s : skins_) {
      std::optional<yarp::Message> latest;
      while (auto m = s.in->read()) latest = std::move(m), ++skin_read_;
      if (!latest) continue;
      msgs::SkinPressure p;
      p.part = s.name;
      bool ok = latest->bottle.size() <= 100000;
      for (const auto& v : latest->bottle) {
        if (!v.is_int() && !v.is_float()) ok = false;
        else p.values.push_back(std::clamp(v.as_double(), 0.0, 255.0));
      }
      if (!ok) {
        ++bad_events_;
        continue;
      }
      s.pressure_pub.publish(std::move(p));
    }
    if (skin_events_in_) {
      while (auto m = skin_events_in_->read()) {
        ++skin_events_read_;
        auto d = yarp::decode_skin_events(m->bottle);
        bad_events_ += d.skipped;
        for (auto& s : skins_) {
          msgs::SkinContacts out;
          out.part = s.name;
          for (auto& c : d.parts) {
            if (c.part == s.part.port_name) out.contacts = std::move(c.contacts);
          }
          add_world_frame(robot, s.part, out);
          s.contacts_pub.publish(std::move(out));
        }
      }
    }
    while (auto m = events_in_->read()) {
      ++stimuli_read_;
      auto d = yarp::decode_stimuli(m->bottle);
      bad_events_ += d.skipped;
      const Pose X_WR = robot.root_pose();
      msgs::StimulusSources out;
      for (std::size_t i = 0; i < d.events.size(); ++i) {
        const auto& e = d.events[i];
        msgs::StimulusSource s;
        s.name = e.source.empty() ? "stimulus" + std::to_string(i) : e.source;
        s.p_W = X_WR * e.p_R;
        s.v_W = X_WR.linear() * e.v_R;
        s.radius_m = e.radius > 0 ? e.radius : 0.0;
        out.sources.push_back(std::move(s));
      }
      move_stimulus_objects(world, out);
      stimuli_pub_.publish(std::move(out));
    }
  }

  /// Each stimulus object goes to the source of its name, else to the next unclaimed source.
  void move_stimulus_objects(world::PhysicsWorld& world, const msgs::StimulusSources& src) {
    std::vector<bool> used(src.sources.size(), false);
    std::vector<int> target(stimulus_objects_.size(), -1);
    for (std::size_t o = 0; o < stimulus_objects_.size(); ++o) {
      for (std::size_t i = 0; i < src.sources.size(); ++i) {
        if (!used[i] && src.sources[i].name == stimulus_objects_[o].first) target[o] = static_cast<int>(i), used[i] = true;
      }
    }
    for (std::size_t o = 0, next = 0; o < stimulus_objects_.size(); ++o) {
      while (target[o] < 0 && next < src.sources.size()) {
        if (!used[next]) target[o] = static_cast<int>(next), used[next] = true;
        ++next;
      }
      if (target[o] < 0) continue;
      const auto& s = src.sources[target[o]];
      const world::BodyId id = stimulus_objects_[o].second;
      Pose X = world.pose(id);
      X.translation() = s.p_W;
      world.set_pose(id, X);
      world.set_velocity(id, s.v_W, Vec3::Zero());
    }
  }

  /// The skin's frame on the iCub model: the link the skin part is on.
  static std::string skin_frame(const yarp::IcubSkinPart& p) {
    if (p.short_name == "torso") return "chest";
    if (p.link == 2) return p.short_name;  // upper arm
    return p.short_name + "_dh_frame";
  }

  static void add_world_frame(const robot::SimRobot& robot, const yarp::IcubSkinPart& part, msgs::SkinContacts& c) {
    const std::string frame = skin_frame(part);
    Pose X_WF = Pose::Identity();
    try {
      X_WF = robot.frame_pose(frame);
      c.frame = frame;
    } catch (const std::exception&) {
      c.frame = "";
    }
    for (auto& k : c.contacts) {
      k.cop_W = X_WF * k.cop_P;
      k.geo_center_W = X_WF * k.geo_center_P;
      k.normal_W = X_WF.linear() * k.normal_P;
    }
  }

  // --- both ----------------------------------------------------------------------------------

  void publish_aggreg(const robot::SimRobot& robot, const yarp::Stamp& stamp) {
    std::vector<yarp::AggregEvent> events;
    const Pose X_RW = robot.root_pose().inverse();
    for (auto& p : pps_) {
      if (auto a = p.sub.take_latest()) p.last = a;
      if (!p.last) continue;
      const auto& m = *p.last;
      double sum = 0, max_a = 0;
      Vec3 pf = Vec3::Zero(), nf = Vec3::Zero();
      const std::size_t n = std::min({m.activation.size(), m.p_F.size(), m.n_F.size()});
      for (std::size_t i = 0; i < n; ++i) {
        const double a = m.activation[i];
        if (!(a > threshold_)) continue;
        sum += a;
        pf += a * m.p_F[i];
        nf += a * m.n_F[i];
        max_a = std::max(max_a, a);
      }
      if (sum <= 0) continue;
      yarp::AggregEvent e;
      e.part = p.part;
      e.p_F = pf / sum;
      e.n_F = nf.norm() > 0 ? Vec3(nf.normalized()) : Vec3::UnitZ();
      e.activation = max_a;
      Pose X_RF = Pose::Identity();
      if (!m.frame.empty() && m.robot == robot.name()) {
        try {
          X_RF = X_RW * robot.frame_pose(m.frame);
        } catch (const std::exception&) {
        }
      }
      e.p_R = X_RF * e.p_F;
      e.n_R = X_RF.linear() * e.n_F;
      events.push_back(e);
    }
    if (events.empty()) return;
    aggreg_out_->write(yarp::encode_aggreg(events), stamp);
    ++aggreg_written_;
  }

  bool real_ = false;
  std::string robot_name_, prefix_, robot_prefix_, output_, skin_events_port_;
  double threshold_ = 0.0, startup_wait_s_ = 2.0, max_command_deg_s_ = 30.0;
  yarp::PortOptions options_;
  std::vector<JointPart> joints_;
  std::vector<SkinPart> skins_;
  std::vector<PpsPart> pps_;
  std::vector<std::pair<std::string, world::BodyId>> stimulus_objects_;
  std::unique_ptr<yarp::OutputPort> skin_events_out_, aggreg_out_;
  std::unique_ptr<yarp::InputPort> skin_events_in_, events_in_;
  std::unique_ptr<yarp::RpcServer> rpc_;
  bus::Publisher<msgs::ControllerBehaviour> behaviour_pub_;
  bus::Publisher<msgs::JointStates> joints_pub_;
  bus::Publisher<msgs::PpsCommand> learner_pub_;
  bus::Publisher<msgs::StimulusSources> stimuli_pub_;
  std::mutex rpc_mutex_;
  std::string behaviour_;
  std::vector<std::string> pending_behaviours_;
  std::vector<msgs::PpsCommand> pending_learner_;
  std::int32_t stamp_count_ = 0;
  int next_contact_id_ = 0;
  int64_t behaviour_switches_ = 0, bad_commands_ = 0, bad_events_ = 0, commands_applied_ = 0;
  int64_t encoders_written_ = 0, skin_written_ = 0, skin_events_written_ = 0, aggreg_written_ = 0;
  int64_t encoders_read_ = 0, skin_read_ = 0, skin_events_read_ = 0, stimuli_read_ = 0, commands_limited_ = 0;
};

PERISKIN_PLUGIN(YarpPlugin, "yarp", "YARP adapter: the simulator as an iCub, or a real iCub driving the simulation")

}  // namespace periskin::plugins
