// SkinOverlay: see skin_overlay.h.
#include "tools/viewer/skin_overlay.h"

#include <algorithm>
#include <cmath>

#include "engine/skin/frame_resolver_registry.h"

namespace periskin::viewer {
namespace {

Vec3 vec3_of(const YAML::Node& n) {
  return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
}

std::vector<int> ints_of(const YAML::Node& n) {
  std::vector<int> v;
  for (const auto& e : n) v.push_back(e.as<int>());
  return v;
}

/// Hexagonal markers of every taxel in P; vertex colours filled later.
std::shared_ptr<render::MeshData> marker_mesh(const skin::SkinLayout& layout) {
  auto m = std::make_shared<render::MeshData>();
  constexpr int kSides = 6;
  for (const auto& t : layout.taxels()) {
    const Vec3 n = t.n_P.normalized();
    const Vec3 a = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 b = n.cross(a);
    const Vec3 c = t.p_PT + SkinOverlay::kMarkerLift * n;
    const auto base = static_cast<std::uint32_t>(m->positions.size());
    m->positions.push_back(c.cast<float>());
    for (int k = 0; k < kSides; ++k) {
      const double th = 2.0 * M_PI * k / kSides;
      m->positions.push_back(
          (c + SkinOverlay::kMarkerRadius * (std::cos(th) * a + std::sin(th) * b)).cast<float>());
    }
    for (int k = 0; k <= kSides; ++k) m->normals.push_back(n.cast<float>());
    for (int k = 0; k < kSides; ++k) {
      m->indices.push_back(base);
      m->indices.push_back(base + 1 + k);
      m->indices.push_back(base + 1 + (k + 1) % kSides);
    }
  }
  m->rgba.assign(m->positions.size(), Eigen::Vector4f(kSilentColour.x(), kSilentColour.y(),
                                                      kSilentColour.z(), 1.0f));
  return m;
}

}  // namespace

Eigen::Vector3f activation_colour(double a) {
  static const Eigen::Vector3f stops[] = {{0.00f, 0.25f, 1.00f}, {0.00f, 0.85f, 1.00f},
                                          {0.10f, 0.90f, 0.20f}, {1.00f, 0.90f, 0.00f},
                                          {1.00f, 0.10f, 0.00f}};
  const double x = std::clamp(std::isfinite(a) ? a : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const float f = static_cast<float>(x - i);
  return (1.0f - f) * stops[i] + f * stops[i + 1];
}

Eigen::Vector3f pressure_colour(double p) {
  const float f = static_cast<float>(std::clamp(p / 255.0, 0.0, 1.0));
  return (1.0f - f) * Eigen::Vector3f(1.0f, 0.75f, 0.95f) + f * Eigen::Vector3f(0.85f, 0.0f, 0.85f);
}

SkinOverlay::SkinOverlay(const world::WorldSpec& spec, const world::PhysicsWorld& world) {
  const auto resolver = skin::make_frame_resolver(world);
  const auto base = spec.file.empty() ? std::filesystem::path() : spec.file.parent_path();
  for (const auto& plugin : spec.plugins) {
    if (plugin.type != "skin" || !plugin.params || !plugin.params["parts"]) continue;
    const YAML::Node& P = plugin.params;
    const double block_range = P["range"] ? P["range"].as<double>() : 0.2;
    const double block_half_angle =
        (P["half_angle_deg"] ? P["half_angle_deg"].as<double>() : 50.0) * M_PI / 180.0;
    for (const auto& kv : P["parts"]) {
      const YAML::Node& n = kv.second;
      Part part;
      part.name = kv.first.as<std::string>();
      skin::LayoutOptions lo;
      if (n["normalize_normals"]) lo.normalize_normals = n["normalize_normals"].as<bool>();
      if (n["thermal_offsets"]) lo.thermal_module_offsets = ints_of(n["thermal_offsets"]);
      if (n["thermal_ids"]) lo.thermal_ids = ints_of(n["thermal_ids"]);
      std::filesystem::path file = n["layout"].as<std::string>();
      if (file.is_relative()) file = base / file;
      part.layout = skin::load_skin_layout(file, lo);
      skin::SkinAttachment attach;
      attach.frame = n["frame"] ? n["frame"].as<std::string>() : part.layout.frame_name();
      Vec3 rpy = Vec3::Zero();
      if (n["rpy"]) rpy = vec3_of(n["rpy"]);
      if (n["rpy_deg"]) rpy = vec3_of(n["rpy_deg"]) * (M_PI / 180.0);
      attach.X_FP = make_pose(n["position"] ? vec3_of(n["position"]) : Vec3::Zero(),
                              rotation_from_rpy(rpy));
      const auto resolved = skin::resolve_attachment(attach, *resolver);
      if (!resolved) continue;
      part.attach = *resolved;
      part.rf_range = n["range"] ? n["range"].as<double>() : block_range;
      part.rf_half_angle =
          n["half_angle_deg"] ? n["half_angle_deg"].as<double>() * M_PI / 180.0 : block_half_angle;
      part.activation.assign(part.layout.taxels().size(), 0.0);
      part.pressure.assign(part.layout.taxels().size(), 0.0);
      part.mesh = marker_mesh(part.layout);
      parts_.push_back(std::move(part));
    }
  }
}

int SkinOverlay::part_index(const std::string& name) const {
  for (size_t i = 0; i < parts_.size(); ++i)
    if (parts_[i].name == name) return static_cast<int>(i);
  return -1;
}

void SkinOverlay::on_activations(const msgs::TaxelActivations& m) {
  const int pi = part_index(m.part);
  if (pi < 0) return;
  Part& p = parts_[static_cast<size_t>(pi)];
  std::map<int, double> by_repr;
  for (size_t i = 0; i < m.taxel_ids.size() && i < m.activation.size(); ++i)
    by_repr[m.taxel_ids[i]] = m.activation[i];
  const auto& taxels = p.layout.taxels();
  for (size_t i = 0; i < taxels.size(); ++i) {
    const auto it = by_repr.find(taxels[i].representative);
    p.activation[i] = it == by_repr.end() ? 0.0 : it->second;
  }
}

void SkinOverlay::on_pressure(const msgs::SkinPressure& m) {
  const int pi = part_index(m.part);
  if (pi < 0) return;
  Part& p = parts_[static_cast<size_t>(pi)];
  const auto& taxels = p.layout.taxels();
  for (size_t i = 0; i < taxels.size(); ++i) {
    const auto id = static_cast<size_t>(taxels[i].id);
    p.pressure[i] = id < m.values.size() ? m.values[id] : 0.0;
  }
}

Eigen::Vector3f SkinOverlay::colour(const TaxelRef& t) const {
  const Part& p = parts_[static_cast<size_t>(t.part)];
  const double pr = p.pressure[static_cast<size_t>(t.taxel)];
  const double a = p.activation[static_cast<size_t>(t.taxel)];
  if (show_pressure && pr > 0.0) return pressure_colour(pr);
  if (show_activation && a > 0.0) return activation_colour(a);
  return kSilentColour;
}

void SkinOverlay::append_items(const world::PhysicsWorld& world, render::Scene& scene) {
  constexpr int kVertsPerMarker = 7;
  for (size_t pi = 0; pi < parts_.size(); ++pi) {
    Part& p = parts_[pi];
    // A fresh MeshData when a colour changed (the renderer re-uploads a new object).
    std::vector<Eigen::Vector4f> rgba(p.mesh->rgba.size());
    for (size_t i = 0; i < p.layout.taxels().size(); ++i) {
      const Eigen::Vector3f c = colour({static_cast<int>(pi), static_cast<int>(i)});
      for (int k = 0; k < kVertsPerMarker; ++k)
        rgba[i * kVertsPerMarker + k] = Eigen::Vector4f(c.x(), c.y(), c.z(), 1.0f);
    }
    if (rgba != p.mesh->rgba) {
      auto m = std::make_shared<render::MeshData>(*p.mesh);
      m->rgba = std::move(rgba);
      p.mesh = std::move(m);
    }
    render::SceneItem item;
    item.name = "skin/" + p.name;
    item.mesh = p.mesh;
    item.X_WG = p.attach.X_WP(world);
    item.lit = false;
    scene.add(std::move(item));
  }
}

std::optional<TaxelRef> SkinOverlay::find(const std::string& part, int id) const {
  const int pi = part_index(part);
  if (pi < 0) return std::nullopt;
  const int i = parts_[static_cast<size_t>(pi)].layout.index_of(id);
  if (i < 0) return std::nullopt;
  return TaxelRef{pi, i};
}

std::optional<TaxelRef> SkinOverlay::nearest(const world::PhysicsWorld& world, const Vec3& p_W,
                                             double max_distance) const {
  std::optional<TaxelRef> best;
  double best_d = max_distance;
  for (size_t pi = 0; pi < parts_.size(); ++pi) {
    const Pose X_PW = parts_[pi].attach.X_WP(world).inverse();
    const Vec3 p_P = X_PW * p_W;
    const auto& taxels = parts_[pi].layout.taxels();
    for (size_t i = 0; i < taxels.size(); ++i) {
      if (taxels[i].thermal) continue;
      const double d = (taxels[i].p_PT - p_P).norm();
      if (d <= best_d) {
        best_d = d;
        best = TaxelRef{static_cast<int>(pi), static_cast<int>(i)};
      }
    }
  }
  return best;
}

void SkinOverlay::taxel_W(const world::PhysicsWorld& world, const TaxelRef& t, Vec3& p_W,
                          Vec3& n_W) const {
  const Part& p = parts_[static_cast<size_t>(t.part)];
  const Pose X_WP = p.attach.X_WP(world);
  const auto& taxel = p.layout.taxels()[static_cast<size_t>(t.taxel)];
  p_W = X_WP * taxel.p_PT;
  n_W = X_WP.linear() * taxel.n_P.normalized();
}

double SkinOverlay::max_activation(int part) const {
  const auto& v = parts_[static_cast<size_t>(part)].activation;
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

double SkinOverlay::max_pressure(int part) const {
  const auto& v = parts_[static_cast<size_t>(part)].pressure;
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

std::string SkinOverlay::label(const TaxelRef& t) const {
  const Part& p = parts_[static_cast<size_t>(t.part)];
  return p.name + "/" + std::to_string(p.layout.taxels()[static_cast<size_t>(t.taxel)].id);
}

}  // namespace periskin::viewer
