// ScaledMlesac and CylinderModel against PCL's MLESAC and cylinder: the same, bit for bit.
#include <gtest/gtest.h>
#include <pcl/features/normal_3d.h>
#include <pcl/sample_consensus/sac_model_cylinder.h>
#include <pcl/sample_consensus/sac_model_line.h>
#include <pcl/sample_consensus/sac_model_plane.h>
#include <pcl/sample_consensus/sac_model_sphere.h>

#include <cmath>
#include <memory>
#include <random>
#include <type_traits>

#include "rs_symbol_grounding/mlesac.hpp"

namespace {

using Point = pcl::PointXYZRGB;
using Model = pcl::SampleConsensusModel<Point>::Ptr;

// 200 points of a sphere cap (radius 0.2 m, 2 m away) with 5 mm noise and 20 outliers,
// with their true normals.
struct Surface {
  pcl::PointCloud<Point>::Ptr cloud{new pcl::PointCloud<Point>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
  pcl::Indices indices;
};

Surface sphereCap() {
  Surface s;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> angle(-1.0f, 1.0f), outlier(-0.3f, 0.3f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  for (int i = 0; i < 200; ++i) {
    const float a = angle(random), b = angle(random);
    Eigen::Vector3f n(std::sin(a) * std::cos(b), std::sin(b), -std::cos(a) * std::cos(b));
    Eigen::Vector3f p = Eigen::Vector3f(0, 0, 2) + (0.2f + noise(random)) * n;
    if (i % 10 == 0) p += Eigen::Vector3f(outlier(random), outlier(random), outlier(random));
    Point q;
    q.getVector3fMap() = p;
    s.cloud->push_back(q);
    pcl::Normal m;
    m.getNormalVector3fMap() = n;
    s.normals->push_back(m);
    s.indices.push_back(i);
  }
  return s;
}

// PCL's inliers and coefficients, then ScaledMlesac's with the scale of the points.
void expectTheSame(const Model& pcl_model, const Model& model) {
  pcl::MaximumLikelihoodSampleConsensus<Point> reference(pcl_model, 0.02);
  reference.setMaxIterations(50);
  ASSERT_TRUE(reference.computeModel());
  rs_symbol_grounding::ScaledMlesac scaled(model, 0.02);
  scaled.setMaxIterations(50);
  scaled.setScale(scaled.scaleOfPoints());
  ASSERT_TRUE(scaled.computeModel());
  pcl::Indices expected, inliers;
  reference.getInliers(expected);
  scaled.getInliers(inliers);
  EXPECT_FALSE(inliers.empty());
  EXPECT_EQ(inliers, expected);
  Eigen::VectorXf expected_coefficients, coefficients;
  reference.getModelCoefficients(expected_coefficients);
  scaled.getModelCoefficients(coefficients);
  EXPECT_EQ(coefficients, expected_coefficients);
}

}  // namespace

TEST(Mlesac, EachModelGivesPclsInliersAndCoefficientsBitForBit) {
  const Surface s = sphereCap();
  using Plane = pcl::SampleConsensusModelPlane<Point>;
  using Sphere = pcl::SampleConsensusModelSphere<Point>;
  using Line = pcl::SampleConsensusModelLine<Point>;
  using Cylinder = rs_symbol_grounding::CylinderModel;
  expectTheSame(std::make_shared<Plane>(s.cloud, s.indices),
                std::make_shared<Plane>(s.cloud, s.indices));
  expectTheSame(std::make_shared<Sphere>(s.cloud, s.indices),
                std::make_shared<Sphere>(s.cloud, s.indices));
  expectTheSame(std::make_shared<Line>(s.cloud, s.indices),
                std::make_shared<Line>(s.cloud, s.indices));
  const auto cylinder = [&s](auto* type) {
    using Model = std::remove_pointer_t<decltype(type)>;
    auto c = std::make_shared<Model>(s.cloud, s.indices);
    c->setInputNormals(s.normals);
    c->setRadiusLimits(0.05, 1.0);
    return c;
  };
  using PclCylinder = pcl::SampleConsensusModelCylinder<Point, pcl::Normal>;
  // PCL's MLESAC with PCL's cylinder against ScaledMlesac with CylinderModel.
  expectTheSame(cylinder(static_cast<PclCylinder*>(nullptr)),
                cylinder(static_cast<Cylinder*>(nullptr)));
}

TEST(Mlesac, TheCylinderModelGivesPclsDistancesWithoutTheAngle) {
  const Surface s = sphereCap();
  using Cylinder = pcl::SampleConsensusModelCylinder<Point, pcl::Normal>;
  Cylinder reference(s.cloud, s.indices);
  rs_symbol_grounding::CylinderModel model(s.cloud, s.indices);
  for (auto* m : std::initializer_list<Cylinder*>{&reference, &model}) {
    m->setInputNormals(s.normals);
    m->setRadiusLimits(0.05, 1.0);
  }
  Eigen::VectorXf axis(7);
  axis << 0.1f, -0.05f, 2.0f, 0.3f, 1.0f, 0.2f, 0.25f;  // point, direction, radius
  std::vector<double> expected, distances;
  reference.getDistancesToModel(axis, expected);
  model.getDistancesToModel(axis, distances);
  ASSERT_EQ(distances.size(), s.indices.size());
  EXPECT_EQ(distances, expected);
  // With a weight on the angle it is PCL's model itself.
  reference.setNormalDistanceWeight(0.3);
  model.setNormalDistanceWeight(0.3);
  reference.getDistancesToModel(axis, expected);
  model.getDistancesToModel(axis, distances);
  EXPECT_EQ(distances, expected);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
