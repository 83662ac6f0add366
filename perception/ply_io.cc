#include "perception/ply_io.h"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace graspsim::perception {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY binary I/O assumes a little-endian host");

[[noreturn]] void fail(const std::string& path, const std::string& where, const std::string& what) {
  throw CloudIoError(path + (where.empty() ? "" : ":" + where) + ": error: " + what);
}

enum class ScalarType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool parseScalarType(const std::string& name, ScalarType& type) {
  static const std::pair<const char*, ScalarType> kNames[] = {
      {"char", ScalarType::kInt8},     {"int8", ScalarType::kInt8},       {"uchar", ScalarType::kUint8},
      {"uint8", ScalarType::kUint8},   {"short", ScalarType::kInt16},     {"int16", ScalarType::kInt16},
      {"ushort", ScalarType::kUint16}, {"uint16", ScalarType::kUint16},   {"int", ScalarType::kInt32},
      {"int32", ScalarType::kInt32},   {"uint", ScalarType::kUint32},     {"uint32", ScalarType::kUint32},
      {"float", ScalarType::kFloat32}, {"float32", ScalarType::kFloat32}, {"double", ScalarType::kFloat64},
      {"float64", ScalarType::kFloat64}};
  for (const auto& [n, t] : kNames) {
    if (name == n) {
      type = t;
      return true;
    }
  }
  return false;
}

size_t byteSize(ScalarType type) {
  switch (type) {
    case ScalarType::kInt8: case ScalarType::kUint8: return 1;
    case ScalarType::kInt16: case ScalarType::kUint16: return 2;
    case ScalarType::kInt32: case ScalarType::kUint32: case ScalarType::kFloat32: return 4;
    case ScalarType::kFloat64: return 8;
  }
  return 0;
}

template <typename T>
double load(const char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return double(value);
}

double decode(ScalarType type, const char* bytes) {
  switch (type) {
    case ScalarType::kInt8: return load<int8_t>(bytes);
    case ScalarType::kUint8: return load<uint8_t>(bytes);
    case ScalarType::kInt16: return load<int16_t>(bytes);
    case ScalarType::kUint16: return load<uint16_t>(bytes);
    case ScalarType::kInt32: return load<int32_t>(bytes);
    case ScalarType::kUint32: return load<uint32_t>(bytes);
    case ScalarType::kFloat32: return load<float>(bytes);
    case ScalarType::kFloat64: return load<double>(bytes);
  }
  return 0;
}

struct Property {
  std::string name;
  ScalarType type = ScalarType::kFloat32;  // a list's item type
  bool list = false;
  ScalarType count_type = ScalarType::kUint8;  // a list's length type
};

struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  bool binary = false;
  std::vector<Element> elements;
  int line = 0;  // lines consumed by the header, so body errors can name their line
};

// A count of PLY elements: digits only ("1.5", "2300abc" and "-1" are errors).
size_t parseCount(const std::string& word, const std::string& path, const std::string& where) {
  size_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || ec != std::errc() || end != word.data() + word.size()) {
    fail(path, where, "element count '" + word + "' is not a whole number");
  }
  return value;
}

Header readHeader(std::istream& in, const std::string& path) {
  Header header;
  std::string line;
  auto next = [&]() {
    if (!std::getline(in, line)) fail(path, std::to_string(header.line), "header ends before 'end_header'");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++header.line;
  };
  next();
  if (line != "ply") fail(path, "1", "not a PLY file (first line is not 'ply')");
  bool have_format = false;
  for (next(); line != "end_header"; next()) {
    std::istringstream in_words(line);
    const std::vector<std::string> words{std::istream_iterator<std::string>(in_words),
                                         std::istream_iterator<std::string>()};
    const std::string keyword = words.empty() ? "" : words[0];
    const std::string where = std::to_string(header.line);
    if (keyword == "format") {
      const std::string format = words.size() > 1 ? words[1] : "";
      if (format == "binary_little_endian") header.binary = true;
      else if (format != "ascii") fail(path, where, "unsupported format '" + format + "' (ascii, binary_little_endian)");
      have_format = true;
    } else if (keyword == "element") {
      if (words.size() != 3) fail(path, where, "malformed element line (element NAME COUNT)");
      Element element{words[1], parseCount(words[2], path, where), {}};
      if (element.name == "vertex") {
        for (const Element& e : header.elements)
          if (e.name == "vertex") fail(path, where, "a second 'vertex' element");
        if (element.count > kMaxCloudPoints) {
          fail(path, where, std::to_string(element.count) + " vertices, more than the limit of " +
                                std::to_string(kMaxCloudPoints));
        }
      }
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(path, where, "property before any element");
      Property property;
      const bool list = words.size() > 1 && words[1] == "list";
      if (list && words.size() == 5 && parseScalarType(words[2], property.count_type) &&
          parseScalarType(words[3], property.type) && property.count_type != ScalarType::kFloat32 &&
          property.count_type != ScalarType::kFloat64) {
        property.list = true;
        property.name = words[4];
      } else if (!list && words.size() == 3 && parseScalarType(words[1], property.type)) {
        property.name = words[2];
      } else {
        fail(path, where, "malformed property line '" + line + "'");
      }
      header.elements.back().properties.push_back(property);
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      fail(path, where, "unknown header keyword '" + keyword + "'");
    }
  }
  if (!have_format) fail(path, std::to_string(header.line), "no 'format' line in the header");
  return header;
}

