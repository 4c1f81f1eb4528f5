// The labelled recordings' reader (loadLabelledPcd, what _core._load_labelled_pcd and the
// real-depth evaluation call): any bytes as a file, headers near a real one with any field
// changed, ASCII and binary bodies shorter or longer than the header says.
// std::invalid_argument is the reader's answer to a bad file; anything else (a crash, a
// sanitizer report, another exception, a timeout) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz_input.hpp"
#include "rs_symbol_grounding/labelled_pcd.hpp"
#include "rs_symbol_grounding/perception.hpp"

namespace sg = rs_symbol_grounding;

namespace {

std::string path() {
  static const std::string p = "/tmp/fuzz_labelled_pcd." + std::to_string(getpid()) + ".pcd";
  return p;
}

// A header like the recordings' (x y z rgba label), each line possibly replaced by bytes.
std::string header(FuzzedDataProvider& in, int width, int height, bool binary) {
  const std::string lines[] = {
      "# .PCD v0.7 - Point Cloud Data file format",
      "VERSION 0.7",
      "FIELDS x y z rgba label",
      "SIZE 4 4 4 4 4",
      "TYPE F F F U U",
      "COUNT 1 1 1 1 1",
      "WIDTH " + std::to_string(width),
      "HEIGHT " + std::to_string(height),
      "VIEWPOINT 0 0 0 1 0 0 0",
      "POINTS " + std::to_string(static_cast<long>(width) * height),
      binary ? "DATA binary" : "DATA ascii",
  };
  std::string text;
  for (const auto& line : lines)
    text +=
        (in.ConsumeIntegralInRange(0, 15) == 0 ? in.ConsumeRandomLengthString(40) : line) + "\n";
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sg::setPclMessages(false);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  std::string text;
  if (in.ConsumeIntegralInRange(0, 7) == 0) {
    text = in.ConsumeRemainingBytesAsString();  // any bytes at all
  } else {
    const int width = in.ConsumeIntegralInRange(-2, 40);
    const int height = in.ConsumeIntegralInRange(-2, 30);
    const bool binary = in.ConsumeBool();
    text = header(in, width, height, binary);
    text += in.ConsumeRemainingBytesAsString();  // the body, of whatever length
  }
  {
    std::ofstream file(path(), std::ios::binary | std::ios::trunc);
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  try {
    const auto cloud = sg::loadLabelledPcd(path());
    if (cloud->empty()) __builtin_trap();  // refused, never returned empty
    if (cloud->points.size() != static_cast<std::size_t>(cloud->width) * cloud->height)
      __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  std::remove(path().c_str());
  return 0;
}
