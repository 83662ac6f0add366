#include "perception/pcd_io.h"

#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "perception/lzf.h"

namespace graspsim::perception {
namespace {

static_assert(std::endian::native == std::endian::little, "PCD binary reading assumes a little-endian host");

[[noreturn]] void fail(const std::string& path, const std::string& where, const std::string& what) {
  throw CloudIoError(path + (where.empty() ? "" : ":" + where) + ": error: " + what);
}

constexpr int kMaxFieldCount = 65536;           // values of one field in a point (PCL's largest is 308)
constexpr size_t kMaxPointBytes = 1 << 20;      // bytes of one point record

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';  // I signed, U unsigned, F floating point
  int count = 1;
  size_t offset = 0;  // byte offset within a row-wise point record
};

enum class DataFormat { kAscii, kBinary, kBinaryCompressed };

struct Header {
  std::vector<Field> fields;
  int width = -1, height = -1;
  long long points = -1;
  DataFormat data = DataFormat::kAscii;
  size_t point_size = 0;  // bytes per point record
  int lines = 0;          // header lines, including DATA
  size_t body_offset = 0; // first byte after the DATA line
};

// Column of each field we read (-1 if absent); `rgb` is either rgb or rgba.
struct Layout {
  int x = -1, y = -1, z = -1, rgb = -1;
};

std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

int parseInt(const std::string& word, const std::string& path, int line) {
  int value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) {
    fail(path, std::to_string(line), "expected an integer, got '" + word + "'");
  }
  return value;
}

// Applies one header line (already split, keyword first) to `header`.
void applyHeaderLine(const std::vector<std::string>& words, Header& header, const std::string& path, int line) {
  const std::string& key = words[0];
  const size_t n = words.size() - 1;
  const std::string where = std::to_string(line);
  auto checkCount = [&](const char* what) {
    if (n != header.fields.size()) {
      fail(path, where, key + " has " + std::to_string(n) + " entries but FIELDS has " +
                            std::to_string(header.fields.size()) + " (" + what + ")");
    }
  };
  if (key == "VERSION" || key == "VIEWPOINT") return;
  if (key == "FIELDS") {
    if (n == 0) fail(path, where, "FIELDS lists no field");
    header.fields.clear();
    for (size_t i = 1; i <= n; ++i) header.fields.push_back(Field{words[i]});
  } else if (key == "SIZE") {
    checkCount("one size per field");
    for (size_t i = 0; i < n; ++i) {
      const int size = parseInt(words[i + 1], path, line);
      if (size != 1 && size != 2 && size != 4 && size != 8) fail(path, where, "field size must be 1, 2, 4 or 8");
      header.fields[i].size = size;
    }
  } else if (key == "TYPE") {
    checkCount("one type per field");
    for (size_t i = 0; i < n; ++i) {
      const std::string& t = words[i + 1];
      if (t != "I" && t != "U" && t != "F") fail(path, where, "field type must be I, U or F, got '" + t + "'");
      header.fields[i].type = t[0];
    }
  } else if (key == "COUNT") {
    checkCount("one count per field");
    for (size_t i = 0; i < n; ++i) {
      header.fields[i].count = parseInt(words[i + 1], path, line);
      if (header.fields[i].count < 1 || header.fields[i].count > kMaxFieldCount)
        fail(path, where, "field count must be in [1, " + std::to_string(kMaxFieldCount) + "]");
    }
  } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
    if (n != 1) fail(path, where, key + " takes one integer");
    const int value = parseInt(words[1], path, line);
    if (value < 0) fail(path, where, key + " must not be negative");
    if (key == "WIDTH") header.width = value;
    else if (key == "HEIGHT") header.height = value;
    else header.points = value;
  } else {
    fail(path, where, "unknown header keyword '" + key + "'");
  }
}

DataFormat parseDataFormat(const std::vector<std::string>& words, const std::string& path, int line) {
  const std::string format = words.size() == 2 ? words[1] : "";
  if (format == "ascii") return DataFormat::kAscii;
  if (format == "binary") return DataFormat::kBinary;
  if (format == "binary_compressed") return DataFormat::kBinaryCompressed;
  fail(path, std::to_string(line), "unknown DATA '" + format + "' (ascii, binary, binary_compressed)");
}

void finishHeader(Header& header, const std::string& path) {
  const std::string where = std::to_string(header.lines);
  if (header.fields.empty()) fail(path, where, "header has no FIELDS");
  if (header.width < 0 || header.height < 0) fail(path, where, "header lacks WIDTH or HEIGHT");
  const long long cells = (long long)header.width * header.height;  // two ints: no overflow
  if (cells > (long long)kMaxCloudPoints) {
    fail(path, where, "WIDTH x HEIGHT " + std::to_string(header.width) + " x " + std::to_string(header.height) +
                          " is more than the limit of " + std::to_string(kMaxCloudPoints) + " points");
  }
  if (header.points < 0) header.points = cells;
  if (header.points != (long long)header.width * header.height) {
    fail(path, where, "POINTS " + std::to_string(header.points) + " != WIDTH x HEIGHT " +
                          std::to_string(header.width) + " x " + std::to_string(header.height));
  }
  for (Field& field : header.fields) {
    field.offset = header.point_size;
    header.point_size += size_t(field.size) * size_t(field.count);  // <= 8 x 65536 a field
  }
  if (header.point_size > kMaxPointBytes) {
    fail(path, where, "a point of " + std::to_string(header.point_size) + " bytes is more than the limit of " +
                          std::to_string(kMaxPointBytes));
  }
}

