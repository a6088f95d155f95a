// ProximitySensor: what the receptive fields of one skin part see of the stimuli.
//
// Senses: for every taxel, the rays of its receptive field (receptive_field.h) cast against
//   the stimulus shapes only (exact analytic ray-primitive entry, shape_queries.h; other
//   bodies neither occlude nor are seen), and the state of every stimulus inside the field.
// Frames: the layout's taxels are fixed in the part frame P; the caller gives X_WP and the
//   twist of P (v_WP of its origin, w_WP, in W). The work runs in P: stimuli are brought
//   into P once per update, so taxels are never transformed. Taxel frame T: taxel_frame.h.
// Parameters (ProximityOptions): rf (half-angle rad, range m, rays), point (which point of
//   the stimulus d refers to: kCenter = its geometric centre, as paper eq. 1 says and the
//   original software did [the original could shift it toward the skin by a radius; the
//   PPS learner can]; kNearest = the point of the stimulus nearest to the taxel), states
//   (compute stimulus states), relative_velocity (v_TS_T is the stimulus velocity relative
//   to the moving taxel; false: the stimulus's own world velocity, as the original), and
//   cluster_size (taxels per culling cluster).
// A stimulus is inside a taxel's field when its point lies in the cone (ReceptiveField::
//   contains) or any of the taxel's rays hits it.
// Culling (all conservative): part bounding sphere; clusters of consecutive taxels (their
//   bounding sphere and the cone of their fields: half-angle plus the spread of their
//   normals); per taxel the field's cone against the stimulus bounding sphere (for states),
//   and the narrower cone of its rays (for rays); only then exact ray tests.
// Output (ProximityResult, ascending taxel id):
//   hits:   per taxel that any ray hits: taxel id, stimulus index (into the stimuli given),
//           distance along the ray from the taxel to the entry point (m, in [0, range]).
//   states: per (taxel, stimulus inside its field): p_TS (m), v_TS_T (m/s), D (m), TTC (s,
//           +inf when not approaching nor receding), ray_distance (m, +inf if no ray hit).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "engine/core/frames.h"
#include "engine/skin/receptive_field.h"
#include "engine/skin/skin_layout.h"
#include "engine/skin/stimulus.h"

namespace periskin::skin {

enum class StimulusPoint { kCenter, kNearest };

struct ProximityOptions {
  ReceptiveField rf;
  StimulusPoint point = StimulusPoint::kCenter;
  bool states = true;
  bool relative_velocity = true;
  int cluster_size = 16;
};

struct TaxelHit {
  int taxel = -1;
  int stimulus = -1;
  double distance = 0.0;
};

struct TaxelStimulusState {
  int taxel = -1;
  int stimulus = -1;
  Vec3 p_TS = Vec3::Zero();
  Vec3 v_TS_T = Vec3::Zero();
  double D = 0.0;
  double TTC = std::numeric_limits<double>::infinity();
  double ray_distance = std::numeric_limits<double>::infinity();
};

struct ProximityResult {
  std::vector<TaxelHit> hits;
  std::vector<TaxelStimulusState> states;
  int64_t cone_tests = 0;  ///< taxel-stimulus pairs past the cluster cull
  int64_t ray_tests = 0;   ///< exact ray-primitive tests
  void clear() {
    hits.clear();
    states.clear();
    cone_tests = ray_tests = 0;
  }
};

class ProximitySensor {
 public:
  /// Senses with the layout's non-thermal taxels.
  ProximitySensor(const SkinLayout& layout, ProximityOptions options);

  const ProximityOptions& options() const { return options_; }
  int num_taxels() const { return static_cast<int>(ids_.size()); }
  /// Bounding sphere of the taxels in P (centre, radius m), without the range.
  const Vec3& center_P() const { return center_P_; }
  double radius() const { return radius_; }

  void sense(const Pose& X_WP, const Vec3& v_WP, const Vec3& w_WP, const std::vector<Stimulus>& stimuli,
             ProximityResult& out) const;

 private:
  struct Cluster {
    Vec3 c = Vec3::Zero();
    double r = 0.0;
    Vec3 axis = Vec3::UnitZ();  ///< mean normal
    double cos_open = -1.0;     ///< cos, sin of half_angle + the normals' spread about axis
    double sin_open = 0.0;
    int begin = 0;
    int end = 0;
  };
  // A stimulus brought into P for one update.
  struct Local {
    int index = -1;
    const Stimulus* s = nullptr;
    Vec3 c_P = Vec3::Zero();  ///< origin of S in P
    Mat3 R_SP = Mat3::Identity();
    Vec3 v_S_P = Vec3::Zero();  ///< stimulus origin velocity in W, expressed in P
    Vec3 w_S_P = Vec3::Zero();
    double reach = 0.0;  ///< range + bounding radius
  };

  ProximityOptions options_;
  std::vector<int> ids_;
  std::vector<Vec3> p_P_;
  std::vector<Vec3> n_P_;
  std::vector<Mat3> R_PT_;
  std::vector<Vec3> dirs_P_;  ///< rays per taxel, consecutive
  int rays_ = 1;
  double cos_half_ = 1.0;
  double sin_half_ = 0.0;
  double cos_rays_ = 1.0;  ///< of the widest ray's angle from the normal
  double sin_rays_ = 0.0;
  std::vector<Cluster> clusters_;
  Vec3 center_P_ = Vec3::Zero();
  double radius_ = 0.0;
  mutable std::vector<Local> local_;
  mutable std::vector<const Local*> near_;
};

}  // namespace periskin::skin
