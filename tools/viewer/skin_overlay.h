// SkinOverlay: the skin parts of a running world drawn as coloured taxel markers.
//
// Senses: nothing itself; it is fed the bus messages the viewer takes (pps/<part>/activations
// -> on_activations, skin/<part>/pressure -> on_pressure). Geometry comes from the world's
// `skin` plugin blocks (parts: layout, frame, position, rpy | rpy_deg, normalize_normals,
// thermal_offsets, thermal_ids, range, half_angle_deg), read the way the skin plugin reads
// them (the plugin has validated them when the Simulation was built).
//
// Frames: each part's taxels are in its part frame P (p_PT, n_P from the position file),
// P = F X_FP on the attachment body; markers are drawn at X_WP = X_WB X_BP.
// Markers: a hexagon of radius kMarkerRadius, kMarkerLift above the taxel along n, unlit, so
// its pixels have exactly the colour of the value it shows:
//   pressure > 0 (when shown): pressure_colour(p) (pink to magenta over 0..255);
//   else activation > 0: activation_colour(a) (the colour bar: blue, cyan, green, yellow,
//   red over 0..1); else kSilentColour.
// A taxel shows the activation of its representative (taxel2Repr of the position file).
#pragma once

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/render/scene.h"
#include "engine/skin/skin_attachment.h"
#include "engine/skin/skin_layout.h"
#include "engine/world/physics_world.h"
#include "engine/world/world_spec.h"

namespace periskin::viewer {

/// Activation colour map over [0, 1] (clamped): blue, cyan, green, yellow, red.
Eigen::Vector3f activation_colour(double a);
/// Pressure colour over (0, 255]: light pink to magenta.
Eigen::Vector3f pressure_colour(double p);
inline const Eigen::Vector3f kSilentColour{0.30f, 0.33f, 0.40f};

struct TaxelRef {
  int part = -1;   ///< index into SkinOverlay::parts()
  int taxel = -1;  ///< index into the part layout's taxels()
  bool operator==(const TaxelRef& o) const { return part == o.part && taxel == o.taxel; }
};

class SkinOverlay {
 public:
  static constexpr double kMarkerRadius = 0.0035;  ///< m
  static constexpr double kMarkerLift = 0.0015;    ///< m along the normal

  struct Part {
    std::string name;
    skin::SkinLayout layout;
    skin::ResolvedAttachment attach;
    double rf_half_angle = 50.0 * M_PI / 180.0;  ///< rad
    double rf_range = 0.2;                       ///< m
    std::vector<double> activation;  ///< per layout taxel index
    std::vector<double> pressure;    ///< per layout taxel index, 0..255
    std::shared_ptr<render::MeshData> mesh;  ///< markers in P, colours refreshed per frame
  };

  /// Reads every `skin` block of `spec`; parts whose frame does not resolve in `world` are
  /// left out.
  SkinOverlay(const world::WorldSpec& spec, const world::PhysicsWorld& world);

  void on_activations(const msgs::TaxelActivations& m);
  void on_pressure(const msgs::SkinPressure& m);

  bool show_activation = true;
  bool show_pressure = true;

  /// Appends one unlit item per part (markers at the part's current pose).
  void append_items(const world::PhysicsWorld& world, render::Scene& scene);

  const std::vector<Part>& parts() const { return parts_; }
  int part_index(const std::string& name) const;
  /// The taxel with that channel id on that part, if any.
  std::optional<TaxelRef> find(const std::string& part, int id) const;
  /// The taxel nearest to p_W within max_distance (m).
  std::optional<TaxelRef> nearest(const world::PhysicsWorld& world, const Vec3& p_W,
                                  double max_distance) const;
  /// Position and outward normal of a taxel in W.
  void taxel_W(const world::PhysicsWorld& world, const TaxelRef& t, Vec3& p_W, Vec3& n_W) const;
  double activation(const TaxelRef& t) const { return parts_[t.part].activation[t.taxel]; }
  double pressure(const TaxelRef& t) const { return parts_[t.part].pressure[t.taxel]; }
  double max_activation(int part) const;
  double max_pressure(int part) const;
  /// "<part>/<id>"
  std::string label(const TaxelRef& t) const;
  /// The colour a marker has now.
  Eigen::Vector3f colour(const TaxelRef& t) const;

 private:
  std::vector<Part> parts_;
};

}  // namespace periskin::viewer
