// PCL's cylinder-segmentation tutorial pipeline and ours, side by side in one process on the real
// mug scene, with the parameters of ../shared/data/README.md. Runs both in alternation (so that
// load from other jobs hits both alike) and prints median wall and CPU times and each answer
// against PCL's reference. Built only when libpcl-dev is installed (see bench/CMakeLists.txt).
//
//   build/bin/pcl_reference_bench [REPETITIONS=10]   (from the project root)
#include <pcl/ModelCoefficients.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/passthrough.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "perception/pcd_io.h"
#include "perception/pipeline.h"

namespace {

const char* kMugPcd = "../shared/data/table_scene_mug_stereo_textured.pcd";

// PCL's reference answer (../shared/data/README.md).
const Eigen::Vector3d kAxisPoint(0.0519707, 0.172656, 0.834861);
const Eigen::Vector3d kAxis(0.0229013, -0.836744, -0.547116);
constexpr double kRadius = 0.0387646;

struct Answer {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 0;
  size_t inliers = 0;
  bool found = false;
};

struct Times {
  double wall_ms = 0, cpu_ms = 0, normals_ms = 0;
};

class Timer {
 public:
  Times elapsed() const {
    return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_).count(),
            1000.0 * double(std::clock() - cpu_) / CLOCKS_PER_SEC, 0};
  }

 private:
  std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
  std::clock_t cpu_ = std::clock();
};

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;

// The tutorial's plane step: fit, then drop the plane's points and normals.
void removePlane(Cloud::Ptr& cloud, Normals::Ptr& normals) {
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_NORMAL_PLANE);
  seg.setNormalDistanceWeight(0.1);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(100);
  seg.setDistanceThreshold(0.03);
  seg.setInputCloud(cloud);
  seg.setInputNormals(normals);
  pcl::PointIndices::Ptr plane(new pcl::PointIndices);
  pcl::ModelCoefficients coefficients;
  seg.segment(*plane, coefficients);

  pcl::ExtractIndices<pcl::PointXYZ> extract_points;
  extract_points.setInputCloud(cloud);
  extract_points.setIndices(plane);
  extract_points.setNegative(true);
  Cloud::Ptr rest(new Cloud);
  extract_points.filter(*rest);
  pcl::ExtractIndices<pcl::Normal> extract_normals;
  extract_normals.setInputCloud(normals);
  extract_normals.setIndices(plane);
  extract_normals.setNegative(true);
  Normals::Ptr rest_normals(new Normals);
  extract_normals.filter(*rest_normals);
  cloud = rest;
  normals = rest_normals;
}

Answer pclCylinder(const Cloud::Ptr& cloud, const Normals::Ptr& normals) {
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_CYLINDER);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setNormalDistanceWeight(0.1);
  seg.setMaxIterations(10000);
  seg.setDistanceThreshold(0.05);
  seg.setRadiusLimits(0, 0.1);
  seg.setInputCloud(cloud);
  seg.setInputNormals(normals);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;
  seg.segment(inliers, c);
  Answer a;
  if (c.values.size() != 7) return a;
  a.found = true;
  a.axis_point = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]);
  a.axis = Eigen::Vector3d(c.values[3], c.values[4], c.values[5]).normalized();
  a.radius = c.values[6];
  a.inliers = inliers.indices.size();
  return a;
}

Answer runPcl(const Cloud::ConstPtr& input, Times& times) {
  const Timer timer;
  Cloud::Ptr cloud(new Cloud);
  pcl::PassThrough<pcl::PointXYZ> pass;
  pass.setInputCloud(input);
  pass.setFilterFieldName("z");
  pass.setFilterLimits(0, 1.5);
  pass.filter(*cloud);

  const Timer normals_timer;
  Normals::Ptr normals(new Normals);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  estimation.setInputCloud(cloud);
  estimation.setKSearch(50);
  estimation.compute(*normals);
  times.normals_ms = normals_timer.elapsed().wall_ms;

  removePlane(cloud, normals);
  const Answer answer = pclCylinder(cloud, normals);
  const Times total = timer.elapsed();
  times.wall_ms = total.wall_ms;
  times.cpu_ms = total.cpu_ms;
  return answer;
}

Answer runOurs(const graspsim::perception::PointCloud& cloud, Times& times) {
  std::mt19937_64 rng(1);
  const Timer timer;
  const graspsim::perception::PerceptionResult r =
      graspsim::perception::runPipeline(cloud, graspsim::perception::PipelineOptions{}, rng);
  const Times total = timer.elapsed();
  times.wall_ms = total.wall_ms;
  times.cpu_ms = total.cpu_ms;
  times.normals_ms = r.timings.normals;
  Answer a;
  // The most supported cluster's object, when it is a cylinder.
  if (r.detections.empty() || r.detections.front().shape != graspsim::perception::Shape::kCylinder) return a;
  const graspsim::perception::Cylinder& c = r.detections.front().cylinder;
  a.found = true;
  a.axis_point = c.center.cast<double>();
  a.axis = c.axis.cast<double>();
  a.radius = c.radius;
  a.inliers = c.inliers.size();
  return a;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct Series {
  std::vector<double> wall, cpu, normals;
  void add(const Times& t) {
    wall.push_back(t.wall_ms);
    cpu.push_back(t.cpu_ms);
    normals.push_back(t.normals_ms);
  }
};

void printAnswer(const char* who, const Answer& a) {
  if (!a.found) {
    std::printf("%-5s no cylinder\n", who);
    return;
  }
  const double angle = std::acos(std::min(1.0, std::abs(a.axis.dot(kAxis)))) * 180 / std::numbers::pi;
  const Eigen::Vector3d offset = a.axis_point - kAxisPoint;
  const double line_offset = (offset - offset.dot(kAxis) * kAxis).norm();
  std::printf(
      "%-5s radius %.2f mm (error %+.2f mm), axis %.2f deg from PCL's reference, axis line %.1f mm away, "
      "%zu inliers\n",
      who, a.radius * 1000, (a.radius - kRadius) * 1000, angle, line_offset * 1000, a.inliers);
}

void printTimes(const char* who, const Series& s) {
  std::printf("%-5s median wall %.1f ms, CPU %.1f ms, normals %.1f ms\n", who, median(s.wall), median(s.cpu),
              median(s.normals));
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  if (!std::filesystem::exists(kMugPcd)) {
    std::fprintf(stderr, "shared data file absent: %s\n", kMugPcd);
    return 2;
  }
  Cloud::Ptr pcl_cloud(new Cloud);
  if (pcl::io::loadPCDFile<pcl::PointXYZ>(kMugPcd, *pcl_cloud) != 0) return 2;
  const graspsim::perception::PointCloud our_cloud = graspsim::perception::readPcd(kMugPcd);

  Series pcl_times, our_times;
  Answer pcl_answer, our_answer;
  for (int r = 0; r < repetitions; ++r) {
    Times t;
    pcl_answer = runPcl(pcl_cloud, t);
    pcl_times.add(t);
    our_answer = runOurs(our_cloud, t);
    our_times.add(t);
  }
  std::printf("%d repetitions, alternating, one thread each\n", repetitions);
  printTimes("PCL", pcl_times);
  printTimes("ours", our_times);
  std::printf("ratio PCL / ours: wall %.1fx, CPU %.1fx, normals %.1fx\n",
              median(pcl_times.wall) / median(our_times.wall), median(pcl_times.cpu) / median(our_times.cpu),
              median(pcl_times.normals) / median(our_times.normals));
  printAnswer("PCL", pcl_answer);
  printAnswer("ours", our_answer);
  return 0;
}
