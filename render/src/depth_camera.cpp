// Depth rendering with rtcIntersect16 over 4x4 pixel tiles, noise, and
// back-projection to point clouds.

#include "fpx/render/depth_camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "fpx/geometry/portable_random.hpp"
#include "scene_impl.hpp"

namespace fpx::render {

geometry::SE3 optical_in_body() {
  // Columns are the optical axes expressed in the body frame:
  // x_C (right) = -y_B, y_C (down) = -z_B, z_C (forward) = x_B.
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return geometry::SE3(r, Eigen::Vector3d::Zero());
}

std::size_t DepthImage::valid_count() const {
  return std::size_t(std::count_if(depth.begin(), depth.end(), [](float z) { return z > 0.0f; }));
}

DepthCamera::DepthCamera(const DepthCameraConfig& config) : config_(config) {
  if (config.width <= 0 || config.height <= 0)
    throw std::invalid_argument("DepthCamera: width and height must be positive");
  if (config.focal_length_px) {
    if (!(*config.focal_length_px > 0.0))
      throw std::invalid_argument("DepthCamera: focal length must be positive");
    fx_ = *config.focal_length_px;
  } else {
    if (!(config.horizontal_fov_rad > 0.0 && config.horizontal_fov_rad < M_PI))
      throw std::invalid_argument("DepthCamera: horizontal field of view must be in (0, pi)");
    // The image half-width subtends half the field of view: fx = (w / 2) / tan(fov / 2).
    fx_ = 0.5 * config.width / std::tan(0.5 * config.horizontal_fov_rad);
  }
  fy_ = fx_;
  cx_ = 0.5 * config.width;
  cy_ = 0.5 * config.height;
  if (!(config.min_range_m >= 0.0 && config.min_range_m < config.max_range_m))
    throw std::invalid_argument("DepthCamera: need 0 <= min_range < max_range");
  if (!(config.noise_stddev_m >= 0.0 && config.noise_stddev_per_m2 >= 0.0 &&
        config.noise_angle_m >= 0.0 && config.noise_z0_m >= 0.0))
    throw std::invalid_argument("DepthCamera: noise standard deviations must be >= 0");
  if (!(config.dropout_angle_start_rad >= 0.0 &&
        config.dropout_angle_full_rad >= config.dropout_angle_start_rad &&
        config.dropout_angle_full_rad <= 0.5 * M_PI + 1e-12 && config.dropout_range_start_m > 0.0))
    throw std::invalid_argument(
        "DepthCamera: need 0 <= dropout_angle_start <= dropout_angle_full <= pi/2 and "
        "dropout_range_start > 0");
}

bool DepthCamera::noisy() const {
  const DepthCameraConfig& c = config_;
  return c.noise_stddev_m > 0.0 || c.noise_stddev_per_m2 > 0.0 || c.noise_angle_m > 0.0 ||
         c.dropout_angle_start_rad < 0.5 * M_PI || c.dropout_range_start_m < c.max_range_m;
}

double DepthCamera::noise_sigma(double z, double theta) const {
  const DepthCameraConfig& c = config_;
  const double dz = z - c.noise_z0_m;
  double sigma = c.noise_stddev_m + c.noise_stddev_per_m2 * dz * dz;
  if (c.noise_angle_m > 0.0 && z > 0.0) {
    // Nguyen's incidence term, capped at 89 deg where it would diverge.
    const double t = std::min(theta, 89.0 * M_PI / 180.0);
    const double r = t / (0.5 * M_PI - t);
    sigma += c.noise_angle_m / std::sqrt(z) * r * r;
  }
  return sigma;
}

double DepthCamera::dropout_probability(double z, double theta) const {
  const DepthCameraConfig& c = config_;
  double p_angle = 0.0;
  if (theta >= c.dropout_angle_full_rad)
    p_angle = 1.0;
  else if (theta > c.dropout_angle_start_rad)
    p_angle = (theta - c.dropout_angle_start_rad) /
              (c.dropout_angle_full_rad - c.dropout_angle_start_rad);
  double p_range = 0.0;
  if (z > c.dropout_range_start_m && c.max_range_m > c.dropout_range_start_m)
    p_range =
        std::min(1.0, (z - c.dropout_range_start_m) / (c.max_range_m - c.dropout_range_start_m));
  // Independent causes: p = 1 - (1 - p_angle)(1 - p_range).
  return 1.0 - (1.0 - p_angle) * (1.0 - p_range);
}

Eigen::Vector3f DepthCamera::pixel_direction(int u, int v) const {
  return {float((u + 0.5 - cx_) / fx_), float((v + 0.5 - cy_) / fy_), 1.0f};
}

DepthImage DepthCamera::render(const Scene& scene, const geometry::SE3& T_W_C) const {
  return render_impl(scene, T_W_C, nullptr);
}

DepthImage DepthCamera::render_impl(const Scene& scene, const geometry::SE3& T_W_C,
                                    std::vector<float>* cos_incidence) const {
  const int w = config_.width, h = config_.height;
  DepthImage image{w, h, std::vector<float>(std::size_t(w) * std::size_t(h), 0.0f)};
  if (cos_incidence) cos_incidence->assign(image.depth.size(), 1.0f);
  const Scene::Impl& impl = scene.impl();

  const Eigen::Matrix3f R = T_W_C.rotation_matrix().cast<float>();
  const Eigen::Vector3f o = T_W_C.translation.cast<float>();
  // Per-column and per-row camera-frame direction components.
  std::vector<float> xs(static_cast<std::size_t>(w)), ys(static_cast<std::size_t>(h));
  for (int u = 0; u < w; ++u) xs[std::size_t(u)] = float((u + 0.5 - cx_) / fx_);
  for (int v = 0; v < h; ++v) ys[std::size_t(v)] = float((v + 0.5 - cy_) / fy_);

  // The direction d_W = R d_C has camera z-component 1, so the ray parameter t
  // at the hit is the z-depth itself and tfar = max_range cuts exactly at the
  // maximum z-depth. tnear = 0: a surface nearer than min_range still blocks
  // the view (and gives an invalid pixel), as on a real sensor.
  const float t_far = float(config_.max_range_m);
  const float z_min = float(config_.min_range_m);
  RTCIntersectContext context = make_context(true);
  alignas(64) RTCRayHit16 packet;
  alignas(64) std::array<int, 16> valid;
  alignas(64) std::array<float, 16> px, py;  // camera-frame x, y of the tile's lanes
  const float r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2);
  const float r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2);
  const float r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
  // Lane j of a tile is pixel (u0 + j % 4, v0 + j / 4). The loops below are
  // plain fixed-length array loops so that the compiler vectorizes them; the
  // scalar per-lane version cost a quarter of the render time.
  for (int v0 = 0; v0 < h; v0 += 4)
    for (int u0 = 0; u0 < w; u0 += 4) {
      for (int j = 0; j < 16; ++j) {
        const int u = std::min(u0 + (j & 3), w - 1), v = std::min(v0 + (j >> 2), h - 1);
        valid[std::size_t(j)] = (u0 + (j & 3) < w && v0 + (j >> 2) < h) ? -1 : 0;
        px[std::size_t(j)] = xs[std::size_t(u)];
        py[std::size_t(j)] = ys[std::size_t(v)];
      }
      for (int j = 0; j < 16; ++j) {
        // d_W = R (x, y, 1)^T
        const float x = px[std::size_t(j)], y = py[std::size_t(j)];
        packet.ray.dir_x[j] = r00 * x + r01 * y + r02;
        packet.ray.dir_y[j] = r10 * x + r11 * y + r12;
        packet.ray.dir_z[j] = r20 * x + r21 * y + r22;
      }
      for (int j = 0; j < 16; ++j) {
        packet.ray.org_x[j] = o.x();
        packet.ray.org_y[j] = o.y();
        packet.ray.org_z[j] = o.z();
        packet.ray.tnear[j] = 0.0f;
        packet.ray.time[j] = 0.0f;
        packet.ray.tfar[j] = t_far;
        packet.ray.mask[j] = 0xFFFFFFFFu;
        packet.ray.id[j] = unsigned(j);
        packet.ray.flags[j] = 0;
        packet.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid.data(), impl.scene, &context, &packet);
      for (int j = 0; j < 16; ++j) {
        const int u = u0 + (j & 3), v = v0 + (j >> 2);
        if (u >= w || v >= h || packet.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) continue;
        const float z = packet.ray.tfar[j];
        const std::size_t pixel = std::size_t(v) * std::size_t(w) + std::size_t(u);
        if (z >= z_min) image.depth[pixel] = z;
        if (cos_incidence) {
          // |cos theta| = |n . d| / (|n| |d|), n the geometric normal of the hit.
          const float nx = packet.hit.Ng_x[j], ny = packet.hit.Ng_y[j], nz = packet.hit.Ng_z[j];
          const float dx = packet.ray.dir_x[j], dy = packet.ray.dir_y[j], dz = packet.ray.dir_z[j];
          const float nn = std::sqrt((nx * nx + ny * ny + nz * nz) * (dx * dx + dy * dy + dz * dz));
          (*cos_incidence)[pixel] = nn > 0.0f ? std::abs(nx * dx + ny * dy + nz * dz) / nn : 1.0f;
        }
      }
    }
  return image;
}

