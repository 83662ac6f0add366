#include "scenario/object_mesh.h"

#include "common/mjcf_text.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>
#include <sstream>
#include <utility>

namespace graspsim::scenario {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const std::string& why) { throw MeshError(file, why); }

// A value made from one file (`variant` tells apart the ways of making it), kept for the
// process while the file's size and modification time are unchanged. A MeshError is kept too:
// a scenario that names one file for many objects reads it once, a bad file as well.
template <typename T, typename Make>
std::shared_ptr<const T> cachedForFile(const std::string& path, int variant, Make make) {
  struct Key {
    std::string path;
    int variant;
    std::uintmax_t size;
    fs::file_time_type time;
    bool operator<(const Key& o) const {
      return std::tie(path, variant, size, time) < std::tie(o.path, o.variant, o.size, o.time);
    }
  };
  struct Entry {
    std::shared_ptr<const T> value;
    std::exception_ptr error;
  };
  std::error_code ec;
  Key key{path, variant, fs::file_size(path, ec), {}};
  if (!ec) key.time = fs::last_write_time(path, ec);
  if (ec) return std::make_shared<const T>(make());  // make() reports why the file cannot be read
  static std::mutex mutex;
  static std::map<Key, Entry> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) {
      if (it->second.error) std::rethrow_exception(it->second.error);
      return it->second.value;
    }
  }
  Entry entry;
  try {
    entry.value = std::make_shared<const T>(make());
  } catch (const MeshError&) {
    entry.error = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex);
  const Entry& kept = cache.emplace(std::move(key), std::move(entry)).first->second;
  if (kept.error) std::rethrow_exception(kept.error);
  return kept.value;
}

int hullVertexCount(const std::vector<Eigen::Vector3i>& faces) {
  std::vector<int> ids;
  for (const Eigen::Vector3i& f : faces) ids.insert(ids.end(), {f[0], f[1], f[2]});
  std::sort(ids.begin(), ids.end());
  return static_cast<int>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

void checkRegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail(path, "not found");
  if (!fs::is_regular_file(status)) fail(path, "not a regular file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) fail(path, "cannot be read: " + ec.message());
  if (bytes == 0) fail(path, "is empty");
  if (bytes > kMaxMeshFileBytes) {
    fail(path, "is " + std::to_string(bytes >> 20) + " MiB, larger than the limit of " +
                   std::to_string(kMaxMeshFileBytes >> 20) + " MiB");
  }
}

// One index per position: formats with per-face normals (STL) repeat a corner once per face,
// and a closed surface is closed by positions.
void weld(TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> welded;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const auto [it, added] = index.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(welded.size()));
    if (added) welded.push_back(v);
    remap[i] = it->second;
  }
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(mesh.faces.size());
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3i g(remap[static_cast<std::size_t>(f[0])], remap[static_cast<std::size_t>(f[1])],
                            remap[static_cast<std::size_t>(f[2])]);
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) faces.push_back(g);
  }
  mesh.vertices = std::move(welded);
  mesh.faces = std::move(faces);
}

// See ObjectMesh::round. The edges are sampled, so a box of 8 vertices has its sides too.
void measureOutline(ObjectMesh& m) {
  constexpr int kBins = 72;
  std::array<double, kBins> farthest{};
  const double step = std::max(1e-9, 0.005 * m.radial_extent);
  const auto add = [&](const Eigen::Vector3d& p) {
    const double r = p.head<2>().norm();
    if (r <= 1e-12) return;
    const double bearing = std::atan2(p.y(), p.x()) + std::numbers::pi;
    const int bin = std::min(kBins - 1, static_cast<int>(bearing / (2 * std::numbers::pi) * kBins));
    farthest[static_cast<std::size_t>(bin)] = std::max(farthest[static_cast<std::size_t>(bin)], r);
  };
  for (const Eigen::Vector3i& f : m.visual.faces) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = m.visual.vertices[static_cast<std::size_t>(f[k])];
      const Eigen::Vector3d& b = m.visual.vertices[static_cast<std::size_t>(f[(k + 1) % 3])];
      const int n = std::min(1000, 1 + static_cast<int>((b - a).head<2>().norm() / step));
      for (int i = 0; i <= n; ++i) add(a + (b - a) * (double(i) / n));
    }
  }
  std::vector<double> seen;
  for (const double r : farthest) {
    if (r > 0) seen.push_back(r);
  }
  if (seen.empty()) return;
  std::sort(seen.begin(), seen.end());
  const auto at = [&](double q) { return seen[static_cast<std::size_t>(q * double(seen.size() - 1))]; };
  m.body_radius = at(0.5);
  m.round = seen.size() == kBins && at(0.1) >= 0.93 * at(0.9);
}

