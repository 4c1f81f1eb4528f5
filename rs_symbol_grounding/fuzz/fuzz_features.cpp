// The 28 features of one surface (surfaceFeatures: PCA, the four MLESAC fits, histograms)
// on points straight from the bytes: collinear, coincident, NaN-free or not, with any
// normals, repeated or out-of-order indices, and any model settings. std::invalid_argument
// is the core's answer to bad input; anything else is a finding.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "fuzz_input.hpp"
#include "rs_symbol_grounding/features.hpp"
#include "rs_symbol_grounding/perception.hpp"

namespace sg = rs_symbol_grounding;
namespace fz = rs_symbol_grounding::fuzz;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sg::setPclMessages(false);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const sg::FeatureConfig config = fz::pickConfig(in).features;
  const int points = in.ConsumeIntegralInRange(0, 400);
  const int surface = in.ConsumeIntegralInRange(0, points + 8);
  const int shape = in.ConsumeIntegralInRange(0, 3);  // noise, plane, line, one point
  const float scale = static_cast<float>(fz::pickDouble(in, 0.1, 1e-6, 10.0));
  const std::vector<std::uint8_t> bytes = in.ConsumeRemainingBytes<std::uint8_t>();
  const auto byte = [&](std::size_t i) -> float {
    return bytes.empty() ? 0.5f : static_cast<float>(bytes[i % bytes.size()]) / 255.0f;
  };
  sg::Cloud::Ptr cloud(new sg::Cloud);
  sg::Normals::Ptr normals(new sg::Normals);
  cloud->resize(points);
  normals->resize(points);
  for (int i = 0; i < points; ++i) {
    auto& p = (*cloud)[i];
    const float a = byte(3 * i), b = byte(3 * i + 1), c = byte(3 * i + 2);
    p.x = scale * (shape == 3 ? 0.0f : a);
    p.y = scale * (shape >= 2 ? 0.0f : b);
    p.z = 1.0f + scale * (shape >= 1 ? 0.0f : c);
    p.r = static_cast<std::uint8_t>(255 * a);
    p.g = static_cast<std::uint8_t>(255 * b);
    p.b = static_cast<std::uint8_t>(255 * c);
    auto& n = (*normals)[i];
    n.normal_x = a - 0.5f;
    n.normal_y = b - 0.5f;
    n.normal_z = -1.0f;
    if (bytes.size() > 4 && bytes[i % bytes.size()] == 0) n.normal_x = NAN;
  }
  pcl::PointIndices indices;
  for (int i = 0; i < surface; ++i)
    indices.indices.push_back(points > 0 ? static_cast<int>(byte(i + 5) * 255) % points : 0);
  if (points == 0) indices.indices.clear();
  try {
    const sg::FeatureVector f = sg::surfaceFeatures(cloud, normals, indices, config);
    // The ratios and the histograms are shares.
    for (int k = 4; k < 20; ++k)
      if (!(f[k] >= 0.0f && f[k] <= 1.0f + 1e-5f)) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
