#include "rs_symbol_grounding/features.hpp"

#include <pcl/common/centroid.h>
#include <pcl/features/normal_3d.h>
#include <pcl/sample_consensus/sac_model_line.h>
#include <pcl/sample_consensus/sac_model_plane.h>
#include <pcl/sample_consensus/sac_model_sphere.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>

#include "rs_symbol_grounding/mlesac.hpp"
#include "rs_symbol_grounding/validation.hpp"

namespace rs_symbol_grounding {

namespace {

using Point = pcl::PointXYZRGB;

// Every k-th index, so that at most `limit` points go into the model fits.
pcl::Indices evenSubsample(const pcl::Indices& indices, int limit) {
  if (limit <= 0 || static_cast<int>(indices.size()) <= limit) return indices;
  pcl::Indices picked;
  picked.reserve(limit);
  const double step = static_cast<double>(indices.size()) / limit;
  for (int i = 0; i < limit; ++i) picked.push_back(indices[static_cast<std::size_t>(i * step)]);
  return picked;
}

// 7.4.2 item 2: the share of points that MLESAC's best model of this kind explains.
double inlierRatio(const pcl::SampleConsensusModel<Point>::Ptr& model, double threshold,
                   int max_iterations, std::size_t points, const ScaledMlesac::Scale& scale) {
  ScaledMlesac mlesac(model, threshold);
  mlesac.setMaxIterations(max_iterations);
  mlesac.setScale(scale);
  if (!mlesac.computeModel()) return 0.0;
  pcl::Indices inliers;
  mlesac.getInliers(inliers);
  return static_cast<double>(inliers.size()) / static_cast<double>(points);
}

void modelRatios(const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
                 const pcl::Indices& points, const FeatureConfig& config, float* out) {
  // PCL seeds each model's and each MLESAC's generator with 12345: the same surface
  // gives the same ratios on every run.
  const std::size_t n = points.size();
  auto plane = std::make_shared<pcl::SampleConsensusModelPlane<Point>>(cloud, points);
  auto cylinder = std::make_shared<CylinderModel>(cloud, points);
  cylinder->setInputNormals(normals);
  cylinder->setRadiusLimits(config.min_radius, config.max_radius);
  auto sphere = std::make_shared<pcl::SampleConsensusModelSphere<Point>>(cloud, points);
  sphere->setRadiusLimits(config.min_radius, config.max_radius);
  auto line = std::make_shared<pcl::SampleConsensusModelLine<Point>>(cloud, points);
  // The four models see the same points: their scale is computed once.
  const auto scale = ScaledMlesac(plane).scaleOfPoints();
  const int iterations = config.max_iterations;
  out[0] = inlierRatio(plane, config.plane_threshold, iterations, n, scale);
  out[1] = inlierRatio(cylinder, config.cylinder_threshold, iterations, n, scale);
  out[2] = inlierRatio(sphere, config.sphere_threshold, iterations, n, scale);
  out[3] = inlierRatio(line, config.line_threshold, iterations, n, scale);
}

// 7.4.2 item 3: 4 bins per channel (0-63, 64-127, 128-191, 192-255), each summing to 1.
void colourHistograms(const Cloud& cloud, const pcl::Indices& points, float* out) {
  std::fill(out, out + 3 * kHistogramBins, 0.0f);
  for (const auto i : points) {
    const Point& p = cloud[i];
    out[0 * kHistogramBins + (p.r >> 6)] += 1.0f;
    out[1 * kHistogramBins + (p.g >> 6)] += 1.0f;
    out[2 * kHistogramBins + (p.b >> 6)] += 1.0f;
  }
  const float n = static_cast<float>(points.size());
  for (int k = 0; k < 3 * kHistogramBins; ++k) out[k] /= n;
}

// 7.4.2 item 4: centroid and the extents along the principal axes (PCA).
void metricFeatures(const Cloud& cloud, const pcl::Indices& points, const Eigen::Vector4f& centroid,
                    const Eigen::Matrix3f& covariance, float* out) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> pca(covariance);
  // Eigenvalues ascend: column 2 is the first principal axis.
  const Eigen::Matrix3f axes = pca.eigenvectors();
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f high = -low;
  for (const auto i : points) {
    const Eigen::Vector3f q = axes.transpose() * (cloud[i].getVector3fMap() - centroid.head<3>());
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  const Eigen::Vector3f extent = high - low;
  const float width = extent[2], height = extent[1], depth = extent[0];
  out[0] = centroid[0];
  out[1] = centroid[1];
  out[2] = centroid[2];
  out[3] = width * height;          // surface size
  out[4] = width * height * depth;  // cubic size
  out[5] = width;
  out[6] = height;
  out[7] = depth;
}

}  // namespace

FeatureVector surfaceFeatures(const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
                              const pcl::PointIndices& indices, const FeatureConfig& config) {
  const pcl::Indices& points = indices.indices;
  if (points.size() < 4)
    throw std::invalid_argument("a surface needs at least 4 points, not " +
                                std::to_string(points.size()));
  checkFeatures(config);
  checkSurface(*cloud, *normals, indices);
  FeatureVector f{};
  // 7.4.2 item 1: least-squares plane (the smallest eigenvector of the covariance)
  // and the curvature lambda0 / (lambda0 + lambda1 + lambda2).
  Eigen::Matrix3f covariance;
  Eigen::Vector4f centroid;
  pcl::computeMeanAndCovarianceMatrix(*cloud, points, covariance, centroid);
  Eigen::Vector4f plane;
  float curvature = 0.0f;
  pcl::solvePlaneParameters(covariance, centroid, plane, curvature);
  // The normal's sign is arbitrary: make it face the camera at the origin.
  pcl::flipNormalTowardsViewpoint(Point(centroid[0], centroid[1], centroid[2]), 0.0f, 0.0f, 0.0f,
                                  plane);
  f[0] = plane[0];
  f[1] = plane[1];
  f[2] = plane[2];
  f[3] = curvature;
  modelRatios(cloud, normals, evenSubsample(points, config.max_model_points), config, &f[4]);
  colourHistograms(*cloud, points, &f[8]);
  metricFeatures(*cloud, points, centroid, covariance, &f[20]);
  return f;
}

}  // namespace rs_symbol_grounding
