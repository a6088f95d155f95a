// marker_tracker: a colour marker (e.g. the fingertip marker of double touch with vision,
// paper Table 2) found in both eye images by HSV thresholding, triangulated and filtered.
//
// Senses: the camera plugin's colour images <camera_prefix>/<left>/image and .../<right>/image
// (msgs::Image, rgb8) — nothing of the world itself.
// Method: per image, pixels with hue within [hue_min_deg, hue_max_deg] (wrapping through 0
// when hue_min_deg > hue_max_deg), saturation >= s_min and value >= v_min; their centroid
// is the marker's image position (one marker per tracker). With both images seeing it, the
// point closest to the two viewing rays (from each image's X_WC and intrinsics) is the
// measurement (stereo_pair.h), then a constant-velocity Kalman filter in the robot root frame
// gives position and velocity (track_output.h). No distortion model: the renderer's images
// are ideal pinholes.
// Frames: p_W in the world, p_R in the robot root frame (from the images' X_WC and X_RC).
// Phase: PostStep, every step (it publishes when a new stereo pair has arrived); give it a
// priority above the camera plugin's (or place it after it) to use a pair in its own step.
// Parameters:
//   camera_prefix  string   topic prefix of the camera plugin                  ("camera")
//   left, right    string   camera names                                ("left", "right")
//   hue_min_deg, hue_max_deg  double deg  hue band (red: 340 .. 20)            (340, 20)
//   s_min, v_min   double   minimum saturation and value, 0..1                 (0.5, 0.3)
//   min_pixels     int      blobs smaller than this are not seen                 (4)
//   name, radius_m (0.008), max_ray_gap_m, accel_noise_mps2, position_noise_m, max_gap_s:
//                  the track output (track_output.h)
// Output: vision/<instance>/markers (msgs::VisualMarkers) and vision/<instance>/sources
//   (msgs::StimulusSources: the filtered marker as a sphere of radius_m, for the skin).
#include <algorithm>
#include <cmath>

#include "engine/bus/msgs/image.h"
#include "engine/plugin/registry.h"
#include "plugins/vision/track_output.h"

namespace periskin::plugins {

namespace {

// Hue (deg, 0..360), saturation and value (0..1) of an RGB pixel.
void hsv(const std::uint8_t* p, double& h, double& s, double& v) {
  const double r = p[0] / 255.0, g = p[1] / 255.0, b = p[2] / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  v = mx;
  s = mx > 0 ? c / mx : 0;
  if (c <= 0) {
    h = 0;
  } else if (mx == r) {
    h = 60.0 * std::fmod((g - b) / c + 6.0, 6.0);
  } else if (mx == g) {
    h = 60.0 * ((b - r) / c + 2.0);
  } else {
    h = 60.0 * ((r - g) / c + 4.0);
  }
}

}  // namespace

class MarkerTrackerPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    vision::add_track_params(s, "marker", 0.008);
    s.add("camera_prefix", ParamType::kString, "topic prefix of the camera plugin").def("camera");
    s.add("left", ParamType::kString, "left camera name").def("left");
    s.add("right", ParamType::kString, "right camera name").def("right");
    s.add("hue_min_deg", ParamType::kDouble, "hue band start").unit("deg").range(0, 360).def(340.0);
    s.add("hue_max_deg", ParamType::kDouble, "hue band end (wraps through 0 if below the start)")
        .unit("deg").range(0, 360).def(20.0);
    s.add("s_min", ParamType::kDouble, "minimum saturation").range(0, 1).def(0.5);
    s.add("v_min", ParamType::kDouble, "minimum value (brightness)").range(0, 1).def(0.3);
    s.add("min_pixels", ParamType::kInt, "smallest blob seen").unit("px").range(1, 1000000).def(4);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const plugin::Params& p = ctx.params();
    input_ = vision::StereoPairInput(ctx.bus(), p.get_string("camera_prefix"), p.get_string("left"),
                                     p.get_string("right"));
    h_min_ = p.get_double("hue_min_deg");
    h_max_ = p.get_double("hue_max_deg");
    s_min_ = p.get_double("s_min");
    v_min_ = p.get_double("v_min");
    min_pixels_ = static_cast<double>(p.get_int("min_pixels"));
    output_.configure(ctx, vision::read_track_params(p));
  }

  void post_step(plugin::PostStepContext&) override {
    const auto pair = input_.next();
    if (!pair) return;
    output_.publish(*pair, find(*pair->left), find(*pair->right));
  }

  nlohmann::json summary() const override {
    return output_.summary();
  }

 private:
  bool in_band(double h, double s, double v) const {
    if (s < s_min_ || v < v_min_) return false;
    return h_min_ <= h_max_ ? (h >= h_min_ && h <= h_max_) : (h >= h_min_ || h <= h_max_);
  }

  vision::EyeObservation find(const msgs::Image& img) const {
    vision::EyeObservation b;
    if (img.encoding != "rgb8") return b;
    for (int j = 0; j < img.height; ++j) {
      for (int i = 0; i < img.width; ++i) {
        double h, s, v;
        hsv(img.rgb_at(i, j), h, s, v);
        if (!in_band(h, s, v)) continue;
        b.area += 1;
        b.u += i + 0.5;
        b.v += j + 0.5;
      }
    }
    if (b.area > 0) {
      b.u /= b.area;
      b.v /= b.area;
    }
    b.visible = b.area >= min_pixels_;
    return b;
  }

  vision::StereoPairInput input_;
  double h_min_ = 340, h_max_ = 20, s_min_ = 0.5, v_min_ = 0.3, min_pixels_ = 4;
  vision::TrackOutput output_;
};

PERISKIN_PLUGIN(MarkerTrackerPlugin, "marker_tracker",
                "finds a colour marker in both eye images (HSV) and triangulates it")

}  // namespace periskin::plugins