// Column of each wanted property (x y z red green blue) in the vertex record, -1 if absent.
struct VertexLayout {
  int column[6] = {-1, -1, -1, -1, -1, -1};
  bool has_color() const { return column[3] >= 0 && column[4] >= 0 && column[5] >= 0; }
};

VertexLayout vertexLayout(const Element& vertex, const std::string& path) {
  static const char* kWanted[6] = {"x", "y", "z", "red", "green", "blue"};
  VertexLayout layout;
  for (size_t c = 0; c < vertex.properties.size(); ++c) {
    for (int w = 0; w < 6; ++w) {
      if (vertex.properties[c].name != kWanted[w]) continue;
      if (vertex.properties[c].list) fail(path, "", "vertex property '" + vertex.properties[c].name + "' is a list");
      layout.column[w] = int(c);
    }
  }
  if (layout.column[0] < 0 || layout.column[1] < 0 || layout.column[2] < 0) {
    fail(path, "", "vertex element lacks x, y or z");
  }
  return layout;
}

// Appends vertex `values` (one per property; a list's is unused) to the cloud. A colour channel
// must be a number in [0, 255] (an ascii value or a float property can be anything: converting
// one beyond uint8_t's range is undefined, found by fuzz/ply_fuzz).
void appendVertex(const std::vector<double>& values, const VertexLayout& layout, PointCloud& cloud,
                  const std::string& path, const std::string& where) {
  cloud.points.emplace_back(float(values[size_t(layout.column[0])]), float(values[size_t(layout.column[1])]),
                            float(values[size_t(layout.column[2])]));
  if (!layout.has_color()) return;
  std::array<uint8_t, 3> rgb{};
  for (int k = 0; k < 3; ++k) {
    const double v = values[size_t(layout.column[3 + k])];
    if (!(v >= 0 && v <= 255)) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", v);
      fail(path, where, std::string("colour value ") + text + " is outside 0..255");
    }
    rgb[size_t(k)] = uint8_t(v);
  }
  cloud.colors.push_back({rgb[0], rgb[1], rgb[2]});
}

// A list's length as read from the file: a whole number no larger than what is left to read.
size_t listLength(double value, size_t limit, const std::string& path, const std::string& where) {
  if (!(value >= 0) || value != std::floor(value) || value > double(limit)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    fail(path, where, std::string("list length ") + text + " is not a count the file can hold");
  }
  return size_t(value);
}

void readAsciiBody(std::istream& in, const Header& header, const std::string& path, size_t file_size,
                   PointCloud& cloud) {
  int line_number = header.line;
  std::string line;
  std::vector<double> values;
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    const VertexLayout layout = is_vertex ? vertexLayout(element, path) : VertexLayout{};
    for (size_t i = 0; i < element.count; ++i) {
      ++line_number;
      const std::string where = std::to_string(line_number);
      if (!std::getline(in, line)) {
        fail(path, where, "file ends at " + element.name + " " + std::to_string(i) + " of " +
                              std::to_string(element.count));
      }
      if (!is_vertex) continue;
      std::istringstream words(line);
      values.assign(element.properties.size(), 0.0);
      for (size_t c = 0; c < values.size(); ++c) {
        if (!(words >> values[c])) {
          fail(path, where, "vertex " + std::to_string(i) + ": expected a number for '" + element.properties[c].name + "'");
        }
        if (!element.properties[c].list) continue;
        const size_t n = listLength(values[c], file_size, path, where);  // skip the list's items
        for (size_t k = 0; k < n; ++k) {
          double item = 0;
          if (!(words >> item)) fail(path, where, "vertex " + std::to_string(i) + ": list '" +
                                                       element.properties[c].name + "' is shorter than its length");
        }
      }
      std::string extra;
      if (words >> extra) fail(path, where, "vertex " + std::to_string(i) + ": more values than the header declares");
      appendVertex(values, layout, cloud, path, where);
    }
    if (is_vertex) return;  // later elements (faces ...) are not needed
  }
}

