#include "rs_symbol_grounding/grid_growing.hpp"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace rs_symbol_grounding {

namespace {

// The bits of a non-negative float order as the float does.
std::uint32_t orderedBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace

void GridRegionGrowing::prepare(const Cloud& cloud, const Normals& normals, int half) {
  const int height = static_cast<int>(cloud.height);
  const std::size_t cells = static_cast<std::size_t>(cloud.width + 2 * half) * (height + 2 * half);
  GridPoint absent;
  absent.position.setConstant(std::numeric_limits<float>::infinity());
  // The padding stays absent from frame to frame; every cell inside is written below.
  if (half != half_ || static_cast<int>(cloud.width) != width_ || points_.size() != cells) {
    points_.assign(cells, absent);
    labels_.assign(cells, -2);
  }
  half_ = half;
  width_ = static_cast<int>(cloud.width);
  padded_width_ = width_ + 2 * half;
  seeds_.clear();
  // Region growing sees only points with a position and a normal.
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width_; ++col) {
      const int i = row * width_ + col;
      const int cell = (row + half) * padded_width_ + col + half;
      const auto& p = cloud[i];
      const auto& n = normals[i];
      if (!pcl::isFinite(p) || !std::isfinite(n.normal_x) || !std::isfinite(n.curvature)) {
        points_[cell].position = absent.position;
        labels_[cell] = -2;
        continue;
      }
      points_[cell] = {p.getVector3fMap(), n.getNormalVector3fMap(), n.curvature};
      labels_[cell] = -1;
      const float curvature = std::max(0.0f, n.curvature);
      seeds_.push_back(static_cast<std::uint64_t>(orderedBits(curvature)) << 32 |
                       static_cast<std::uint32_t>(cell));
    }
  }
  offsets_.clear();
  for (int dr = -half; dr <= half; ++dr)
    for (int dc = -half; dc <= half; ++dc) offsets_.push_back(dr * padded_width_ + dc);
  // Whole blocks of kBlock distances, the cells past the window's infinitely far.
  distances_.assign((offsets_.size() + kBlock - 1) / kBlock * kBlock,
                    std::numeric_limits<float>::infinity());
  queue_.reserve(seeds_.size());
}

int GridRegionGrowing::grow(int seed, int label, float cos_threshold, float curvature,
                            int neighbours) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t window = offsets_.size(), blocks = distances_.size();
  float* const distances = distances_.data();
  queue_.clear();
  queue_.push_back(seed);
  labels_[seed] = label;
  int size = 1;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int current = queue_[head];
    const GridPoint& point = points_[current];
    int finite = 0;
    for (std::size_t j = 0; j < window; ++j) {
      distances[j] = (points_[current + offsets_[j]].position - point.position).squaredNorm();
      finite += distances[j] < inf;
    }
    for (std::size_t j = 0; j < window; ++j) {
      const int cell = current + offsets_[j];
      if (labels_[cell] != -1) continue;
      const GridPoint& other = points_[cell];
      if (std::abs(point.normal.dot(other.normal)) < cos_threshold) continue;
      // One of the k nearest: fewer than k cells of the window are nearer.
      if (finite > neighbours) {
        const float d = distances[j];
        int nearer = 0;
        for (std::size_t m = 0; m < blocks; m += kBlock)
          for (std::size_t q = 0; q < kBlock; ++q) nearer += distances[m + q] < d;
        if (nearer >= neighbours) continue;
      }
      labels_[cell] = label;
      ++size;
      if (other.curvature <= curvature) queue_.push_back(cell);
    }
  }
  return size;
}

std::vector<pcl::PointIndices> GridRegionGrowing::segment(const Cloud& cloud,
                                                          const Normals& normals,
                                                          const SegmentationConfig& config,
                                                          int min_size, int max_size) {
  prepare(cloud, normals, std::max(1, config.window / 2));
  std::sort(seeds_.begin(), seeds_.end());
  const float cos_threshold =
      static_cast<float>(std::cos(config.smoothness_threshold_deg / 180.0 * M_PI));
  const float curvature = static_cast<float>(config.curvature_threshold);
  sizes_.clear();
  for (const auto seed : seeds_) {
    const int cell = static_cast<int>(seed & 0xffffffffu);
    if (labels_[cell] != -1) continue;
    const int label = static_cast<int>(sizes_.size());
    sizes_.push_back(grow(cell, label, cos_threshold, curvature, config.neighbours));
  }
  // The regions of a size within the limits, in the order grown, indices ascending.
  std::vector<int> region_of(sizes_.size(), -1);
  std::vector<pcl::PointIndices> regions;
  for (std::size_t label = 0; label < sizes_.size(); ++label) {
    if (sizes_[label] < min_size || sizes_[label] > max_size) continue;
    region_of[label] = static_cast<int>(regions.size());
    regions.emplace_back();
    regions.back().indices.reserve(sizes_[label]);
  }
  if (regions.empty()) return regions;
  const int height = static_cast<int>(cloud.height);
  for (int row = 0; row < height; ++row) {
    const int* labels = &labels_[(row + half_) * padded_width_ + half_];
    for (int col = 0; col < width_; ++col) {
      if (labels[col] < 0 || region_of[labels[col]] < 0) continue;
      regions[region_of[labels[col]]].indices.push_back(row * width_ + col);
    }
  }
  return regions;
}

}  // namespace rs_symbol_grounding