Header readHeader(const std::string& text, const std::string& path) {
  Header header;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = std::min(end + 1, text.size());
    ++header.lines;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> words = splitWords(line);
    if (words.empty()) continue;
    if (words[0] == "DATA") {
      header.data = parseDataFormat(words, path, header.lines);
      header.body_offset = pos;
      finishHeader(header, path);
      return header;
    }
    applyHeaderLine(words, header, path, header.lines);
  }
  fail(path, std::to_string(header.lines), "header ends without a DATA line");
}

Layout findLayout(const Header& header, const std::string& path) {
  Layout layout;
  for (size_t i = 0; i < header.fields.size(); ++i) {
    const Field& f = header.fields[i];
    const bool is_float = f.type == 'F' && f.size == 4 && f.count == 1;
    if (f.name == "x" || f.name == "y" || f.name == "z") {
      if (!is_float) fail(path, "", "field " + f.name + " must be a single 4-byte float (TYPE F, SIZE 4, COUNT 1)");
      (f.name == "x" ? layout.x : f.name == "y" ? layout.y : layout.z) = int(i);
    } else if ((f.name == "rgb" || f.name == "rgba") && f.size == 4 && f.count == 1 && f.type != 'I') {
      layout.rgb = int(i);
    }
  }
  if (layout.x < 0 || layout.y < 0 || layout.z < 0) fail(path, "", "FIELDS lacks x, y or z");
  return layout;
}

std::array<uint8_t, 3> unpackRgb(uint32_t packed) {
  return {uint8_t(packed >> 16), uint8_t(packed >> 8), uint8_t(packed)};
}

// The cloud the header declares, allocated once the binary data was checked to hold it; ascii
// points are appended as their lines are read.
PointCloud emptyCloud(const Header& header, const Layout& layout) {
  PointCloud cloud;
  cloud.width = header.width;
  cloud.height = header.height;
  if (header.data == DataFormat::kAscii) return cloud;
  cloud.points.resize(size_t(header.points));
  if (layout.rgb >= 0) cloud.colors.resize(size_t(header.points));
  return cloud;
}

// Refuses a header that declares more points than the data after it can hold, before the cloud
// is allocated: binary data needs point_size bytes a point, binary_compressed gives at most 88
// bytes of data per byte of LZF (a 3-byte back-reference copies at most 264 bytes).
void checkDeclaredSize(const std::string& text, const Header& header, const std::string& path) {
  const size_t available = text.size() - header.body_offset;
  const size_t points = size_t(header.points);
  const size_t needed = header.point_size * points;  // <= 2^20 x 5e7: no overflow
  const std::string declared = "the header declares " + std::to_string(points) + " points";
  switch (header.data) {
    case DataFormat::kAscii:
      break;  // read line by line, the cloud growing with the lines that are there
    case DataFormat::kBinary:
      if (available < needed) {
        fail(path, "point " + std::to_string(available / header.point_size),
             "file truncated (" + std::to_string(needed) + " data bytes expected, " + std::to_string(available) +
                 " present)");
      }
      break;
    case DataFormat::kBinaryCompressed: {
      uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
      if (available < sizeof(sizes)) fail(path, "", "file truncated before the binary_compressed size words");
      std::memcpy(sizes, text.data() + header.body_offset, sizeof(sizes));
      if (sizes[1] != needed) {
        fail(path, "", "binary_compressed holds " + std::to_string(sizes[1]) + " bytes, FIELDS x POINTS needs " +
                           std::to_string(needed));
      }
      if (available - sizeof(sizes) < sizes[0]) {
        fail(path, "", "file truncated (" + std::to_string(sizes[0]) + " compressed bytes declared, " +
                           std::to_string(available - sizeof(sizes)) + " present)");
      }
      if (needed > 88 * size_t(sizes[0])) {
        fail(path, "", "corrupt binary_compressed body: " + std::to_string(sizes[0]) + " bytes of LZF cannot hold " +
                           std::to_string(needed));
      }
      break;
    }
  }
}

// Reads one ascii number from [p, end) after skipping blanks; false at end of line or on junk.
// The packed colour of an F field is printed as a float whose bits are the colour.
bool parseAsciiValue(const char*& p, const char* end, const Field& field, float& as_float, uint32_t& as_bits) {
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  if (p == end) return false;
  std::from_chars_result result{};
  if (field.type == 'F') {
    double value = 0;
    result = std::from_chars(p, end, value);
    as_float = float(value);
    as_bits = std::bit_cast<uint32_t>(as_float);
  } else {
    unsigned long long value = 0;
    if (field.type == 'I' && *p == '-') {
      long long signed_value = 0;
      result = std::from_chars(p, end, signed_value);
      value = (unsigned long long)signed_value;
    } else {
      result = std::from_chars(p, end, value);
    }
    as_float = float(value);
    as_bits = uint32_t(value);
  }
  if (result.ec != std::errc()) return false;
  p = result.ptr;
  return p == end || *p == ' ' || *p == '\t' || *p == '\r';
}