void readBinaryBody(std::istream& in, const Header& header, const std::string& path, size_t file_size,
                    PointCloud& cloud) {
  char bytes[8];
  std::vector<double> values;
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    const VertexLayout layout = is_vertex ? vertexLayout(element, path) : VertexLayout{};
    values.resize(element.properties.size());
    const auto read = [&](ScalarType type, size_t i) {
      if (!in.read(bytes, std::streamsize(byteSize(type)))) {
        fail(path, element.name + " " + std::to_string(i), "file truncated (" + std::to_string(element.count) + " " +
                                                                element.name + " records declared)");
      }
      return decode(type, bytes);
    };
    if (element.properties.empty()) continue;  // records of no bytes: nothing to read or skip
    if (element.count > file_size) {  // every record holds at least one byte
      fail(path, "", "element '" + element.name + "' declares " + std::to_string(element.count) +
                         " records, more than the file's " + std::to_string(file_size) + " bytes");
    }
    for (size_t i = 0; i < element.count; ++i) {
      for (size_t c = 0; c < values.size(); ++c) {
        const Property& p = element.properties[c];
        values[c] = read(p.list ? p.count_type : p.type, i);
        if (!p.list) continue;
        const size_t n = listLength(values[c], file_size, path, element.name + " " + std::to_string(i));
        in.seekg(std::streamoff(n * byteSize(p.type)), std::ios::cur);  // past the end: the next read fails
      }
      if (is_vertex) appendVertex(values, layout, cloud, path, element.name + " " + std::to_string(i));
    }
    if (is_vertex) return;
  }
}

}  // namespace

void writePly(const std::string& path, const PointCloud& cloud, bool keep_invalid) {
  const bool with_color = cloud.colors.size() == cloud.points.size() && !cloud.points.empty();
  size_t finite = 0;
  for (const auto& p : cloud.points) finite += keep_invalid || isFinite(p);

  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "", "cannot open for writing");
  out << "ply\nformat binary_little_endian 1.0\ncomment written by graspsim\nelement vertex " << finite
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (with_color) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "end_header\n";
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (!keep_invalid && !isFinite(cloud.points[i])) continue;
    out.write(reinterpret_cast<const char*>(cloud.points[i].data()), 3 * sizeof(float));
    if (with_color) out.write(reinterpret_cast<const char*>(cloud.colors[i].data()), 3);
  }
  if (!out) fail(path, "", "write failed");
}

namespace {

// Reads the cloud from `in`, which holds `file_size` bytes (the bound of list lengths).
PointCloud readPlyStream(std::istream& in, const std::string& path, size_t file_size) {
  const Header header = readHeader(in, path);
  const Element* vertex = nullptr;
  for (const Element& e : header.elements) {
    if (e.name == "vertex") vertex = &e;
  }
  if (vertex == nullptr) fail(path, "", "no 'vertex' element");

  // The cloud grows with the vertices actually read: a count the file cannot hold ends in a
  // "file ends" or "truncated" error, not in an allocation of what it declares.
  PointCloud cloud;
  cloud.width = int(vertex->count);
  cloud.height = 1;
  if (header.binary) readBinaryBody(in, header, path, file_size, cloud);
  else readAsciiBody(in, header, path, file_size, cloud);
  return cloud;
}

}  // namespace

PointCloud readPly(const std::string& path) {
  const size_t file_size = size_t(checkCloudFile(path));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "", "cannot open for reading");
  return readPlyStream(in, path, file_size);
}

PointCloud parsePly(const std::string& bytes, const std::string& path) {
  std::istringstream in(bytes);
  return readPlyStream(in, path, bytes.size());
}

}  // namespace graspsim::perception
