// object_tracker: generic moving-object tracking in the eye cameras (paper Table 3, learning
// from external objects): motion detection by background differencing, CamShift on a hue
// histogram initialised from the motion blob, stereo triangulation and a constant-velocity
// Kalman filter giving position and velocity in the robot root frame.
//
// Senses: the camera plugin's colour images <camera_prefix>/<left>/image and .../<right>/image
// (msgs::Image, rgb8) — nothing of the world itself.
// Method, per eye and stereo pair (OpenCV):
//   1. detect (no target): background differencing — |gray - background| > diff_threshold,
//      the background a running average of the gray images (weight background_rate per
//      image; restarted from the current image whenever the camera moved) — on pixels with saturation
//      >= s_min and value >= v_min (coloured things; the grey background and the skin-
//      coloured robot are left out), closed with a 7x7 disc (the edge crescents of a moving
//      uniform object become one blob); the largest connected
//      component of at least min_motion_pixels pixels is the target. Only while the camera
//      stood still since the previous image (moved at most max_camera_motion_m and
//      max_camera_rotation_deg): the gaze moving the eyes is no object motion. Its hue
//      histogram (hue_bins bins, over the component's pixels) is the target's model;
//   2. track: back-projection of the histogram (masked by s_min, v_min), cv::CamShift from the
//      previous window; the target's image point is the centroid of the window's pixels whose
//      back-projection is at least backprojection_threshold (of the histogram's peak), its
//      area their count; fewer than min_pixels: lost (back to detection).
//   3. both eyes tracking: triangulation (stereo_pair.h), rejected when the viewing rays pass
//      farther apart than max_ray_gap_m; Kalman filter (constant_velocity_filter.h) in the
//      robot root frame R; outputs (track_output.h).
// Frames: p_W world, p_R robot root (from the images' X_WC and X_RC); image coordinates as
//   msgs::Image (pixel (i, j) centred at (i + 0.5, j + 0.5)).
// Phase: PostStep, every step (publishes when a new stereo pair has arrived): give it a
//   priority above the camera plugin's.
// Parameters:
//   camera_prefix, left, right  string  camera topics               ("camera", "left", "right")
//   diff_threshold        double  gray levels 0..255: background-difference threshold   (12)
//   background_rate       double  0..1: running-average weight of each image            (0.1)
//   s_min, v_min          double  0..1: minimum saturation and value of target pixels (0.35, 0.15)
//   min_motion_pixels     int px  smallest moving blob that starts a track              (15)
//   min_pixels            int px  a tracked blob smaller than this is lost               (6)
//   hue_bins              int     hue histogram bins (over 0..180 OpenCV hue)           (32)
//   backprojection_threshold double 0..1 of the histogram peak                        (0.2)
//   max_camera_motion_m, max_camera_rotation_deg  double  camera still enough to detect
//                                                                        (0.0005, 0.05)
//   name ("object"), radius_m (0: from the image), max_ray_gap_m, accel_noise_mps2,
//   position_noise_m, max_gap_s: the track output (track_output.h)
// Output: vision/<instance>/markers (msgs::VisualMarkers: blob per eye, triangulation,
//   filtered p/v), vision/<instance>/sources (msgs::StimulusSources, for the skin).
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "engine/bus/msgs/image.h"
#include "engine/plugin/registry.h"
#include "plugins/vision/track_output.h"

namespace periskin::plugins {

namespace {

struct DetectorParams {
  double diff_threshold = 12;
  double background_rate = 0.1;
  double s_min = 0.35, v_min = 0.15;
  int min_motion_pixels = 15;
  int min_pixels = 6;
  int hue_bins = 32;
  double backprojection_threshold = 0.2;
  double max_camera_motion_m = 0.0005;
  double max_camera_rotation_rad = 0.05 * M_PI / 180.0;
};

// One eye: detection, then CamShift.
class EyeTracker {
 public:
  explicit EyeTracker(const DetectorParams& p) : p_(p) {}

