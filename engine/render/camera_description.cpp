#include "engine/render/camera_description.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "engine/core/error.h"

namespace periskin::render {
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& expected) const {
    const YAML::Mark m = node.Mark();
    throw core::InputError(core::location_prefix(file_, m.line >= 0 ? m.line + 1 : 0,
                                                 m.column >= 0 ? m.column + 1 : 0) +
                           field + ": expected " + expected);
  }

  void only_keys(const YAML::Node& map, const std::string& field,
                 const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, field, "a map");
    for (const auto& kv : map) {
      const auto key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, field.empty() ? key : field + "." + key, "one of " + list + " (unknown key)");
      }
    }
  }

  YAML::Node need(const YAML::Node& map, const std::string& key, const std::string& field) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, field + "." + key, "a value (missing)");
    return n;
  }

  double number(const YAML::Node& n, const std::string& field, double lo, double hi) const {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, field, "a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(n, field, "a finite number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }

  Vec3 vec3(const YAML::Node& n, const std::string& field, double limit) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, field, "[x, y, z]");
    return {number(n[0], field + "[0]", -limit, limit), number(n[1], field + "[1]", -limit, limit),
            number(n[2], field + "[2]", -limit, limit)};
  }

  const std::string file_;
};

}  // namespace

std::map<std::string, CameraDescription> load_camera_descriptions(
    const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw core::InputError(file.string() + ": cannot read the camera description");
  } catch (const YAML::ParserException& e) {
    throw core::InputError(core::location_prefix(file.string(), e.mark.line + 1, e.mark.column + 1) +
                           "not YAML: " + e.msg);
  }
  Reader r(file.string());
  if (!root || !root.IsMap()) r.fail(root, "(top level)", "a map with version and cameras");
  r.only_keys(root, "", {"version", "convention", "cameras"});
  const YAML::Node version = r.need(root, "version", "(top level)");
  if (r.number(version, "version", 1, 1) != 1) r.fail(version, "version", "1");
  if (const YAML::Node conv = root["convention"]) {
    if (conv.as<std::string>("") != "optical") r.fail(conv, "convention", "optical");
  }
  const YAML::Node cams = r.need(root, "cameras", "(top level)");
  if (!cams.IsMap() || cams.size() == 0) r.fail(cams, "cameras", "a map of cameras by name");
  std::map<std::string, CameraDescription> out;
  for (const auto& kv : cams) {
    CameraDescription c;
    c.name = kv.first.as<std::string>();
    const std::string f = "cameras." + c.name;
    const YAML::Node n = kv.second;
    r.only_keys(n, f, {"frame", "xyz", "rpy", "width", "height", "fx", "fy", "cx", "cy",
                       "distortion", "near_clip", "far_clip", "rate_hz"});
    const YAML::Node frame = r.need(n, "frame", f);
    c.frame = frame.as<std::string>("");
    if (c.frame.empty()) r.fail(frame, f + ".frame", "a frame name");
    const Vec3 xyz = n["xyz"] ? r.vec3(n["xyz"], f + ".xyz", 10.0) : Vec3::Zero();
    const Vec3 rpy = n["rpy"] ? r.vec3(n["rpy"], f + ".rpy", 2 * M_PI) : Vec3::Zero();
    c.X_FC = make_pose(xyz, rotation_from_rpy(rpy));
    CameraIntrinsics& k = c.intrinsics;
    k.width = static_cast<int>(r.number(r.need(n, "width", f), f + ".width", 1, 16384));
    k.height = static_cast<int>(r.number(r.need(n, "height", f), f + ".height", 1, 16384));
    if (r.number(n["width"], f + ".width", 1, 16384) != k.width) r.fail(n["width"], f + ".width", "an integer");
    if (r.number(n["height"], f + ".height", 1, 16384) != k.height) r.fail(n["height"], f + ".height", "an integer");
    k.fx = r.number(r.need(n, "fx", f), f + ".fx", 1e-6, 1e7);
    k.fy = r.number(r.need(n, "fy", f), f + ".fy", 1e-6, 1e7);
    k.cx = r.number(r.need(n, "cx", f), f + ".cx", -1e6, 1e6);
    k.cy = r.number(r.need(n, "cy", f), f + ".cy", -1e6, 1e6);
    if (const YAML::Node d = n["distortion"]) {
      if (!d.IsSequence() || d.size() != 5) r.fail(d, f + ".distortion", "[k1, k2, p1, p2, k3]");
      for (int i = 0; i < 5; ++i) k.distortion[i] = r.number(d[i], f + ".distortion", -1e3, 1e3);
    }
    if (n["near_clip"]) k.near_clip = r.number(n["near_clip"], f + ".near_clip", 1e-6, 1e6);
    if (n["far_clip"]) k.far_clip = r.number(n["far_clip"], f + ".far_clip", 1e-6, 1e7);
    if (!(k.far_clip > k.near_clip)) r.fail(n, f + ".far_clip", "far_clip > near_clip");
    if (n["rate_hz"]) c.rate_hz = r.number(n["rate_hz"], f + ".rate_hz", 1e-6, 1e6);
    out[c.name] = c;
  }
  return out;
}

std::filesystem::path camera_file_beside(const std::filesystem::path& urdf_file) {
  const auto p = urdf_file.parent_path() / "cameras.yaml";
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) ? p : std::filesystem::path();
}

}  // namespace periskin::render
