// The whole pipeline (perceiveSurfaces, what _core._perceive calls), with either surface
// stage (the simulator's region growing, or the object stage for real depth): depth and
// colour of any size (empty, one row or column, smaller than the normal window), NaN and infinity
// patterns, any intrinsics, settings and camera pose. std::invalid_argument is the core's
// answer to bad input; anything else (a crash, a sanitizer report, another exception, a
// timeout) is a finding.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "fuzz_input.hpp"
#include "rs_symbol_grounding/perception.hpp"

namespace sg = rs_symbol_grounding;
namespace fz = rs_symbol_grounding::fuzz;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sg::setPclMessages(false);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const int height = in.ConsumeIntegralInRange(0, 72);
  const int width = in.ConsumeIntegralInRange(0, 96);
  sg::PerceptionConfig config = fz::pickConfig(in);
  fz::pickObjects(in, config.objects);
  const sg::CameraPose pose = fz::pickPose(in, config.filter);
  sg::Intrinsics k;
  k.fx = fz::pickDouble(in, 570.3 * width / 640.0, -10.0, 2000.0);
  k.fy = fz::pickDouble(in, 570.3 * width / 640.0, -10.0, 2000.0);
  k.cx = fz::pickDouble(in, (width - 1) / 2.0, -100.0, 200.0);
  k.cy = fz::pickDouble(in, (height - 1) / 2.0, -100.0, 200.0);
  // Colour of another size or channel count, now and then.
  const bool other_colour = in.ConsumeIntegralInRange(0, 15) == 0;
  const int rgb_height = other_colour ? in.ConsumeIntegralInRange(0, 72) : height;
  const int rgb_width = other_colour ? in.ConsumeIntegralInRange(0, 96) : width;
  const int channels = other_colour ? in.ConsumeIntegralInRange(0, 4) : 3;
  const int depth_channels = in.ConsumeIntegralInRange(0, 31) == 0 ? 2 : 1;
  // Depth: a tilted plane, with holes and steps where the bytes say.
  const int mode = in.ConsumeIntegralInRange(0, 3);
  const float base = static_cast<float>(in.ConsumeBool() ? in.ConsumeFloatingPointInRange(0.3, 5.0)
                                                         : fz::pickDouble(in, 20.0, 0.0, 1e4));
  const float slope_u = static_cast<float>(in.ConsumeFloatingPointInRange(-0.05, 0.05));
  const float slope_v = static_cast<float>(in.ConsumeFloatingPointInRange(-0.05, 0.05));
  const std::vector<std::uint8_t> bytes = in.ConsumeRemainingBytes<std::uint8_t>();
  const auto byte = [&](std::size_t i) -> std::uint8_t {
    return bytes.empty() ? 200 : bytes[i % bytes.size()];
  };
  std::vector<float> depth(static_cast<std::size_t>(height) * width * depth_channels);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      const float plane = base + slope_u * u + slope_v * v;
      float z = plane;
      if (mode == 1) z = fz::depthOf(byte(i), base);
      if (mode == 2 && byte(i) < 96) z = fz::depthOf(byte(i), base);
      if (mode == 3) z = fz::depthOf(byte(0), base);
      depth[i * depth_channels] = z;
    }
  }
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(rgb_height) * rgb_width *
                                std::max(channels, 1));
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = byte(i * 7 + 3);
  const sg::ImageView<float> depth_view{depth.empty() ? nullptr : depth.data(), height, width,
                                        depth_channels};
  const sg::ImageView<std::uint8_t> rgb_view{rgb.empty() ? nullptr : rgb.data(), rgb_height,
                                             rgb_width, channels};
  try {
    const auto surfaces = sg::perceiveSurfaces(depth_view, rgb_view, k, config, pose);
    // Every pixel a surface names is inside the image.
    for (const auto& surface : surfaces)
      for (const int pixel : surface.pixels)
        if (pixel < 0 || pixel >= height * width) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