  vision::EyeObservation observe(const msgs::Image& img) {
    vision::EyeObservation obs;
    if (img.encoding != "rgb8") return obs;
    const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.data.data()),
                      static_cast<size_t>(img.step));
    cv::Mat hsv, gray, coloured;
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    cv::inRange(hsv, cv::Scalar(0, p_.s_min * 255.0, p_.v_min * 255.0), cv::Scalar(180, 256, 256), coloured);
    const bool still = has_prev_ && (img.p_WC - prev_p_WC_).norm() <= p_.max_camera_motion_m &&
                       img.q_WC.angularDistance(prev_q_WC_) <= p_.max_camera_rotation_rad;
    if (!still) {
      gray.convertTo(background_, CV_32F);  // the view changed: a new background
    } else {
      if (!tracking_) detect(hsv, gray, coloured);
      cv::accumulateWeighted(gray, background_, p_.background_rate);
    }
    if (tracking_) obs = track(hsv, coloured);
    prev_p_WC_ = img.p_WC;
    prev_q_WC_ = img.q_WC;
    has_prev_ = true;
    return obs;
  }

  bool tracking() const { return tracking_; }
  std::int64_t detections() const { return detections_; }
  std::int64_t losses() const { return losses_; }

 private:
  void detect(const cv::Mat& hsv, const cv::Mat& gray, const cv::Mat& coloured) {
    cv::Mat diff, moving, bg;
    background_.convertTo(bg, CV_8U);
    cv::absdiff(gray, bg, diff);
    cv::threshold(diff, moving, p_.diff_threshold, 255, cv::THRESH_BINARY);
    moving &= coloured;
    // A uniformly coloured object moving a few pixels changes only crescents at its edges:
    // closing joins them into one blob.
    cv::morphologyEx(moving, moving, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(moving, labels, stats, centroids, 8, CV_32S);
    int best = -1, best_area = 0;
    for (int i = 1; i < n; ++i) {
      const int area = stats.at<int>(i, cv::CC_STAT_AREA);
      if (area >= p_.min_motion_pixels && area > best_area) best = i, best_area = area;
    }
    if (best < 0) return;
    const cv::Mat blob = labels == best;
    const int channels[] = {0};
    const int bins[] = {p_.hue_bins};
    const float hue_range[] = {0, 180};
    const float* ranges[] = {hue_range};
    cv::calcHist(&hsv, 1, channels, blob, hist_, 1, bins, ranges);
    cv::normalize(hist_, hist_, 0, 255, cv::NORM_MINMAX);
    window_ = cv::Rect(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                       stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
    tracking_ = true;
    ++detections_;
  }

  vision::EyeObservation track(const cv::Mat& hsv, const cv::Mat& coloured) {
    vision::EyeObservation obs;
    cv::Mat back;
    const int channels[] = {0};
    const float hue_range[] = {0, 180};
    const float* ranges[] = {hue_range};
    cv::calcBackProject(&hsv, 1, channels, hist_, back, ranges);
    back &= coloured;
    const cv::Rect image(0, 0, hsv.cols, hsv.rows);
    window_ &= image;
    if (window_.area() <= 0) return lose();
    cv::CamShift(back, window_, cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 10, 0.5));
    window_ &= image;
    if (window_.area() <= 0) return lose();
    // Centroid of the strongly back-projected pixels of the window (a margin of 2 px so a
    // blob touching the window's edge is whole).
    const cv::Rect roi = cv::Rect(window_.x - 2, window_.y - 2, window_.width + 4, window_.height + 4) & image;
    const double thr = p_.backprojection_threshold * 255.0;
    double su = 0, sv = 0, n = 0;
    for (int j = roi.y; j < roi.y + roi.height; ++j) {
      const std::uint8_t* row = back.ptr<std::uint8_t>(j);
      for (int i = roi.x; i < roi.x + roi.width; ++i) {
        if (row[i] < thr || row[i] == 0) continue;
        su += i + 0.5;
        sv += j + 0.5;
        n += 1;
      }
    }
    if (n < p_.min_pixels) return lose();
    obs.visible = true;
    obs.u = su / n;
    obs.v = sv / n;
    obs.area = n;
    return obs;
  }

  vision::EyeObservation lose() {
    tracking_ = false;
    ++losses_;
    return {};
  }

  DetectorParams p_;
  bool has_prev_ = false;
  cv::Mat background_;  // running average of the gray images (CV_32F) since the camera stood still
  Vec3 prev_p_WC_ = Vec3::Zero();
  Eigen::Quaterniond prev_q_WC_ = Eigen::Quaterniond::Identity();
  bool tracking_ = false;
  cv::Mat hist_;
  cv::Rect window_;
  std::int64_t detections_ = 0, losses_ = 0;
};

}  // namespace

class ObjectTrackerPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    vision::add_track_params(s, "object", 0.0);
    s.add("camera_prefix", ParamType::kString, "topic prefix of the camera plugin").def("camera");
    s.add("left", ParamType::kString, "left camera name").def("left");
    s.add("right", ParamType::kString, "right camera name").def("right");
    s.add("diff_threshold", ParamType::kDouble, "background-difference threshold (gray levels)").range(0, 255).def(12.0);
    s.add("background_rate", ParamType::kDouble, "weight of each new image in the running-average background")
        .range(0, 1).def(0.1);
    s.add("s_min", ParamType::kDouble, "minimum saturation of target pixels").range(0, 1).def(0.35);
    s.add("v_min", ParamType::kDouble, "minimum value of target pixels").range(0, 1).def(0.15);
    s.add("min_motion_pixels", ParamType::kInt, "smallest moving blob that starts a track").unit("px")
        .range(1, 1000000).def(15);
    s.add("min_pixels", ParamType::kInt, "a tracked blob smaller than this is lost").unit("px")
        .range(1, 1000000).def(6);
    s.add("hue_bins", ParamType::kInt, "hue histogram bins").range(2, 180).def(32);
    s.add("backprojection_threshold", ParamType::kDouble, "target pixels: back-projection / histogram peak")
        .range(0, 1).def(0.2);
    s.add("max_camera_motion_m", ParamType::kDouble, "detect only if the camera moved less since the last image")
        .unit("m").range(0, 1).def(0.0005);
    s.add("max_camera_rotation_deg", ParamType::kDouble, "detect only if the camera turned less since the last image")
        .unit("deg").range(0, 180).def(0.05);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const plugin::Params& p = ctx.params();
    input_ = vision::StereoPairInput(ctx.bus(), p.get_string("camera_prefix"), p.get_string("left"),
                                     p.get_string("right"));
    DetectorParams d;
    d.diff_threshold = p.get_double("diff_threshold");
    d.background_rate = p.get_double("background_rate");
    d.s_min = p.get_double("s_min");
    d.v_min = p.get_double("v_min");
    d.min_motion_pixels = static_cast<int>(p.get_int("min_motion_pixels"));
    d.min_pixels = static_cast<int>(p.get_int("min_pixels"));
    d.hue_bins = static_cast<int>(p.get_int("hue_bins"));
    d.backprojection_threshold = p.get_double("backprojection_threshold");
    d.max_camera_motion_m = p.get_double("max_camera_motion_m");
    d.max_camera_rotation_rad = p.get_double("max_camera_rotation_deg") * M_PI / 180.0;
    left_ = std::make_unique<EyeTracker>(d);
    right_ = std::make_unique<EyeTracker>(d);
    output_.configure(ctx, vision::read_track_params(p));
  }

  void post_step(plugin::PostStepContext&) override {
    const auto pair = input_.next();
    if (!pair) return;
    const vision::EyeObservation l = left_->observe(*pair->left);
    const vision::EyeObservation r = right_->observe(*pair->right);
    output_.publish(*pair, l, r);
  }

  nlohmann::json summary() const override {
    nlohmann::json j = output_.summary();
    j["detections"] = {{"left", left_->detections()}, {"right", right_->detections()}};
    j["losses"] = {{"left", left_->losses()}, {"right", right_->losses()}};
    return j;
  }

 private:
  vision::StereoPairInput input_;
  std::unique_ptr<EyeTracker> left_, right_;
  vision::TrackOutput output_;
};

PERISKIN_PLUGIN(ObjectTrackerPlugin, "object_tracker",
                "tracks a moving object in both eye images (background differencing, CamShift, stereo, Kalman filter)")

}  // namespace periskin::plugins
