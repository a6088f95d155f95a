// ConstantVelocityFilter: a Kalman filter (cv::KalmanFilter, double precision) on the state
// [p, v] of a point (m, m/s) in one fixed frame (the vision plugins use the robot root frame
// R), constant-velocity model with white-noise acceleration.
//
// Model per axis, over dt between measurements: p' = p + v dt, v' = v; process noise from a
// white acceleration of standard deviation accel_noise_mps2 (Q = s_a^2 [dt^4/4 dt^3/2;
// dt^3/2 dt^2]); measurement = p with standard deviation position_noise_m per axis. The
// first measurement initialises p (velocity 0, sd initial_velocity_sd_mps); a measurement
// more than max_gap_s after the last one restarts the filter.
#pragma once

#include <memory>

#include "engine/core/frames.h"

namespace cv {
class KalmanFilter;
}

namespace periskin::plugins::vision {

struct ConstantVelocityFilterParams {
  double accel_noise_mps2 = 0.1;
  double position_noise_m = 0.002;
  double initial_velocity_sd_mps = 0.5;
  double max_gap_s = 0.5;
};

class ConstantVelocityFilter {
 public:
  explicit ConstantVelocityFilter(ConstantVelocityFilterParams params = {});
  ~ConstantVelocityFilter();
  ConstantVelocityFilter(ConstantVelocityFilter&&) noexcept;
  ConstantVelocityFilter& operator=(ConstantVelocityFilter&&) noexcept;

  /// Forgets the track.
  void reset();
  /// Predicts to time t (s) and corrects with the measured position p.
  void update(double t, const Vec3& p);
  bool initialized() const { return initialized_; }
  /// Measurements since the last (re)start.
  int measurements() const { return measurements_; }
  /// Time of the last measurement, s.
  double time() const { return t_; }
  Vec3 position() const;
  Vec3 velocity() const;
  /// The state predicted to time t (no correction): p + v (t - time()).
  Vec3 position_at(double t) const { return position() + (t - t_) * velocity(); }

 private:
  void set_dt(double dt);

  ConstantVelocityFilterParams params_;
  std::unique_ptr<cv::KalmanFilter> kf_;
  bool initialized_ = false;
  int measurements_ = 0;
  double t_ = 0.0;
};

}  // namespace periskin::plugins::vision
