#include "rs_symbol_grounding/mlesac.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace rs_symbol_grounding {

ScaledMlesac::Scale ScaledMlesac::scaleOfPoints() const {
  const auto& cloud = sac_model_->getInputCloud();
  const auto& indices = sac_model_->getIndices();
  Scale scale;
  scale.median_distance = computeMedianAbsoluteDeviation(cloud, indices, 1.0);
  Eigen::Vector4f low, high;
  getMinMax(cloud, indices, low, high);
  high -= low;
  scale.diagonal = std::sqrt(high.dot(high));
  return scale;
}

bool ScaledMlesac::computeModel(int /*debug_verbosity_level*/) {
  // pcl/sample_consensus/impl/mlesac.hpp (PCL 1.13), its names kept.
  iterations_ = 0;
  double d_best_penalty = std::numeric_limits<double>::max();
  double k = 1.0;
  const double log_probability = std::log(1.0 - probability_);
  const std::size_t indices_size = sac_model_->getIndices()->size();
  const double one_over_indices = 1.0 / static_cast<double>(indices_size);
  pcl::Indices selection;
  Eigen::VectorXf model_coefficients(sac_model_->getModelSize());
  const double sigma = threshold_ * scale_.median_distance;
  const double dist_scaling_factor = -1.0 / (2.0 * sigma * sigma);
  const double normalization_factor = 1.0 / (std::sqrt(2 * M_PI) * sigma);
  const double v = scale_.diagonal;
  const int iterations_em = getEMIterations();
  std::uint64_t skipped_count = 0;
  // Ten times an iteration limit as large as an int holds does not fit in an int.
  const std::uint64_t max_skip = 10 * static_cast<std::uint64_t>(std::max(max_iterations_, 0));
  model_.clear();
  exponentials_.resize(indices_size);
  inlier_probabilities_.resize(indices_size);
  while (iterations_ < k && skipped_count < max_skip) {
    sac_model_->getSamples(iterations_, selection);
    if (selection.empty()) break;
    if (!sac_model_->computeModelCoefficients(selection, model_coefficients)) {
      ++skipped_count;
      continue;
    }
    sac_model_->getDistancesToModel(model_coefficients, distances_);
    if (distances_.empty()) {
      ++skipped_count;
      continue;
    }
    for (std::size_t i = 0; i < indices_size; ++i)
      exponentials_[i] = std::exp(dist_scaling_factor * distances_[i] * distances_[i]);
    double gamma = 0.5;
    double p_outlier_prob = 0;
    for (int j = 0; j < iterations_em; ++j) {
      const double weighted_normalization_factor = gamma * normalization_factor;
      for (std::size_t i = 0; i < indices_size; ++i)
        inlier_probabilities_[i] = weighted_normalization_factor * exponentials_[i];
      p_outlier_prob = (1 - gamma) / v;
      gamma = 0;
      for (std::size_t i = 0; i < indices_size; ++i)
        gamma += inlier_probabilities_[i] / (inlier_probabilities_[i] + p_outlier_prob);
      gamma /= static_cast<double>(indices_size);
    }
    double d_cur_penalty = 0;
    for (std::size_t i = 0; i < indices_size; ++i)
      d_cur_penalty += std::log(inlier_probabilities_[i] + p_outlier_prob);
    d_cur_penalty = -d_cur_penalty;
    if (d_cur_penalty < d_best_penalty) {
      d_best_penalty = d_cur_penalty;
      model_ = selection;
      model_coefficients_ = model_coefficients;
      int n_inliers_count = 0;
      for (const double distance : distances_)
        if (distance <= 2 * sigma) n_inliers_count++;
      const double w = static_cast<double>(n_inliers_count) * one_over_indices;
      double p_outliers = 1.0 - std::pow(w, static_cast<double>(selection.size()));
      p_outliers = std::max(std::numeric_limits<double>::epsilon(), p_outliers);
      p_outliers = std::min(1.0 - std::numeric_limits<double>::epsilon(), p_outliers);
      k = log_probability / std::log(p_outliers);
    }
    ++iterations_;
    if (iterations_ > max_iterations_) break;
  }
  if (model_.empty()) return false;
  sac_model_->getDistancesToModel(model_coefficients_, distances_);
  const pcl::Indices& indices = *sac_model_->getIndices();
  if (distances_.size() != indices.size()) return false;
  inliers_.clear();
  for (std::size_t i = 0; i < distances_.size(); ++i)
    if (distances_[i] <= 2 * sigma) inliers_.push_back(indices[i]);
  return true;
}

void CylinderModel::getDistancesToModel(const Eigen::VectorXf& model_coefficients,
                                        std::vector<double>& distances) const {
  if (normal_distance_weight_ != 0.0) {
    Base::getDistancesToModel(model_coefficients, distances);
    return;
  }
  // pcl/sample_consensus/impl/sac_model_cylinder.hpp (PCL 1.13) without the angle.
  if (!isModelValid(model_coefficients)) {
    distances.clear();
    return;
  }
  distances.resize(indices_->size());
  for (std::size_t i = 0; i < indices_->size(); ++i) {
    const auto& p = (*input_)[(*indices_)[i]];
    const Eigen::Vector4f pt(p.x, p.y, p.z, 0.0f);
    distances[i] = std::abs(pointToLineDistance(pt, model_coefficients) - model_coefficients[6]);
  }
}

}  // namespace rs_symbol_grounding
