#include "rs_symbol_grounding/labelled_pcd.hpp"

#include <pcl/io/pcd_io.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace rs_symbol_grounding {

namespace {

// PCL's reader trusts a header it cannot parse (text that is no PCD file can crash it):
// the header's DATA line must come within its first lines, after FIELDS, WIDTH and POINTS.
bool hasPcdHeader(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  int seen = 0;
  for (int n = 0; n < 64 && std::getline(file, line); ++n) {
    if (line.rfind("FIELDS", 0) == 0 || line.rfind("WIDTH", 0) == 0 || line.rfind("POINTS", 0) == 0)
      ++seen;
    if (line.rfind("DATA ", 0) == 0) return seen == 3;
  }
  return false;
}

}  // namespace

LabelledCloud::Ptr loadLabelledPcd(const std::string& path) {
  if (!hasPcdHeader(path))
    throw std::invalid_argument(path + ": not a PCD file (no FIELDS, WIDTH, POINTS and DATA)");
  auto cloud = LabelledCloud::Ptr(new LabelledCloud);
  pcl::PCDReader reader;
  if (reader.read(path, *cloud) != 0)
    throw std::invalid_argument(path + ": not a readable PCD file");
  if (cloud->empty()) throw std::invalid_argument(path + ": a cloud without points");
  return cloud;
}

}  // namespace rs_symbol_grounding