// Formats with an up axis of their own: glTF is y-up by its specification, and assimp turns
// Collada's and FBX's declared up axis into its own y-up. They are turned z-up (graspsim's
// world), +y onto +z; OBJ, STL, PLY and the rest have no convention and are taken as written.
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isYUpFormat(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".gltf" || ext == ".glb" || ext == ".dae" || ext == ".fbx";
}

}  // namespace

TriangleMesh readMesh(const std::string& path, MeshAxes axes) {
  checkRegularFile(path);
  Assimp::Importer importer;
  if (axes == MeshAxes::kAsWritten) importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    const std::string why = importer.GetErrorString();
    // What assimp says of a file of vertices only.
    if (why.find("No output meshes") != std::string::npos) fail(path, "has no triangles (assimp: " + why + ")");
    fail(path, "cannot be read: " + why);
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& in = *scene->mMeshes[m];
    if ((in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const int base = static_cast<int>(mesh.vertices.size());
    if (mesh.vertices.size() + in.mNumVertices > kMaxMeshVertices) {
      fail(path, "has more than " + std::to_string(kMaxMeshVertices) + " vertices");
    }
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      const aiVector3D& p = in.mVertices[v];
      const Eigen::Vector3d q(p.x, p.y, p.z);
      if (!q.allFinite()) fail(path, "vertex " + std::to_string(mesh.vertices.size()) + " is not finite");
      mesh.vertices.push_back(q);
    }
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) continue;
      if (mesh.faces.size() >= kMaxMeshFaces) fail(path, "has more than " + std::to_string(kMaxMeshFaces) + " faces");
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= in.mNumVertices) fail(path, "face " + std::to_string(f) + " names a vertex it does not have");
        t[k] = base + static_cast<int>(face.mIndices[k]);
      }
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh.faces.push_back(t);
    }
  }
  if (mesh.faces.empty()) fail(path, "has no triangles");
  if (axes == MeshAxes::kZUp && isYUpFormat(path)) {
    for (Eigen::Vector3d& v : mesh.vertices) v = Eigen::Vector3d(v.x(), -v.z(), v.y());
  }
  weld(mesh);
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& v : mesh.vertices) bounds.extend(v);
  const Eigen::Vector3d extent = bounds.sizes();
  if (extent.minCoeff() <= 1e-9 * std::max(1.0, extent.maxCoeff())) {
    std::ostringstream why;
    why << "is flat: its extents are " << extent.x() << " x " << extent.y() << " x " << extent.z()
        << " (file units); a solid object needs a volume";
    fail(path, why.str());
  }
  return mesh;
}

std::shared_ptr<const TriangleMesh> readMeshCached(const std::string& path, MeshAxes axes) {
  return cachedForFile<TriangleMesh>(path, static_cast<int>(axes), [&] { return readMesh(path, axes); });
}

bool mujocoReadsMesh(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".stl" || ext == ".obj" || ext == ".msh";
}

InlineMesh inlineMesh(const TriangleMesh& mesh, double scale) {
  InlineMesh out;
  out.vertex.reserve(mesh.vertices.size() * 60);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      if (!out.vertex.empty()) out.vertex += ' ';
      out.vertex += common::mjcf::num(v[k] * scale);
    }
  }
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      if (!out.face.empty()) out.face += ' ';
      out.face += std::to_string(f[k]);
    }
  }
  return out;
}

bool isClosed(const TriangleMesh& mesh) {
  // Each directed edge once, and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{f[k], f[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first}) == 0) return false;
  }
  return true;
}

