// TrackOutput: what both vision trackers do with one stereo observation of their target —
// triangulate it, filter it (ConstantVelocityFilter in the robot root frame R) and publish
//   vision/<instance>/markers  msgs::VisualMarkers (engine/bus/msgs/visual_markers.h), and
//   vision/<instance>/sources  msgs::StimulusSources (engine/bus/msgs/stimulus_sources.h):
//     the filtered target as a sphere (p_W, v_W, radius_m) — the message double_touch
//     publishes for its fingertip, so a skin block takes it with `sources:` and the PPS
//     learner downstream consumes it exactly like ground truth. Empty while the filter has
//     no state. Between measurements (target not triangulated) the filter's prediction is
//     published until it is max_gap_s old; then the track is dropped.
// Parameters (declared by add_track_params, read by read_track_params):
//   name                 string  target name in both outputs
//   radius_m             double m  sphere radius of the source; 0 = from the left blob's area
//                                  and depth (sqrt(area/pi) z / fx)
//   max_ray_gap_m        double m  triangulations whose viewing rays pass farther apart are
//                                  rejected (wrong correspondence)                  (0.01)
//   accel_noise_mps2, position_noise_m, max_gap_s: the filter (constant_velocity_filter.h)
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/bus/msgs/visual_markers.h"
#include "engine/plugin/plugin.h"
#include "engine/plugin/param_schema.h"
#include "plugins/vision/constant_velocity_filter.h"
#include "plugins/vision/stereo_pair.h"

namespace periskin::plugins::vision {

/// One eye's view of the target: its blob centroid (continuous image coordinates) and area.
struct EyeObservation {
  bool visible = false;
  double u = 0, v = 0, area = 0;
};

struct TrackParams {
  std::string name;
  double radius_m = 0.0;
  double max_ray_gap_m = 0.01;
  ConstantVelocityFilterParams filter;
};

void add_track_params(plugin::Schema& s, const std::string& default_name, double default_radius_m);
TrackParams read_track_params(const plugin::Params& p);

class TrackOutput {
 public:
  void configure(plugin::ConfigureContext& ctx, TrackParams params);
  /// Triangulates, filters and publishes one stereo pair's observations; returns the marker.
  msgs::VisualMarker publish(const StereoPair& pair, const EyeObservation& left, const EyeObservation& right);
  const ConstantVelocityFilter& filter() const { return filter_; }
  nlohmann::json summary() const;

 private:
  TrackParams params_;
  ConstantVelocityFilter filter_;
  bus::Publisher<msgs::VisualMarkers> markers_pub_;
  bus::Publisher<msgs::StimulusSources> sources_pub_;
  double last_radius_m_ = 0.0;
  std::int64_t published_ = 0, triangulated_ = 0, rejected_ = 0, filtered_ = 0;
};

}  // namespace periskin::plugins::vision
