#include "plugins/vision/track_output.h"

#include <cmath>

#include "engine/bus/message_types.h"
#include "engine/plugin/params.h"

namespace periskin::plugins::vision {

PERISKIN_BUS_MESSAGE(msgs::VisualMarkers);

void add_track_params(plugin::Schema& s, const std::string& default_name, double default_radius_m) {
  using plugin::ParamType;
  s.add("name", ParamType::kString, "target name in the outputs").def(default_name);
  s.add("radius_m", ParamType::kDouble, "sphere radius of the published source (0: from the image)")
      .unit("m").range(0.0, 1.0).def(default_radius_m);
  s.add("max_ray_gap_m", ParamType::kDouble, "reject triangulations whose rays pass farther apart")
      .unit("m").range(0.0, 1.0).def(0.01);
  s.add("accel_noise_mps2", ParamType::kDouble, "Kalman filter: white acceleration sd")
      .unit("m/s^2").range(1e-6, 1e3).def(0.1);
  s.add("position_noise_m", ParamType::kDouble, "Kalman filter: measurement sd per axis")
      .unit("m").range(1e-6, 1.0).def(0.002);
  s.add("max_gap_s", ParamType::kDouble, "a track without measurement for this long is dropped")
      .unit("s").range(0.0, 100.0).def(0.3);
}

TrackParams read_track_params(const plugin::Params& p) {
  TrackParams t;
  t.name = p.get_string("name");
  t.radius_m = p.get_double("radius_m");
  t.max_ray_gap_m = p.get_double("max_ray_gap_m");
  t.filter.accel_noise_mps2 = p.get_double("accel_noise_mps2");
  t.filter.position_noise_m = p.get_double("position_noise_m");
  t.filter.max_gap_s = p.get_double("max_gap_s");
  return t;
}

void TrackOutput::configure(plugin::ConfigureContext& ctx, TrackParams params) {
  params_ = std::move(params);
  filter_ = ConstantVelocityFilter(params_.filter);
  markers_pub_ = ctx.bus().advertise<msgs::VisualMarkers>("vision/" + ctx.instance_name() + "/markers");
  sources_pub_ = ctx.bus().advertise<msgs::StimulusSources>("vision/" + ctx.instance_name() + "/sources");
}

msgs::VisualMarker TrackOutput::publish(const StereoPair& pair, const EyeObservation& l, const EyeObservation& r) {
  const msgs::Image& L = *pair.left;
  const msgs::Image& R = *pair.right;
  const Pose X_WR = robot_root_pose(L);
  msgs::VisualMarker m;
  m.name = params_.name;
  m.visible_left = l.visible;
  m.visible_right = r.visible;
  m.u_left = l.u, m.v_left = l.v, m.area_left = l.area;
  m.u_right = r.u, m.v_right = r.v, m.area_right = r.area;
  double depth = 0.0;
  if (l.visible && r.visible) {
    const Triangulation tri = triangulate(L, l.u, l.v, R, r.u, r.v);
    m.ray_gap_m = tri.ray_gap_m;
    m.p_W = tri.p_W;
    m.p_R = X_WR.inverse() * tri.p_W;
    m.triangulated = tri.ok && tri.ray_gap_m <= params_.max_ray_gap_m;
    if (tri.ok && !m.triangulated) ++rejected_;
    depth = tri.depth_left_m;
  }
  if (m.triangulated) {
    filter_.update(pair.t, m.p_R);
    ++triangulated_;
  } else if (filter_.initialized() && pair.t - filter_.time() > params_.filter.max_gap_s) {
    filter_.reset();
  }
  msgs::StimulusSources sources;
  if (filter_.initialized()) {
    m.filtered = true;
    m.p_R_filtered = filter_.position_at(pair.t);
    m.v_R = filter_.velocity();
    m.p_W_filtered = X_WR * m.p_R_filtered;
    m.v_W = X_WR.linear() * m.v_R;
    ++filtered_;
    msgs::StimulusSource s;
    s.name = params_.name;
    s.robot = L.robot;
    s.p_W = m.p_W_filtered;
    s.v_W = m.v_W;
    s.radius_m = params_.radius_m;
    if (s.radius_m <= 0.0) {
      // The blob's equivalent-disc radius at the triangulated depth (the last known one when
      // coasting).
      if (depth > 0.0 && l.area > 0.0) last_radius_m_ = std::sqrt(l.area / M_PI) * depth / L.intrinsics.fx;
      s.radius_m = last_radius_m_ > 0.0 ? last_radius_m_ : 0.01;
    }
    sources.sources.push_back(s);
  }
  msgs::VisualMarkers out;
  out.robot = L.robot;
  out.image_step = pair.step;
  out.t = pair.t;
  out.markers.push_back(m);
  markers_pub_.publish(std::move(out));
  sources_pub_.publish(std::move(sources));
  ++published_;
  return m;
}

nlohmann::json TrackOutput::summary() const {
  return {{"published", published_},
          {"triangulated", triangulated_},
          {"rejected_ray_gap", rejected_},
          {"filtered", filtered_}};
}

}  // namespace periskin::plugins::vision
