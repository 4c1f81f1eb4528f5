// Organised clouds with a label per point from PCD files (PCL's segmentation benchmarks:
// fields x y z rgb(a) label, any of PCL's encodings), for evaluating the object stage.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace rs_symbol_grounding {

using LabelledCloud = pcl::PointCloud<pcl::PointXYZRGBL>;

// Throws std::invalid_argument naming the file when it cannot be read or holds no point; an
// unorganised cloud is returned as it is (height 1).
LabelledCloud::Ptr loadLabelledPcd(const std::string& path);

}  // namespace rs_symbol_grounding