DepthImage DepthCamera::render(const Scene& scene, const geometry::SE3& T_W_C,
                               std::mt19937_64& rng) const {
  if (!noisy()) return render(scene, T_W_C);
  std::vector<float> cos_incidence;
  DepthImage image = render_impl(scene, T_W_C, &cos_incidence);
  const bool dropouts = config_.dropout_angle_start_rad < 0.5 * M_PI ||
                        config_.dropout_range_start_m < config_.max_range_m;
  for (std::size_t k = 0; k < image.depth.size(); ++k) {
    float& z = image.depth[k];
    if (z <= 0.0f) continue;
    const double theta = std::acos(std::min(1.0f, cos_incidence[k]));
    if (dropouts && geometry::uniform01(rng) < dropout_probability(z, theta)) {
      z = kDropout;
      continue;
    }
    const double noisy = z + noise_sigma(z, theta) * geometry::normal01(rng);
    z = (noisy >= config_.min_range_m && noisy <= config_.max_range_m) ? float(noisy) : kDropout;
  }
  return image;
}

DepthImage DepthCamera::render_from_body(const Scene& scene, const geometry::SE3& T_W_B) const {
  return render(scene, T_W_B * config_.T_B_C);
}

std::vector<Eigen::Vector3f> DepthCamera::to_points(const DepthImage& image, int stride) const {
  if (stride < 1) throw std::invalid_argument("DepthCamera::to_points: stride must be >= 1");
  if (image.width != config_.width || image.height != config_.height ||
      image.depth.size() != std::size_t(image.width) * std::size_t(image.height))
    throw std::invalid_argument("DepthCamera::to_points: image size does not match the camera");
  std::vector<Eigen::Vector3f> points;
  for (int v = 0; v < image.height; v += stride)
    for (int u = 0; u < image.width; u += stride) {
      const float z = image.at(u, v);
      if (z > 0.0f) points.push_back(z * pixel_direction(u, v));
    }
  return points;
}

std::vector<Eigen::Vector3f> DepthCamera::to_points(const DepthImage& image,
                                                    const geometry::SE3& T_W_C, int stride) const {
  std::vector<Eigen::Vector3f> points = to_points(image, stride);
  const Eigen::Matrix3f R = T_W_C.rotation_matrix().cast<float>();
  const Eigen::Vector3f t = T_W_C.translation.cast<float>();
  for (Eigen::Vector3f& p : points) p = R * p + t;
  return points;
}

}  // namespace fpx::render
