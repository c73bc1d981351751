#pragma once
// A pinhole depth camera rendered with Embree 16-wide ray packets (one
// rtcIntersect16 per 4x4 pixel tile).
//
// Frames:
// - Camera (optical) frame C: z forward along the optical axis, x right, y down
//   in the image. Pixel (u, v) (column u, row v, origin top-left) looks along
//     d_C = ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1),  cx = width / 2, cy = height / 2.
// - Body frame B: x forward, y left, z up. The default mount T_B_C
//   (kOpticalInBody) looks along body x with image "up" = body z:
//     x_C = -y_B, y_C = -z_B, z_C = x_B.
// - A pose T_W_C maps camera coordinates to world: p_W = R_W_C p_C + t_W_C.
//
// Depth: z-depth (the p_C.z of the surface point, not the range along the
// ray), in metres, float. Invalid pixels (no surface within max_range, or a
// surface nearer than min_range) are 0; dropouts of a noisy sensor are kDropout. A pixel in row v,
// column u is depth[v * width + u].

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "fpx/geometry/se3.hpp"
#include "fpx/render/scene.hpp"

namespace fpx::render {

/// Rotation of the optical frame in the body frame (columns: x_C, y_C, z_C in B).
geometry::SE3 optical_in_body();

struct DepthCameraConfig {
  int width = 640;   ///< [px]
  int height = 480;  ///< [px]
  double horizontal_fov_rad =
      1.5707963267948966;                 ///< [rad] (90 deg); used unless focal_length_px is set
  std::optional<double> focal_length_px;  ///< fx = fy [px]; overrides horizontal_fov_rad when set
  double min_range_m = 0.1;  ///< z-depth below this is invalid (too close to measure) [m]
  double max_range_m = 5.0;  ///< z-depth above this is invalid (no return) [m]
  /// Axial depth noise z' = z + N(0, sigma^2), the model Nguyen et al. (2012)
  /// fitted to the Kinect (structured light; stereo grows with z^2 as well):
  ///   sigma = noise_stddev_m + noise_stddev_per_m2 (z - noise_z0_m)^2
  ///         + noise_angle_m / sqrt(z) * theta^2 / (pi/2 - theta)^2,
  /// theta the angle between the ray and the surface normal. Their fit:
  /// 0.0012 m, 0.0019 1/m, 0.4 m, 0.0001 m^1.5.
  double noise_stddev_m = 0.0;       ///< [m]
  double noise_stddev_per_m2 = 0.0;  ///< [1/m]
  double noise_z0_m = 0.0;           ///< [m]
  double noise_angle_m = 0.0;        ///< [m^1.5]
  /// Dropouts (no return): none below dropout_angle_start_rad of incidence,
  /// all beyond dropout_angle_full_rad, linear in between; and beyond
  /// dropout_range_start_m a share rising linearly to 1 at max_range_m.
  double dropout_angle_start_rad = 1.5707963267948966;  ///< [rad] (90 deg: off)
  double dropout_angle_full_rad = 1.5707963267948966;   ///< [rad]
  double dropout_range_start_m = 1e9;                   ///< [m] (off)
  geometry::SE3 T_B_C = optical_in_body();              ///< camera mount in the body frame [m]
};

/// A pixel the sensor gave no value for although a surface is in range
/// (grazing angle, far, or its noisy value left the range): unlike 0 (nothing
/// within range) it says nothing about free space either.
inline constexpr float kDropout = -1.0f;

struct DepthImage {
  int width = 0;             ///< [px]
  int height = 0;            ///< [px]
  std::vector<float> depth;  ///< z-depth [m], row-major, 0 = no return, kDropout = no value

  float at(int u, int v) const {
    return depth[std::size_t(v) * std::size_t(width) + std::size_t(u)];
  }
  std::size_t valid_count() const;
};

class DepthCamera {
 public:
  /// Throws std::invalid_argument for a non-positive size, a field of view
  /// outside (0, pi), a non-positive focal length or min_range >= max_range.
  explicit DepthCamera(const DepthCameraConfig& config = {});

  const DepthCameraConfig& config() const { return config_; }
  double fx() const { return fx_; }  ///< [px]
  double fy() const { return fy_; }  ///< [px]
  double cx() const { return cx_; }  ///< [px]
  double cy() const { return cy_; }  ///< [px]

  /// Noise-free depth image from camera pose T_W_C.
  DepthImage render(const Scene& scene, const geometry::SE3& T_W_C) const;
  /// Depth image with the configured noise and dropouts drawn from `rng`,
  /// pixel by pixel in row-major order (the same seed gives the same image).
  /// A noisy value that leaves [min_range, max_range] becomes invalid.
  DepthImage render(const Scene& scene, const geometry::SE3& T_W_C, std::mt19937_64& rng) const;
  /// True when the configuration has any noise or dropout.
  bool noisy() const;
  /// The axial noise std at z-depth `z` [m] and incidence angle `theta` [rad].
  double noise_sigma(double z, double theta) const;
  /// The probability that a pixel at z-depth `z` and incidence `theta` has no return.
  double dropout_probability(double z, double theta) const;
  /// Render from a body pose: T_W_C = T_W_B * config.T_B_C.
  DepthImage render_from_body(const Scene& scene, const geometry::SE3& T_W_B) const;

  /// Valid pixels as 3D points in the camera frame, every `stride`-th pixel in
  /// u and v (stride >= 1): p_C = z * d_C.
  std::vector<Eigen::Vector3f> to_points(const DepthImage& image, int stride = 1) const;
  /// The same points in the world frame: p_W = T_W_C p_C.
  std::vector<Eigen::Vector3f> to_points(const DepthImage& image, const geometry::SE3& T_W_C,
                                         int stride = 1) const;

  /// The (unnormalized, z = 1) direction d_C of the centre of pixel (u, v).
  Eigen::Vector3f pixel_direction(int u, int v) const;

 private:
  // Renders the image; with `cos_incidence` also |cos| of each hit's incidence angle.
  DepthImage render_impl(const Scene& scene, const geometry::SE3& T_W_C,
                         std::vector<float>* cos_incidence) const;

  DepthCameraConfig config_;
  double fx_ = 0.0, fy_ = 0.0, cx_ = 0.0, cy_ = 0.0;
};

}  // namespace fpx::render
