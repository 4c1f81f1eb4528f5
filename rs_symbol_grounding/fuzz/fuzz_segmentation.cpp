// Normals and region growing (estimateNormals, segmentSurfaces) on an organised cloud of
// any size whose points come straight from the bytes: NaN and infinite coordinates, points
// at the camera, duplicates, every neighbour search. std::invalid_argument is the core's
// answer to bad input; anything else is a finding.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "fuzz_input.hpp"
#include "rs_symbol_grounding/perception.hpp"
#include "rs_symbol_grounding/segmentation.hpp"

namespace sg = rs_symbol_grounding;
namespace fz = rs_symbol_grounding::fuzz;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sg::setPclMessages(false);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const int height = in.ConsumeIntegralInRange(1, 48);
  const int width = in.ConsumeIntegralInRange(1, 64);
  const bool organised = in.ConsumeIntegralInRange(0, 7) != 0;
  const sg::PerceptionConfig config = fz::pickConfig(in);
  const int stride = fz::pickInt(in, 2, 1, 6);
  sg::Intrinsics k;
  k.fx = fz::pickDouble(in, 570.3 * width / 320.0, -10.0, 2000.0);
  k.fy = fz::pickDouble(in, 570.3 * width / 320.0, -10.0, 2000.0);
  k.cx = fz::pickDouble(in, width - 0.5, -100.0, 200.0);
  k.cy = fz::pickDouble(in, height - 0.5, -100.0, 200.0);
  const float base = static_cast<float>(in.ConsumeBool() ? in.ConsumeFloatingPointInRange(0.3, 5.0)
                                                         : fz::pickDouble(in, 20.0, 0.0, 1e4));
  const std::vector<std::uint8_t> bytes = in.ConsumeRemainingBytes<std::uint8_t>();
  const auto byte = [&](std::size_t i) -> std::uint8_t {
    return bytes.empty() ? 200 : bytes[i % bytes.size()];
  };
  sg::Cloud::Ptr cloud(new sg::Cloud);
  cloud->resize(static_cast<std::size_t>(height) * width);
  cloud->width = organised ? width : height * width;
  cloud->height = organised ? height : 1;
  cloud->is_dense = false;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      auto& p = (*cloud)[i];
      p.z = fz::depthOf(byte(i), base);
      p.x = static_cast<float>((1.0 * stride * u - k.cx) * p.z / k.fx);
      p.y = static_cast<float>((1.0 * stride * v - k.cy) * p.z / k.fy);
      if (byte(i + 1) == 7) p.x = std::numeric_limits<float>::quiet_NaN();  // half a point
      p.r = p.g = p.b = byte(i + 2);
    }
  }
  try {
    sg::Normals::Ptr normals(new sg::Normals);
    if (organised) {
      sg::estimateNormals(cloud, config.segmentation, stride, *normals);
    } else {
      normals->resize(cloud->size());
      for (std::size_t i = 0; i < cloud->size(); ++i) {
        auto& n = (*normals)[i];
        n.normal_x = n.normal_y = 0.0f;
        n.normal_z = -1.0f;
        n.curvature = 0.01f * static_cast<float>(byte(i + 3) & 15);
      }
    }
    const auto regions = sg::segmentSurfaces(cloud, normals, config.segmentation, stride, k);
    for (const auto& region : regions)
      for (const auto i : region.indices)
        if (i < 0 || static_cast<std::size_t>(i) >= cloud->size()) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
