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

// The findings of issue 16, each now a clear error or a correct read: two vertex elements
// (ASan: heap-buffer-overflow, then a null reference), a count far beyond the file, counts that
// are not whole numbers, and a list property before x that shifted the columns silently.
TEST(Ply, HostileHeadersAreErrorsAndListsAreReadNotShifted) {
  const std::string twice = tempPath("twice.ply");
  std::string body;
  for (int i = 0; i < 2000; ++i) body += "1 2 3 4 5 6\n";
  writeText(twice, "ply\nformat ascii 1.0\nelement vertex 2000\nproperty float x\nproperty float y\n"
                   "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                   "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n" +
                       body + "1 2 3\n");
  EXPECT_NE(readError(twice).find("twice.ply:10: error: a second 'vertex' element"), std::string::npos)
      << readError(twice);
  const std::string binary_twice = tempPath("binary_twice.ply");
  writeText(binary_twice, "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                          "property float y\nproperty float z\nelement vertex 2000\nproperty float x\n"
                          "property float y\nproperty float z\nend_header\n" + std::string(12 * 2001, '\0'));
  EXPECT_NE(readError(binary_twice).find("binary_twice.ply:7: error: a second 'vertex' element"), std::string::npos);

  const auto vertexHeader = [](const std::string& format, const std::string& count) {
    return "ply\nformat " + format + " 1.0\nelement vertex " + count +
           "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  };
  const std::string huge = tempPath("huge.ply");
  writeText(huge, vertexHeader("binary_little_endian", "4000000000") + std::string(12, '\0'));
  EXPECT_NE(readError(huge).find("huge.ply:3: error: 4000000000 vertices, more than the limit of 50000000"),
            std::string::npos)
      << readError(huge);
  const std::string many = tempPath("many.ply");  // within the limit, far beyond the file
  writeText(many, vertexHeader("binary_little_endian", "40000000") + std::string(24, '\0'));
  EXPECT_NE(readError(many).find("many.ply: error: element 'vertex' declares 40000000 records, more than the file's"),
            std::string::npos)
      << readError(many);
  const std::string few = tempPath("few.ply");  // a count the bytes could hold, but they end
  writeText(few, vertexHeader("binary_little_endian", "10") + std::string(24, '\0'));
  EXPECT_NE(readError(few).find("few.ply:vertex 2: error: file truncated"), std::string::npos) << readError(few);
  for (const char* count : {"1.5", "2300abc", "-1", ""}) {
    const std::string bad = tempPath("count.ply");
    writeText(bad, vertexHeader("ascii", count) + "1 2 3\n");
    EXPECT_NE(readError(bad).find("count.ply:3: error:"), std::string::npos) << count << ": " << readError(bad);
  }

  const std::string list_first = tempPath("list_first.ply");
  writeText(list_first, "ply\nformat ascii 1.0\nelement vertex 2\nproperty list uchar int ids\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n3 7 8 9 1 2 3\n0 4 5 6\n");
  const PointCloud a = readPly(list_first);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(a.points[1], Eigen::Vector3f(4, 5, 6));
  const std::string short_list = tempPath("short_list.ply");
  writeText(short_list, "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar int ids\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n3 7 8\n");
  EXPECT_NE(readError(short_list).find("short_list.ply:9: error: vertex 0"), std::string::npos)
      << readError(short_list);

  // Binary: a face element with a list before the vertices, and a list inside the vertex.
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "element vertex 1\nproperty float x\nproperty list uchar short tags\nproperty float y\n"
                      "property float z\nend_header\n";
  const auto put = [&bytes](const auto v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(uint8_t(3)), put(int32_t(0)), put(int32_t(1)), put(int32_t(2));
  put(1.5f), put(uint8_t(2)), put(int16_t(7)), put(int16_t(8)), put(2.5f), put(3.5f);
  const std::string binary_lists = tempPath("binary_lists.ply");
  writeText(binary_lists, bytes);
  const PointCloud b = readPly(binary_lists);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.points[0], Eigen::Vector3f(1.5f, 2.5f, 3.5f));

  EXPECT_NE(readError("/dev/urandom").find("not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace graspsim::perception
