#include "engine/world/world_file.h"

#include <cmath>
#include <set>

#include "engine/core/error.h"
#include "engine/world/yaml_reader.h"

namespace periskin::world {

namespace fs = std::filesystem;

const char* to_string(ShapeType t) {
  switch (t) {
    case ShapeType::kSphere: return "sphere";
    case ShapeType::kBox: return "box";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kCapsule: return "capsule";
  }
  return "?";
}

const char* to_string(Motion m) {
  switch (m) {
    case Motion::kDynamic: return "dynamic";
    case Motion::kStatic: return "static";
    case Motion::kKinematic: return "kinematic";
  }
  return "?";
}

namespace {

constexpr double kMaxLength = 1.0e4;  // m: no shape or position beyond 10 km

PhysicsSpec parse_physics(const Located& at) {
  MapReader m(at, {"time_step", "substeps", "gravity", "solver_iterations",
                   "contact_report_distance"});
  PhysicsSpec p;
  if (m.has("time_step")) p.time_step = m.at("time_step").as_double(1e-6, 0.1, "s");
  if (m.has("substeps")) p.substeps = static_cast<int>(m.at("substeps").as_int(1, 100));
  if (m.has("gravity")) {
    p.gravity = m.at("gravity").as_vec3();
    if (p.gravity.norm() > 1000.0) m.at("gravity").fail("a gravity vector below 1000 m/s^2");
  }
  if (m.has("solver_iterations")) {
    p.solver_iterations = static_cast<int>(m.at("solver_iterations").as_int(1, 10000));
  }
  if (m.has("contact_report_distance")) {
    p.contact_report_distance = m.at("contact_report_distance").as_double(0.0, 0.1, "m");
  }
  m.finish();
  return p;
}

ShapeSpec parse_shape(const MapReader& obj, const Located& at) {
  static const std::vector<std::string> kShapes = {"sphere", "box", "cylinder", "capsule"};
  std::vector<std::string> present;
  for (const auto& s : kShapes) {
    if (obj.has(s)) present.push_back(s);
  }
  if (present.size() != 1) {
    at.fail("exactly one shape key (sphere, box, cylinder or capsule) in the object, found " +
            std::to_string(present.size()));
  }
  const std::string kind = present[0];
  ShapeSpec s;
  const Located block = obj.at(kind);
  if (kind == "sphere") {
    MapReader m(block, {"radius"});
    s.type = ShapeType::kSphere;
    s.radius = m.get("radius").as_double(1e-6, kMaxLength, "m");
    m.finish();
  } else if (kind == "box") {
    MapReader m(block, {"size"});
    s.type = ShapeType::kBox;
    const Located size = m.get("size");
    s.size = size.as_vec3();
    if ((s.size.array() < 1e-6).any() || (s.size.array() > kMaxLength).any()) {
      size.fail("3 edge lengths in [1e-06, 10000] m");
    }
    m.finish();
  } else {
    MapReader m(block, {"radius", "length"});
    s.type = kind == "cylinder" ? ShapeType::kCylinder : ShapeType::kCapsule;
    s.radius = m.get("radius").as_double(1e-6, kMaxLength, "m");
    s.length = m.get("length").as_double(kind == "cylinder" ? 1e-6 : 0.0, kMaxLength, "m");
    m.finish();
  }
  return s;
}

RobotSpec parse_robot(const Located& at, const fs::path& base_dir) {
  MapReader m(at, {"name", "urdf", "position", "rpy", "rpy_deg", "fixed_base", "initial_joints",
                   "locked_joints", "control", "stimulus_frames", "self_collision"});
  RobotSpec r;
  r.name = m.get("name").as_string();
  if (r.name.empty()) m.at("name").fail("a non-empty name");
  const std::string urdf = m.get("urdf").as_string();
  if (urdf.rfind("package://", 0) == 0 || urdf.rfind("model://", 0) == 0) {
    r.urdf = urdf;
  } else {
    r.urdf = fs::path(urdf).is_absolute() ? fs::path(urdf) : base_dir / urdf;
    if (!fs::exists(r.urdf)) m.at("urdf").fail("an existing URDF file (" + r.urdf.string() + ")");
  }
  r.X_WR = parse_pose(m);
  if (m.has("fixed_base")) r.fixed_base = m.at("fixed_base").as_bool();
  if (m.has("initial_joints")) {
    const Located j = m.at("initial_joints");
    if (!j.node.IsMap()) j.fail("a map of joint name to position (rad or m)");
    for (const auto& kv : j.node) {
      const std::string name = kv.first.Scalar();
      r.initial_joints[name] = j.child(kv.second, name).as_double(-1e3, 1e3);
    }
  }
  if (m.has("locked_joints")) r.locked_joints = m.at("locked_joints").as_strings(10000);
  if (m.has("control")) {
    r.control = m.at("control").as_string();
    if (r.control != "motor" && r.control != "pd") m.at("control").fail("'motor' or 'pd'");
  }
  if (m.has("stimulus_frames")) {
    const Located list = m.at("stimulus_frames");
    if (!list.node.IsSequence()) list.fail("a list of {frame, radius} blocks");
    for (size_t i = 0; i < list.node.size(); ++i) {
      MapReader f(list.element(list.node[i], i), {"frame", "radius"});
      StimulusFrameSpec sf;
      sf.frame = f.get("frame").as_string();
      if (f.has("radius")) sf.radius = f.at("radius").as_double(1e-4, 1.0, "m");
      f.finish();
      r.stimulus_frames.push_back(sf);
    }
  }
  if (m.has("self_collision")) {
    const Located sc = m.at("self_collision");
    if (sc.node.IsScalar()) {
      r.self_collision = sc.as_bool();
    } else if (sc.node.IsSequence()) {
      r.self_collision = true;
      for (size_t i = 0; i < sc.node.size(); ++i) {
        const std::vector<std::string> pair = sc.element(sc.node[i], i).as_strings(16);
        if (pair.size() != 2) sc.element(sc.node[i], i).fail("a pair of link names [link_a, link_b]");
        r.self_collision_pairs.emplace_back(pair[0], pair[1]);
      }
      if (r.self_collision_pairs.empty()) sc.fail("true, false or a non-empty list of link-name pairs");
    } else {
      sc.fail("true, false or a list of link-name pairs [[link_a, link_b], ...]");
    }
  }
  m.finish();
  return r;
}

PluginSpec parse_plugin(const Located& at) {
  MapReader m(at, {"type", "name", "rate_hz", "priority", "params"});
  PluginSpec p;
  p.type = m.get("type").as_string();
  if (p.type.empty()) m.at("type").fail("a plugin type name");
  p.name = m.has("name") ? m.at("name").as_string() : p.type;
  if (m.has("rate_hz")) p.rate_hz = m.at("rate_hz").as_double(1e-6, 1e9, "Hz");
  if (m.has("priority")) p.priority = static_cast<int>(m.at("priority").as_int(-1000000, 1000000));
  if (m.has("params")) {
    const Located params = m.at("params");
    if (!params.node.IsMap() && !params.node.IsNull()) params.fail("a map of parameters");
    p.params = params.node;
  }
  p.line = at.line();
  p.column = at.column();
  m.finish();
  return p;
}

}  // namespace

Pose parse_pose(const MapReader& m) {
  Vec3 p = Vec3::Zero();
  Vec3 rpy = Vec3::Zero();
  if (m.has("position")) {
    p = m.at("position").as_vec3();
    if (p.cwiseAbs().maxCoeff() > kMaxLength) m.at("position").fail("coordinates within 10 km");
  }
  if (m.has("rpy") && m.has("rpy_deg")) m.at("rpy_deg").fail("either rpy or rpy_deg, not both");
  if (m.has("rpy")) rpy = m.at("rpy").as_vec3();
  if (m.has("rpy_deg")) rpy = m.at("rpy_deg").as_vec3() * (M_PI / 180.0);
  return make_pose(p, rotation_from_rpy(rpy));
}

ObjectSpec parse_object(const Located& at) {
  MapReader m(at, {"name", "sphere", "box", "cylinder", "capsule", "position", "rpy", "rpy_deg",
                   "velocity", "angular_velocity", "motion", "mass", "color", "friction",
                   "restitution", "rolling_friction", "stimulus", "collides"});
  ObjectSpec o;
  o.name = m.get("name").as_string();
  if (o.name.empty() || o.name.find('/') != std::string::npos) {
    m.at("name").fail("a non-empty name without '/'");
  }
  o.shape = parse_shape(m, at);
  o.X_WB = parse_pose(m);
  if (m.has("velocity")) o.v_WB = m.at("velocity").as_vec3();
  if (m.has("angular_velocity")) o.w_WB = m.at("angular_velocity").as_vec3();
  if (m.has("motion")) {
    const std::string s = m.at("motion").as_string();
    if (s == "dynamic") o.motion = Motion::kDynamic;
    else if (s == "static") o.motion = Motion::kStatic;
    else if (s == "kinematic") o.motion = Motion::kKinematic;
    else m.at("motion").fail("one of dynamic, static, kinematic");
  }
  if (o.motion == Motion::kDynamic) {
    o.mass = m.get("mass").as_double(1e-9, 1e6, "kg");
  } else if (m.has("mass")) {
    m.at("mass").fail(std::string("no mass for a ") + to_string(o.motion) + " object");
  }
  if (m.has("color")) {
    const Located c = m.at("color");
    const auto v = c.as_doubles(3, 4);
    for (double x : v) {
      if (x < 0.0 || x > 1.0) c.fail("RGB or RGBA components in [0, 1]");
    }
    o.rgba = Eigen::Vector4d(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0);
  }
  if (m.has("friction")) o.friction = m.at("friction").as_double(0.0, 100.0);
  if (m.has("restitution")) o.restitution = m.at("restitution").as_double(0.0, 1.0);
  if (m.has("rolling_friction")) o.rolling_friction = m.at("rolling_friction").as_double(0.0, 1.0, "m");
  if (m.has("stimulus")) o.stimulus = m.at("stimulus").as_bool();
  if (m.has("collides")) o.collides = m.at("collides").as_bool();
  m.finish();
  return o;
}

WorldSpec load_world_file(const fs::path& file) {
  const YAML::Node root = load_yaml_file(file.string());
  const Located top{root, file.string(), ""};
  if (!root.IsMap()) top.fail("a world file: a YAML map with keys name, physics, objects, ...");
  MapReader m(top, {"name", "mode", "seed", "duration", "physics", "model_paths", "objects",
                    "robots", "plugins", "outputs"});
  WorldSpec w;
  w.file = file;
  const fs::path base = file.has_parent_path() ? file.parent_path() : fs::path(".");
  w.name = m.has("name") ? m.at("name").as_string() : file.stem().string();
  if (m.has("mode")) {
    const std::string mode = m.at("mode").as_string();
    if (mode == "simulation") w.mode = RunMode::kSimulation;
    else if (mode == "real_robot") w.mode = RunMode::kRealRobot;
    else m.at("mode").fail("simulation or real_robot");
  }
  if (m.has("seed")) w.seed = m.at("seed").as_uint64();
  if (m.has("physics")) w.physics = parse_physics(m.at("physics"));
  if (m.has("duration")) w.duration = m.at("duration").as_double(0.0, kMaxDuration, "s");
  if (w.duration / w.physics.time_step > kMaxSteps) {
    m.at("duration").fail("at most 1e10 steps (duration / physics.time_step)");
  }
  if (m.has("model_paths")) {
    for (const auto& s : m.at("model_paths").as_strings(1000)) {
      w.model_paths.push_back(fs::path(s).is_absolute() ? fs::path(s) : base / s);
    }
  }
  std::set<std::string> names;
  if (m.has("objects")) {
    const Located list = m.at("objects");
    if (!list.node.IsSequence()) list.fail("a list of objects");
    if (list.node.size() > kMaxObjects) list.fail("at most 100000 objects");
    for (size_t i = 0; i < list.node.size(); ++i) {
      const Located item = list.element(list.node[i], i);
      ObjectSpec o = parse_object(item);
      if (!names.insert(o.name).second) item.child(item.node["name"], "name").fail("a unique name");
      w.objects.push_back(std::move(o));
    }
  }
  if (m.has("robots")) {
    const Located list = m.at("robots");
    if (!list.node.IsSequence()) list.fail("a list of robots");
    for (size_t i = 0; i < list.node.size(); ++i) {
      const Located item = list.element(list.node[i], i);
      RobotSpec r = parse_robot(item, base);
      if (!names.insert(r.name).second) item.child(item.node["name"], "name").fail("a unique name");
      w.robots.push_back(std::move(r));
    }
  }
  if (m.has("plugins")) {
    const Located list = m.at("plugins");
    if (!list.node.IsSequence()) list.fail("a list of plugin blocks");
    if (list.node.size() > kMaxPlugins) list.fail("at most 1000 plugins");
    std::set<std::string> instance_names;
    for (size_t i = 0; i < list.node.size(); ++i) {
      const Located item = list.element(list.node[i], i);
      PluginSpec p = parse_plugin(item);
      if (!instance_names.insert(p.name).second) {
        item.fail("a unique plugin instance name (set `name:`; '" + p.name + "' is taken)");
      }
      if (p.rate_hz > 1.0 / w.physics.time_step + 1e-9) {
        item.child(item.node["rate_hz"], "rate_hz")
            .fail("a rate at most the physics rate " + std::to_string(1.0 / w.physics.time_step) +
                  " Hz");
      }
      w.plugins.push_back(std::move(p));
    }
  }
  if (m.has("outputs")) {
    MapReader o(m.at("outputs"), {"dir"});
    if (o.has("dir")) {
      const fs::path d = o.at("dir").as_string();
      w.outputs.dir = d.is_absolute() ? d : base / d;
    }
    o.finish();
  }
  m.finish();
  return w;
}

}  // namespace periskin::world
