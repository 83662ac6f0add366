#include "perception/pcd_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "perception/lzf.h"

namespace graspsim::perception {
namespace {

const char* kMugPcd = "../shared/data/table_scene_mug_stereo_textured.pcd";

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("graspsim_pcd_test_" + name)).string();
}

void writeBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string readError(const std::string& path) {
  try {
    readPcd(path);
  } catch (const CloudIoError& e) {
    return e.what();
  }
  return "";
}

std::string header(const std::string& data, int width, int height, const std::string& points = "") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " +
         std::to_string(width) + "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         (points.empty() ? std::to_string(width * height) : points) + "\nDATA " + data + "\n";
}

// Four points (2 x 2), the second invalid, as x y z rgb with rgb packed into float bits.
struct Sample {
  std::vector<std::array<float, 3>> xyz = {{1, 2, 3}, {NAN, NAN, NAN}, {-0.5f, 0.25f, 7}, {0.125f, 1e-3f, -2}};
  std::vector<uint32_t> rgb = {0x00ff0000, 0, 0x0000ff00, 0x00123456};
};

std::string rowWise(const Sample& s) {
  std::string bytes;
  for (size_t i = 0; i < s.xyz.size(); ++i) {
    bytes.append(reinterpret_cast<const char*>(s.xyz[i].data()), 12);
    bytes.append(reinterpret_cast<const char*>(&s.rgb[i]), 4);
  }
  return bytes;
}

// Column-wise (x x x x y y y y ...) LZF stream made only of literal runs: valid LZF that any
// decoder must accept.
std::string compressedColumns(const Sample& s) {
  std::string raw;
  for (int c = 0; c < 4; ++c)
    for (size_t i = 0; i < s.xyz.size(); ++i)
      raw.append(reinterpret_cast<const char*>(c < 3 ? &s.xyz[i][size_t(c)] : reinterpret_cast<const float*>(&s.rgb[i])), 4);
  std::string lzf;
  for (size_t pos = 0; pos < raw.size(); pos += 32) {
    const size_t n = std::min<size_t>(32, raw.size() - pos);
    lzf.push_back(char(n - 1));
    lzf.append(raw, pos, n);
  }
  const uint32_t sizes[2] = {uint32_t(lzf.size()), uint32_t(raw.size())};
  return std::string(reinterpret_cast<const char*>(sizes), 8) + lzf;
}

void expectSample(const PointCloud& cloud) {
  const Sample s;
  ASSERT_EQ(cloud.width, 2);
  ASSERT_EQ(cloud.height, 2);
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_TRUE(std::isnan(cloud.points[1].x()));
  EXPECT_EQ(cloud.points[2], Eigen::Vector3f(-0.5f, 0.25f, 7));
  EXPECT_EQ(cloud.points[3], Eigen::Vector3f(0.125f, 1e-3f, -2));
  ASSERT_EQ(cloud.colors.size(), 4u);
  EXPECT_EQ(cloud.colors[0], (std::array<uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(cloud.colors[2], (std::array<uint8_t, 3>{0, 255, 0}));
  EXPECT_EQ(cloud.colors[3], (std::array<uint8_t, 3>{0x12, 0x34, 0x56}));
}

TEST(Lzf, DecodesLiteralsAndOverlappingBackReference) {
  // "abc" literal, then a back-reference of length 7 at distance 3 -> "abcabcabca".
  const uint8_t in[] = {2, 'a', 'b', 'c', uint8_t((5 << 5) | 0), 2};
  uint8_t out[16] = {};
  ASSERT_EQ(lzfDecompress(in, sizeof(in), out, sizeof(out)), 10);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 10), "abcabcabca");
  EXPECT_EQ(lzfDecompress(in, sizeof(in), out, 9), -1) << "output overflow must be detected";
  const uint8_t bad_distance[] = {0, 'a', uint8_t(1 << 5), 5};
  EXPECT_EQ(lzfDecompress(bad_distance, sizeof(bad_distance), out, sizeof(out)), -1);
}

