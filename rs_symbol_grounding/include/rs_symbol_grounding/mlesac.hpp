// PCL's MLESAC with the work that does not change between its samples done once.
#pragma once

#include <pcl/point_types.h>
#include <pcl/sample_consensus/mlesac.h>
#include <pcl/sample_consensus/sac_model_cylinder.h>

#include <vector>

namespace rs_symbol_grounding {

// pcl::MaximumLikelihoodSampleConsensus::computeModel step for step: the same samples,
// penalties, stopping rule and inliers (points within 2 sigma, sigma = threshold times
// the median distance to the median point), bit for bit. Two things are done once instead
// of repeatedly: the exponentials of the EM estimate of the inlier share (PCL evaluates
// them in each of its 3 EM passes, though they do not depend on the share), and the
// surface's scale (the median distance and the bounding box's diagonal, which PCL
// computes for every model of the same points), which `setScale` gives.
class ScaledMlesac : public pcl::MaximumLikelihoodSampleConsensus<pcl::PointXYZRGB> {
 public:
  using Base = pcl::MaximumLikelihoodSampleConsensus<pcl::PointXYZRGB>;
  using Base::Base;

  // The median distance of the model's points to their median point, and the diagonal
  // of their bounding box: what computeModel needs of the points besides the model.
  struct Scale {
    double median_distance = 0.0;
    double diagonal = 0.0;
  };
  Scale scaleOfPoints() const;
  void setScale(const Scale& scale) { scale_ = scale; }

  bool computeModel(int debug_verbosity_level = 0) override;

 private:
  Scale scale_;
  std::vector<double> distances_, exponentials_, inlier_probabilities_;
};

// PCL's cylinder model. Its distance of a point is the weighted sum of the distance to
// the surface and the angle between the point's normal and the surface's; with the weight
// of the angle 0 (PCL's default, and the one used here) PCL still computes the angle (an
// acos per point and sample) and multiplies it by 0. This model leaves it out: the same
// distances, bit for bit; with another weight it is PCL's.
class CylinderModel : public pcl::SampleConsensusModelCylinder<pcl::PointXYZRGB, pcl::Normal> {
 public:
  using Base = pcl::SampleConsensusModelCylinder<pcl::PointXYZRGB, pcl::Normal>;
  using Base::Base;

  void getDistancesToModel(const Eigen::VectorXf& model_coefficients,
                           std::vector<double>& distances) const override;
};

}  // namespace rs_symbol_grounding
