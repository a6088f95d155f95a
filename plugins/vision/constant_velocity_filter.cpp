#include "plugins/vision/constant_velocity_filter.h"

#include <opencv2/video/tracking.hpp>

namespace periskin::plugins::vision {

ConstantVelocityFilter::ConstantVelocityFilter(ConstantVelocityFilterParams params)
    : params_(params), kf_(std::make_unique<cv::KalmanFilter>(6, 3, 0, CV_64F)) {
  reset();
}

ConstantVelocityFilter::~ConstantVelocityFilter() = default;
ConstantVelocityFilter::ConstantVelocityFilter(ConstantVelocityFilter&&) noexcept = default;
ConstantVelocityFilter& ConstantVelocityFilter::operator=(ConstantVelocityFilter&&) noexcept = default;

void ConstantVelocityFilter::reset() {
  initialized_ = false;
  measurements_ = 0;
  kf_->measurementMatrix = cv::Mat::zeros(3, 6, CV_64F);
  for (int i = 0; i < 3; ++i) kf_->measurementMatrix.at<double>(i, i) = 1.0;
  const double r = params_.position_noise_m * params_.position_noise_m;
  kf_->measurementNoiseCov = cv::Mat::eye(3, 3, CV_64F) * r;
}

void ConstantVelocityFilter::set_dt(double dt) {
  cv::Mat F = cv::Mat::eye(6, 6, CV_64F);
  for (int i = 0; i < 3; ++i) F.at<double>(i, i + 3) = dt;
  kf_->transitionMatrix = F;
  const double q = params_.accel_noise_mps2 * params_.accel_noise_mps2;
  cv::Mat Q = cv::Mat::zeros(6, 6, CV_64F);
  for (int i = 0; i < 3; ++i) {
    Q.at<double>(i, i) = q * dt * dt * dt * dt / 4.0;
    Q.at<double>(i, i + 3) = Q.at<double>(i + 3, i) = q * dt * dt * dt / 2.0;
    Q.at<double>(i + 3, i + 3) = q * dt * dt;
  }
  kf_->processNoiseCov = Q;
}

void ConstantVelocityFilter::update(double t, const Vec3& p) {
  if (initialized_ && t - t_ > params_.max_gap_s) reset();
  if (!initialized_) {
    kf_->statePost = cv::Mat::zeros(6, 1, CV_64F);
    for (int i = 0; i < 3; ++i) kf_->statePost.at<double>(i) = p[i];
    cv::Mat P = cv::Mat::zeros(6, 6, CV_64F);
    const double r = params_.position_noise_m * params_.position_noise_m;
    const double v = params_.initial_velocity_sd_mps * params_.initial_velocity_sd_mps;
    for (int i = 0; i < 3; ++i) {
      P.at<double>(i, i) = r;
      P.at<double>(i + 3, i + 3) = v;
    }
    kf_->errorCovPost = P;
    initialized_ = true;
    measurements_ = 1;
    t_ = t;
    return;
  }
  set_dt(std::max(0.0, t - t_));
  kf_->predict();
  cv::Mat z(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) z.at<double>(i) = p[i];
  kf_->correct(z);
  t_ = t;
  ++measurements_;
}

Vec3 ConstantVelocityFilter::position() const {
  const cv::Mat& s = kf_->statePost;
  return Vec3(s.at<double>(0), s.at<double>(1), s.at<double>(2));
}

Vec3 ConstantVelocityFilter::velocity() const {
  const cv::Mat& s = kf_->statePost;
  return Vec3(s.at<double>(3), s.at<double>(4), s.at<double>(5));
}

}  // namespace periskin::plugins::vision