TEST(Pcd, ReadsAsciiBinaryAndBinaryCompressedAlike) {
  const Sample s;
  std::string ascii = header("ascii", 2, 2);
  for (size_t i = 0; i < 4; ++i) {
    ascii += (i == 1 ? std::string("nan nan nan ") : std::to_string(s.xyz[i][0]) + " " + std::to_string(s.xyz[i][1]) +
                                                          " " + std::to_string(s.xyz[i][2]) + " ");
    char rgb_text[32];
    std::snprintf(rgb_text, sizeof(rgb_text), "%.9g\n", double(std::bit_cast<float>(s.rgb[i])));
    ascii += rgb_text;
  }
  const std::string ascii_path = tempPath("ascii.pcd"), binary_path = tempPath("binary.pcd"),
                    compressed_path = tempPath("compressed.pcd");
  writeBytes(ascii_path, ascii);
  writeBytes(binary_path, header("binary", 2, 2) + rowWise(s));
  writeBytes(compressed_path, header("binary_compressed", 2, 2) + compressedColumns(s));
  expectSample(readPcd(ascii_path));
  expectSample(readPcd(binary_path));
  expectSample(readPcd(compressed_path));
}

TEST(Pcd, MalformedFilesThrowNamingFileAndLine) {
  const Sample s;
  const std::string missing = tempPath("missing.pcd");
  EXPECT_NE(readError(missing).find("missing.pcd"), std::string::npos);

  const std::string unknown_data = tempPath("unknown_data.pcd");
  writeBytes(unknown_data, header("binary_zstd", 2, 2));
  EXPECT_NE(readError(unknown_data).find("unknown_data.pcd:11: error: unknown DATA"), std::string::npos)
      << readError(unknown_data);

  const std::string wrong_points = tempPath("wrong_points.pcd");
  writeBytes(wrong_points, header("binary", 2, 2, "5") + rowWise(s));
  EXPECT_NE(readError(wrong_points).find("POINTS 5"), std::string::npos) << readError(wrong_points);

  const std::string wrong_sizes = tempPath("wrong_sizes.pcd");
  writeBytes(wrong_sizes, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(readError(wrong_sizes).find("wrong_sizes.pcd:3:"), std::string::npos) << readError(wrong_sizes);

  const std::string bad_keyword = tempPath("bad_keyword.pcd");
  writeBytes(bad_keyword, "VERSION 0.7\nFIELDS x y z\nSIZES 4 4 4\n");
  EXPECT_NE(readError(bad_keyword).find("bad_keyword.pcd:3: error: unknown header keyword"), std::string::npos);

  const std::string short_ascii = tempPath("short_ascii.pcd");
  writeBytes(short_ascii, header("ascii", 2, 2) + "1 2 3 0\n4 5 6\n");
  EXPECT_NE(readError(short_ascii).find("short_ascii.pcd:13:"), std::string::npos) << readError(short_ascii);

  const std::string few_lines = tempPath("few_lines.pcd");
  writeBytes(few_lines, header("ascii", 2, 2) + "1 2 3 0\n");
  EXPECT_NE(readError(few_lines).find("few_lines.pcd:13: error: file ends at point 1"), std::string::npos)
      << readError(few_lines);

  const std::string short_binary = tempPath("short_binary.pcd");
  writeBytes(short_binary, header("binary", 2, 2) + rowWise(s).substr(0, 40));
  EXPECT_NE(readError(short_binary).find("short_binary.pcd:point 2: error: file truncated"), std::string::npos)
      << readError(short_binary);

  const std::string short_compressed = tempPath("short_compressed.pcd");
  const std::string body = compressedColumns(s);
  writeBytes(short_compressed, header("binary_compressed", 2, 2) + body.substr(0, body.size() - 3));
  EXPECT_NE(readError(short_compressed).find("truncated"), std::string::npos) << readError(short_compressed);

  const std::string corrupt = tempPath("corrupt.pcd");
  std::string bad_body = body;
  bad_body[8] = char(0xe0);  // first control byte becomes a back-reference into nothing
  writeBytes(corrupt, header("binary_compressed", 2, 2) + bad_body);
  EXPECT_NE(readError(corrupt).find("corrupt LZF"), std::string::npos) << readError(corrupt);
}

// Headers that declare more than the file holds, or than memory should hold: each one a clear
// error before anything is allocated (the findings of issue 16: a point size that wrapped to 0
// gave a use-after-free, a 4 GB binary_compressed body with 16 bytes present a null pointer,
// WIDTH 2000000000 std::bad_alloc).
TEST(Pcd, DeclaredSizesAreCheckedAgainstTheLimitsAndTheBytesPresent) {
  const auto pcd = [](const std::string& fields, const std::string& sizes, const std::string& counts, long long width,
                      long long height, const std::string& data) {
    return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE F F F F\nCOUNT " + counts + "\nWIDTH " +
           std::to_string(width) + "\nHEIGHT " + std::to_string(height) + "\nDATA " + data + "\n";
  };
  const std::string wrap = tempPath("wrap.pcd");  // 8 x 2^29 x ... would wrap the byte count
  writeBytes(wrap, pcd("x y z pad", "4 4 4 8", "1 1 1 536870912", 8, 1, "binary") + std::string(64, '\0'));
  EXPECT_NE(readError(wrap).find("wrap.pcd:5: error: field count must be in [1, 65536]"), std::string::npos)
      << readError(wrap);
  const std::string huge = tempPath("huge.pcd");
  writeBytes(huge, pcd("x y z rgb", "4 4 4 4", "1 1 1 1", 65536, 65536, "binary"));
  EXPECT_NE(readError(huge).find("WIDTH x HEIGHT 65536 x 65536 is more than the limit of 50000000 points"),
            std::string::npos)
      << readError(huge);
  const std::string wide = tempPath("wide.pcd");  // ascii: the cloud grows with the lines there are
  std::string lines;
  for (int i = 0; i < 10; ++i) lines += "1 2 3 0\n";
  writeBytes(wide, pcd("x y z rgb", "4 4 4 4", "1 1 1 1", 40000000, 1, "ascii") + lines);
  EXPECT_NE(readError(wide).find("wide.pcd:19: error: file ends at point 10 of 40000000"), std::string::npos)
      << readError(wide);
  const std::string inflated = tempPath("inflated.pcd");  // 640 MB declared in 16 bytes of LZF
  std::string words(8, '\0');
  const uint32_t sizes[2] = {16, 640000000};
  std::memcpy(words.data(), sizes, 8);
  writeBytes(inflated, pcd("x y z rgb", "4 4 4 4", "1 1 1 1", 40000000, 1, "binary_compressed") + words +
                           std::string(16, '\x01'));
  EXPECT_NE(readError(inflated).find("16 bytes of LZF cannot hold 640000000"), std::string::npos)
      << readError(inflated);
  const std::string zero_points = tempPath("zero_points.pcd");  // empty, in every format
  for (const char* data : {"ascii", "binary"}) {
    writeBytes(zero_points, pcd("x y z rgb", "4 4 4 4", "1 1 1 1", 0, 0, data));
    EXPECT_EQ(readPcd(zero_points).points.size(), 0u) << data;
  }
  writeBytes(zero_points, pcd("x y z rgb", "4 4 4 4", "1 1 1 1", 0, 0, "binary_compressed") + std::string(8, '\0'));
  EXPECT_EQ(readPcd(zero_points).points.size(), 0u);
}

// Only regular files are read: a directory, a device and a FIFO without a writer (which would
// block an open) are clear errors.
TEST(Pcd, OnlyRegularFilesAreRead) {
  EXPECT_NE(readError("/dev/zero").find("/dev/zero: error: not a regular file (a device or socket)"),
            std::string::npos)
      << readError("/dev/zero");
  const std::string dir = tempPath("dir.pcd");
  std::filesystem::create_directories(dir);
  EXPECT_NE(readError(dir).find("dir.pcd: error: not a regular file (a directory)"), std::string::npos);
  const std::string fifo = tempPath("fifo.pcd");
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(readError(fifo).find("fifo.pcd: error: not a regular file (a FIFO)"), std::string::npos);
  std::filesystem::remove(fifo);
  EXPECT_NE(readError(tempPath("nothing.pcd")).find("nothing.pcd: error: cannot open for reading: no such file"),
            std::string::npos);
}

TEST(Pcd, ReadsTheRealMugScene) {
  if (!std::filesystem::exists(kMugPcd)) GTEST_SKIP() << "shared data file absent: " << kMugPcd;
  const PointCloud cloud = readPcd(kMugPcd);
  EXPECT_EQ(cloud.width, 640);
  EXPECT_EQ(cloud.height, 480);
  EXPECT_EQ(cloud.size(), 307200u);
  EXPECT_EQ(cloud.colors.size(), 307200u);
  size_t finite = 0;
  for (const auto& p : cloud.points) finite += isFinite(p);
  EXPECT_EQ(finite, 209280u);
}

}  // namespace
}  // namespace graspsim::perception
