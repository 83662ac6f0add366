#include "perception/ply_io.h"

#include <bit>
#include <cstring>
#include <fstream>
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
  ScalarType type = ScalarType::kFloat32;
};

struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
  bool has_list = false;  // list properties make records variable-sized: only skippable in ascii
};

struct Header {
  bool binary = false;
  std::vector<Element> elements;
  int line = 0;  // lines consumed by the header, so body errors can name their line
};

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
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const std::string where = std::to_string(header.line);
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format == "binary_little_endian") header.binary = true;
      else if (format != "ascii") fail(path, where, "unsupported format '" + format + "' (ascii, binary_little_endian)");
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      long long count = -1;
      if (!(words >> element.name >> count) || count < 0) fail(path, where, "malformed element line");
      element.count = size_t(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(path, where, "property before any element");
      std::string type_name, name;
      words >> type_name;
      if (type_name == "list") {
        header.elements.back().has_list = true;
        continue;
      }
      Property property;
      if (!(words >> property.name) || !parseScalarType(type_name, property.type)) {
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
      if (vertex.properties[c].name == kWanted[w]) layout.column[w] = int(c);
    }
  }
  if (layout.column[0] < 0 || layout.column[1] < 0 || layout.column[2] < 0) {
    fail(path, "", "vertex element lacks x, y or z");
  }
  return layout;
}

void storeVertex(const double* values, const VertexLayout& layout, PointCloud& cloud, size_t i) {
  cloud.points[i] = Eigen::Vector3f(float(values[layout.column[0]]), float(values[layout.column[1]]),
                                    float(values[layout.column[2]]));
  if (layout.has_color()) {
    cloud.colors[i] = {uint8_t(values[layout.column[3]]), uint8_t(values[layout.column[4]]),
                       uint8_t(values[layout.column[5]])};
  }
}

void readAsciiBody(std::istream& in, const Header& header, const std::string& path, PointCloud& cloud) {
  int line_number = header.line;
  std::string line;
  std::vector<double> values;
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    const VertexLayout layout = is_vertex ? vertexLayout(element, path) : VertexLayout{};
    for (size_t i = 0; i < element.count; ++i) {
      ++line_number;
      if (!std::getline(in, line)) {
        fail(path, std::to_string(line_number), "file ends at " + element.name + " " + std::to_string(i) +
                                                     " of " + std::to_string(element.count));
      }
      if (!is_vertex) continue;
      std::istringstream words(line);
      values.assign(element.properties.size(), 0.0);
      for (double& v : values) {
        if (!(words >> v)) fail(path, std::to_string(line_number), "vertex " + std::to_string(i) + ": expected " +
                                                                       std::to_string(values.size()) + " numbers");
      }
      storeVertex(values.data(), layout, cloud, i);
    }
    if (is_vertex) return;  // later elements (faces ...) are not needed
  }
}

void readBinaryBody(std::istream& in, const Header& header, const std::string& path, PointCloud& cloud) {
  std::vector<char> record;
  std::vector<double> values;
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    if (element.has_list) fail(path, "", "binary element '" + element.name + "' with list properties before the vertices");
    size_t record_size = 0;
    for (const Property& p : element.properties) record_size += byteSize(p.type);
    if (!is_vertex) {
      in.seekg(std::streamoff(record_size * element.count), std::ios::cur);
      continue;
    }
    const VertexLayout layout = vertexLayout(element, path);
    record.resize(record_size);
    values.resize(element.properties.size());
    for (size_t i = 0; i < element.count; ++i) {
      if (!in.read(record.data(), std::streamsize(record_size))) {
        fail(path, "vertex " + std::to_string(i), "file truncated (" + std::to_string(element.count) + " vertices declared)");
      }
      size_t offset = 0;
      for (size_t c = 0; c < values.size(); ++c) {
        values[c] = decode(element.properties[c].type, record.data() + offset);
        offset += byteSize(element.properties[c].type);
      }
      storeVertex(values.data(), layout, cloud, i);
    }
    return;
  }
}

}  // namespace

void writePly(const std::string& path, const PointCloud& cloud) {
  const bool with_color = cloud.colors.size() == cloud.points.size() && !cloud.points.empty();
  size_t finite = 0;
  for (const auto& p : cloud.points) finite += isFinite(p);

  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "", "cannot open for writing");
  out << "ply\nformat binary_little_endian 1.0\ncomment written by graspsim\nelement vertex " << finite
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (with_color) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "end_header\n";
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (!isFinite(cloud.points[i])) continue;
    out.write(reinterpret_cast<const char*>(cloud.points[i].data()), 3 * sizeof(float));
    if (with_color) out.write(reinterpret_cast<const char*>(cloud.colors[i].data()), 3);
  }
  if (!out) fail(path, "", "write failed");
}

PointCloud readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "", "cannot open for reading");
  const Header header = readHeader(in, path);
  const Element* vertex = nullptr;
  for (const Element& e : header.elements) {
    if (e.name == "vertex") vertex = &e;
  }
  if (vertex == nullptr) fail(path, "", "no 'vertex' element");

  PointCloud cloud;
  cloud.width = int(vertex->count);
  cloud.height = 1;
  cloud.points.resize(vertex->count);
  if (vertexLayout(*vertex, path).has_color()) cloud.colors.resize(vertex->count);
  if (header.binary) readBinaryBody(in, header, path, cloud);
  else readAsciiBody(in, header, path, cloud);
  return cloud;
}

}  // namespace graspsim::perception
