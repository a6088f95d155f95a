#include "plugins/vision/stereo_pair.h"

namespace periskin::plugins::vision {

StereoPairInput::StereoPairInput(bus::Bus& bus, const std::string& prefix, const std::string& left,
                                 const std::string& right)
    : left_(bus.subscribe<msgs::Image>(prefix + "/" + left + "/image", 4)),
      right_(bus.subscribe<msgs::Image>(prefix + "/" + right + "/image", 4)) {}

std::optional<StereoPair> StereoPairInput::next() {
  for (auto& e : left_.take()) {
    last_left_ = e.msg;
    t_ = e.stamp.t;
    step_ = e.stamp.step;
  }
  for (auto& e : right_.take()) last_right_ = e.msg;
  if (!last_left_ || !last_right_) return std::nullopt;
  // Both images of one camera call carry the same frame index; the same optical centre
  // would be one camera subscribed twice, not a pair.
  if (last_left_->frame_index != last_right_->frame_index || last_left_->frame_index == used_) return std::nullopt;
  if (last_left_->p_WC == last_right_->p_WC) return std::nullopt;
  used_ = last_left_->frame_index;
  return StereoPair{last_left_, last_right_, t_, step_};
}

Vec3 viewing_ray_W(const msgs::Image& img, double u, double v) {
  const auto& k = img.intrinsics;
  return img.q_WC.toRotationMatrix() * Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
}

Pose robot_root_pose(const msgs::Image& img) {
  const Pose X_WC = make_pose(img.p_WC, img.q_WC.toRotationMatrix());
  const Pose X_RC = make_pose(img.p_RC, img.q_RC.toRotationMatrix());
  return X_WC * X_RC.inverse();
}

Triangulation triangulate(const msgs::Image& left, double u_left, double v_left, const msgs::Image& right,
                          double u_right, double v_right) {
  Triangulation out;
  const Vec3 ol = left.p_WC, orr = right.p_WC;
  const Vec3 dl = viewing_ray_W(left, u_left, v_left), dr = viewing_ray_W(right, u_right, v_right);
  const Vec3 w = ol - orr;
  const double a = dl.dot(dl), b = dl.dot(dr), c = dr.dot(dr), d = dl.dot(w), e = dr.dot(w);
  const double den = a * c - b * b;
  if (!(den > 1e-12)) return out;
  const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
  const Vec3 pl = ol + s * dl, pr = orr + t * dr;
  out.ok = s > 0 && t > 0;
  out.p_W = 0.5 * (pl + pr);
  out.ray_gap_m = (pl - pr).norm();
  out.depth_left_m = s;  // dl has z_C = 1
  return out;
}

}  // namespace periskin::plugins::vision
