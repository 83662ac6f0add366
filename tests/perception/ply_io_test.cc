#include "perception/ply_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace graspsim::perception {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("graspsim_ply_test_" + name)).string();
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Message of the CloudIoError that reading `path` throws ("" if none).
std::string readError(const std::string& path) {
  try {
    readPly(path);
  } catch (const CloudIoError& e) {
    return e.what();
  }
  return "";
}

TEST(Ply, BinaryRoundTripKeepsFinitePointsAndColours) {
  PointCloud cloud;
  cloud.width = 2;
  cloud.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points = {{1, 2, 3}, {nan, nan, nan}, {-0.5f, 0.25f, 7}, {0.125f, 1e-3f, -2}};
  cloud.colors = {{{1, 2, 3}}, {{0, 0, 0}}, {{250, 128, 0}}, {{9, 8, 7}}};
  const std::string path = tempPath("roundtrip.ply");
  writePly(path, cloud);
  const PointCloud back = readPly(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back.height, 1);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.points[1], cloud.points[2]);
  EXPECT_EQ(back.points[2], cloud.points[3]);
  ASSERT_EQ(back.colors.size(), 3u);
  EXPECT_EQ(back.colors[1], cloud.colors[2]);
}

TEST(Ply, ReadsAsciiWithExtraPropertiesAndFaces) {
  const std::string path = tempPath("ascii.ply");
  writeText(path,
            "ply\nformat ascii 1.0\ncomment test\nelement vertex 2\nproperty double x\nproperty double y\n"
            "property double z\nproperty float nx\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0.5 1 1.5 0 10 20 30\n-1 -2 -3 1 40 50 60\n3 0 1 1\n");
  const PointCloud cloud = readPly(path);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(-1, -2, -3));
  ASSERT_EQ(cloud.colors.size(), 2u);
  EXPECT_EQ(cloud.colors[1][2], 60);
}

TEST(Ply, MalformedFilesThrowNamingFileAndPlace) {
  EXPECT_NE(readError(tempPath("does_not_exist.ply")).find("does_not_exist.ply"), std::string::npos);

  const std::string not_ply = tempPath("not_ply.ply");
  writeText(not_ply, "hello\n");
  EXPECT_NE(readError(not_ply).find("not_ply.ply:1"), std::string::npos);

  const std::string short_ascii = tempPath("short_ascii.ply");
  writeText(short_ascii,
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "end_header\n1 2 3\n4 5\n");
  EXPECT_NE(readError(short_ascii).find("short_ascii.ply:9"), std::string::npos) << readError(short_ascii);

  const std::string no_end = tempPath("no_end.ply");
  writeText(no_end, "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_NE(readError(no_end).find("end_header"), std::string::npos);

  const std::string no_z = tempPath("no_z.ply");
  writeText(no_z, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
  EXPECT_NE(readError(no_z).find("x, y or z"), std::string::npos);

  PointCloud cloud;
  cloud.width = 3;
  cloud.height = 1;
  cloud.points = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const std::string truncated = tempPath("truncated.ply");
  writePly(truncated, cloud);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) - 5);
  EXPECT_NE(readError(truncated).find("truncated.ply:vertex 2"), std::string::npos) << readError(truncated);
}

}  // namespace
}  // namespace graspsim::perception