MassProperties massProperties(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& faces) {
  // The second moment of the canonical tetrahedron (0, e1, e2, e3): C = A C0 A^T det(A) per
  // tetrahedron with columns A = (a, b, c).
  Eigen::Matrix3d C0;
  C0 << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  C0 /= 120.0;
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3i& f : faces) {
    Eigen::Matrix3d A;
    A.col(0) = vertices[static_cast<std::size_t>(f[0])];
    A.col(1) = vertices[static_cast<std::size_t>(f[1])];
    A.col(2) = vertices[static_cast<std::size_t>(f[2])];
    const double det = A.determinant();
    volume += det / 6.0;
    first += det / 24.0 * (A.col(0) + A.col(1) + A.col(2));
    second += det * A * C0 * A.transpose();
  }
  MassProperties out;
  if (volume < 0) {  // inside out: every term flips sign
    volume = -volume;
    first = -first;
    second = -second;
  }
  out.volume = volume;
  if (volume <= 0) return out;
  out.centroid = first / volume;
  const Eigen::Matrix3d about_centroid = second - volume * out.centroid * out.centroid.transpose();
  out.inertia = about_centroid.trace() * Eigen::Matrix3d::Identity() - about_centroid;
  return out;
}

std::vector<Eigen::Vector3i> convexHullFaces(const TriangleMesh& mesh, const std::string& file) {
  const std::string vertex = inlineMesh(mesh).vertex;
  // MuJoCo builds the hull of a mesh given by vertices alone; its graph lists the hull's faces
  // by the indices of the vertices it was given.
  const std::string xml = "<mujoco><asset><mesh name=\"m\" vertex=\"" + vertex +
                          "\"/></asset><worldbody><geom type=\"mesh\" mesh=\"m\"/></worldbody></mujoco>";
  static constexpr const char* kName = "graspsim_hull.xml";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, kName, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    fail(file, "cannot create the MuJoCo virtual file for its hull");
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, kName)], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kName, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (m == nullptr) fail(file, std::string("has no convex hull (MuJoCo: ") + error + ")");
  std::vector<Eigen::Vector3i> hull;
  const int adr = m->mesh_graphadr[0];
  if (adr >= 0) {
    const int* graph = m->mesh_graph + adr;
    const int numvert = graph[0], numface = graph[1];
    // numvert, numface, vert_edgeadr[numvert], vert_globalid[numvert],
    // edge_localid[numvert + 3 numface], face_globalid[3 numface]
    const int* face_globalid = graph + 2 + 3 * numvert + 3 * numface;
    for (int f = 0; f < numface; ++f) {
      hull.emplace_back(face_globalid[3 * f], face_globalid[3 * f + 1], face_globalid[3 * f + 2]);
    }
  }
  mj_deleteModel(m);
  if (hull.empty()) fail(file, "has no convex hull (qhull found none)");
  for (const Eigen::Vector3i& f : hull) {
    if (f.minCoeff() < 0 || f.maxCoeff() >= static_cast<int>(mesh.vertices.size())) {
      fail(file, "has a convex hull that names vertices it does not have");
    }
  }
  return hull;
}

std::shared_ptr<const ObjectMesh> loadObjectMesh(const std::string& file, const std::vector<std::string>& part_files) {
  const std::shared_ptr<const ObjectMesh> measured = cachedForFile<ObjectMesh>(file, 0, [&] {
    ObjectMesh m;
    m.visual = readMesh(file);
    m.closed = isClosed(m.visual);
    const std::vector<Eigen::Vector3i> hull = convexHullFaces(m.visual, file);
    m.largest_hull_vertices = hullVertexCount(hull);
    const MassProperties of_hull = massProperties(m.visual.vertices, hull);
    m.hull_volume = of_hull.volume;
    if (m.closed) {
      m.solid = massProperties(m.visual.vertices, m.visual.faces);
      m.mesh_volume = m.solid.volume;
    } else {
      m.solid = of_hull;
    }
    if (!(m.solid.volume > 0)) fail(file, "encloses no volume");
    for (const Eigen::Vector3d& v : m.visual.vertices) {
      m.bounds.extend(v);
      m.radial_extent = std::max(m.radial_extent, v.head<2>().norm());
    }
    measureOutline(m);
    return m;
  });
  struct Part {
    TriangleMesh mesh;
    int hull_vertices = 0;
  };
  auto out = std::make_shared<ObjectMesh>(*measured);
  for (const std::string& part_file : part_files) {
    const std::shared_ptr<const Part> part = cachedForFile<Part>(part_file, 0, [&] {
      Part p{readMesh(part_file), 0};
      // MuJoCo must find its hull when the scene compiles
      p.hull_vertices = hullVertexCount(convexHullFaces(p.mesh, part_file));
      return p;
    });
    out->parts.push_back(part->mesh);
    out->largest_hull_vertices = std::max(out->largest_hull_vertices, part->hull_vertices);
  }
  return out;
}

}  // namespace graspsim::scenario