void readAscii(const std::string& text, const Header& header, const std::string& path, PointCloud& cloud,
               const Layout& layout) {
  size_t pos = header.body_offset;
  const size_t points = size_t(header.points);
  for (size_t i = 0; i < points; ++i) {
    const int line = header.lines + int(i) + 1;
    if (pos >= text.size()) {
      fail(path, std::to_string(line), "file ends at point " + std::to_string(i) + " of " + std::to_string(header.points));
    }
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const char* p = text.data() + pos;
    const char* end = text.data() + eol;
    cloud.points.emplace_back(Eigen::Vector3f::Zero());
    if (layout.rgb >= 0) cloud.colors.emplace_back();
    for (size_t f = 0; f < header.fields.size(); ++f) {
      for (int c = 0; c < header.fields[f].count; ++c) {
        float as_float = 0;
        uint32_t as_bits = 0;
        if (!parseAsciiValue(p, end, header.fields[f], as_float, as_bits)) {
          fail(path, std::to_string(line), "point " + std::to_string(i) + ": bad or missing value for field '" +
                                               header.fields[f].name + "'");
        }
        if (int(f) == layout.x) cloud.points[i].x() = as_float;
        else if (int(f) == layout.y) cloud.points[i].y() = as_float;
        else if (int(f) == layout.z) cloud.points[i].z() = as_float;
        else if (int(f) == layout.rgb) cloud.colors[i] = unpackRgb(as_bits);
      }
    }
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p != end) fail(path, std::to_string(line), "point " + std::to_string(i) + ": more values than FIELDS declares");
    pos = eol + 1;
  }
}

// Copies the fields we read out of a byte buffer in which point i's field f starts at
// base(f) + i * stride(f): row-wise (binary) or column-wise (binary_compressed) records.
template <typename FieldStart>
void extractFields(const uint8_t* data, const Layout& layout, PointCloud& cloud, FieldStart start) {
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    Eigen::Vector3f& p = cloud.points[i];
    std::memcpy(&p.x(), data + start(layout.x, i), 4);
    std::memcpy(&p.y(), data + start(layout.y, i), 4);
    std::memcpy(&p.z(), data + start(layout.z, i), 4);
    if (layout.rgb >= 0) {
      uint32_t packed = 0;
      std::memcpy(&packed, data + start(layout.rgb, i), 4);
      cloud.colors[i] = unpackRgb(packed);
    }
  }
}

void readBinary(const std::string& text, const Header& header, PointCloud& cloud, const Layout& layout) {
  // checkDeclaredSize: the data holds every point.
  const auto* data = reinterpret_cast<const uint8_t*>(text.data() + header.body_offset);
  extractFields(data, layout, cloud,
                [&](int f, size_t i) { return i * header.point_size + header.fields[size_t(f)].offset; });
}

void readBinaryCompressed(const std::string& text, const Header& header, const std::string& path,
                          PointCloud& cloud, const Layout& layout) {
  uint32_t sizes[2] = {0, 0};  // compressed, uncompressed; checked by checkDeclaredSize
  std::memcpy(sizes, text.data() + header.body_offset, sizeof(sizes));
  const size_t expected = sizes[1];
  if (expected == 0) return;  // no points
  std::vector<uint8_t> raw(expected);
  const auto* compressed = reinterpret_cast<const uint8_t*>(text.data() + header.body_offset + sizeof(sizes));
  if (lzfDecompress(compressed, sizes[0], raw.data(), raw.size()) != long(expected)) {
    fail(path, "", "corrupt LZF data in binary_compressed body");
  }
  // Column-wise: all points' values of field 0, then of field 1, ...; a field's column starts at
  // (its row-wise offset) * number of points.
  const size_t n = cloud.points.size();
  extractFields(raw.data(), layout, cloud, [&](int f, size_t i) {
    const Field& field = header.fields[size_t(f)];
    return field.offset * n + i * size_t(field.size) * size_t(field.count);
  });
}

}  // namespace

PointCloud readPcd(const std::string& path) {
  checkCloudFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "", "cannot open for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parsePcd(text, path);
}

PointCloud parsePcd(const std::string& text, const std::string& path) {
  const Header header = readHeader(text, path);
  const Layout layout = findLayout(header, path);
  checkDeclaredSize(text, header, path);
  PointCloud cloud = emptyCloud(header, layout);
  switch (header.data) {
    case DataFormat::kAscii: readAscii(text, header, path, cloud, layout); break;
    case DataFormat::kBinary: readBinary(text, header, cloud, layout); break;
    case DataFormat::kBinaryCompressed: readBinaryCompressed(text, header, path, cloud, layout); break;
  }
  return cloud;
}

}  // namespace graspsim::perception
