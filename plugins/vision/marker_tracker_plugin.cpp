// marker_tracker: a colour marker (e.g. the fingertip marker of double touch with vision,
// paper Table 2) found in both eye images by HSV thresholding and triangulated.
//
// Senses: the camera plugin's colour images <camera_prefix>/<left>/image and .../<right>/image
// (msgs::Image, rgb8) — nothing of the world itself.
// Method: per image, pixels with hue within [hue_min_deg, hue_max_deg] (wrapping through 0
// when hue_min_deg > hue_max_deg), saturation >= s_min and value >= v_min; their centroid
// is the marker's image position (one marker per tracker). With both images seeing it, the
// point closest to the two viewing rays (from each image's X_WC and intrinsics) is the
// estimate. No distortion model: the renderer's images are ideal pinholes.
// Frames: p_W in the world, p_R in the robot root frame (from the images' X_WC and X_RC).
// Phase: PostStep, every step (it publishes when a new stereo pair has arrived); give it a
// priority above the camera plugin's (or place it after it) to use a pair in its own step.
// Parameters:
//   name           string   marker name in the output                          ("marker")
//   camera_prefix  string   topic prefix of the camera plugin                  ("camera")
//   left, right    string   camera names                                ("left", "right")
//   hue_min_deg, hue_max_deg  double deg  hue band (red: 340 .. 20)            (340, 20)
//   s_min, v_min   double   minimum saturation and value, 0..1                 (0.5, 0.3)
//   min_pixels     int      blobs smaller than this are not seen                 (4)
// Output: vision/<instance>/markers (msgs::VisualMarkers, engine/bus/msgs/visual_markers.h).
#include <algorithm>
#include <cmath>

#include "engine/bus/message_types.h"
#include "engine/bus/msgs/image.h"
#include "engine/bus/msgs/visual_markers.h"
#include "engine/plugin/registry.h"

namespace periskin::plugins {

PERISKIN_BUS_MESSAGE(msgs::VisualMarkers);

namespace {

struct Blob {
  double u = 0, v = 0, area = 0;
};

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
    s.add("name", ParamType::kString, "marker name in the output").def("marker");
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
    name_ = p.get_string("name");
    const std::string prefix = p.get_string("camera_prefix");
    left_ = ctx.bus().subscribe<msgs::Image>(prefix + "/" + p.get_string("left") + "/image", 4);
    right_ = ctx.bus().subscribe<msgs::Image>(prefix + "/" + p.get_string("right") + "/image", 4);
    h_min_ = p.get_double("hue_min_deg");
    h_max_ = p.get_double("hue_max_deg");
    s_min_ = p.get_double("s_min");
    v_min_ = p.get_double("v_min");
    min_pixels_ = static_cast<double>(p.get_int("min_pixels"));
    pub_ = ctx.bus().advertise<msgs::VisualMarkers>("vision/" + ctx.instance_name() + "/markers");
  }

  void post_step(plugin::PostStepContext&) override {
    for (auto& e : left_.take()) last_left_ = e.msg;
    for (auto& e : right_.take()) last_right_ = e.msg;
    if (!last_left_ || !last_right_) return;
    if (last_left_->frame_index == used_left_ && last_right_->frame_index == used_right_) return;
    if (last_left_->p_WC == last_right_->p_WC) return;  // not a stereo pair
    // A pair: both images of the same camera call (same frame index when rendered together).
    if (last_left_->frame_index != last_right_->frame_index) return;
    used_left_ = last_left_->frame_index;
    used_right_ = last_right_->frame_index;
    msgs::VisualMarkers out;
    out.robot = last_left_->robot;
    msgs::VisualMarker m;
    m.name = name_;
    const Blob bl = find(*last_left_), br = find(*last_right_);
    m.visible_left = bl.area >= min_pixels_;
    m.visible_right = br.area >= min_pixels_;
    m.u_left = bl.u, m.v_left = bl.v, m.area_left = bl.area;
    m.u_right = br.u, m.v_right = br.v, m.area_right = br.area;
    if (m.visible_left && m.visible_right) {
      const Vec3 ol = last_left_->p_WC, orr = last_right_->p_WC;
      const Vec3 dl = ray(*last_left_, bl), dr = ray(*last_right_, br);
      const Vec3 w = ol - orr;
      const double a = dl.dot(dl), b = dl.dot(dr), c = dr.dot(dr), d = dl.dot(w), e = dr.dot(w);
      const double den = a * c - b * b;
      if (den > 1e-12) {
        const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
        const Vec3 pl = ol + s * dl, pr = orr + t * dr;
        m.triangulated = s > 0 && t > 0;
        m.p_W = 0.5 * (pl + pr);
        m.ray_gap_m = (pl - pr).norm();
        // X_WR = X_WC X_RC^-1 from the left image.
        const Pose X_WC = make_pose(last_left_->p_WC, last_left_->q_WC.toRotationMatrix());
        const Pose X_RC = make_pose(last_left_->p_RC, last_left_->q_RC.toRotationMatrix());
        m.p_R = (X_WC * X_RC.inverse()).inverse() * m.p_W;
      }
    }
    out.markers.push_back(m);
    pub_.publish(std::move(out));
    ++published_;
    if (m.triangulated) ++triangulated_;
  }

  nlohmann::json summary() const override {
    return {{"published", published_}, {"triangulated", triangulated_}};
  }

 private:
  bool in_band(double h, double s, double v) const {
    if (s < s_min_ || v < v_min_) return false;
    return h_min_ <= h_max_ ? (h >= h_min_ && h <= h_max_) : (h >= h_min_ || h <= h_max_);
  }

  Blob find(const msgs::Image& img) const {
    Blob b;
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
    return b;
  }

  static Vec3 ray(const msgs::Image& img, const Blob& b) {
    const auto& k = img.intrinsics;
    const Vec3 d_C((b.u - k.cx) / k.fx, (b.v - k.cy) / k.fy, 1.0);
    return img.q_WC.toRotationMatrix() * d_C;
  }

  std::string name_;
  bus::Subscription<msgs::Image> left_, right_;
  std::shared_ptr<const msgs::Image> last_left_, last_right_;
  std::int64_t used_left_ = -1, used_right_ = -1;
  double h_min_ = 340, h_max_ = 20, s_min_ = 0.5, v_min_ = 0.3, min_pixels_ = 4;
  bus::Publisher<msgs::VisualMarkers> pub_;
  std::int64_t published_ = 0, triangulated_ = 0;
};

PERISKIN_PLUGIN(MarkerTrackerPlugin, "marker_tracker",
                "finds a colour marker in both eye images (HSV) and triangulates it")

}  // namespace periskin::plugins
