// Mesh objects (shape: mesh): triangle meshes read through assimp (.obj, .stl, .ply, .glb,
// .gltf, .dae, ...), checked, and measured once when the scenario loads.
//
//   ObjectMesh m = loadObjectMesh("models/objects/bottle.obj", {});   // throws MeshError
//
// MuJoCo 2.2 reads only OBJ and STL itself, so the scene gives it the vertices and faces inline
// (sim/scene.cc). A mesh that collides does so as its convex hull (MuJoCo's rule): a
// non-convex object needs pre-decomposed convex parts (`collision: [FILES]`).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace graspsim::scenario {

// "mesh file 'F': why", and F, the file that failed.
class MeshError : public std::runtime_error {
 public:
  MeshError(std::string file, const std::string& why)
      : std::runtime_error("mesh file '" + file + "': " + why), file_(std::move(file)) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // in the file's frame and units
  std::vector<Eigen::Vector3i> faces;     // counter-clockwise seen from outside, for a closed mesh
};

// Volume, centre of mass and inertia at unit density (1 kg/m^3) of a solid bounded by
// triangles; scaled by s, volume goes as s^3 and inertia as s^5.
struct MassProperties {
  double volume = 0.0;                                  // m^3 (file units cubed)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the centroid, file axes
};

// Limits of what a mesh file may hold (docs/architecture.md, "Resource bounds").
inline constexpr std::uintmax_t kMaxMeshFileBytes = 64u << 20;
inline constexpr std::size_t kMaxMeshVertices = 200000;
inline constexpr std::size_t kMaxMeshFaces = 400000;

// Reads every mesh of the file with its node transforms applied (a Collada file's unit too),
// triangulated, identical vertices joined, points and lines dropped. The result is z up: glTF
// (y up by its specification), Collada and FBX (their declared up axis) are turned so that their
// up is +z; OBJ, STL, PLY and other formats without a convention are taken as written. Throws MeshError naming the file when it is not a
// regular file, larger than kMaxMeshFileBytes, unreadable by assimp, has no triangles, has a
// vertex that is not finite, exceeds the limits, or is flat (no volume).
// `axes`: kAsWritten keeps the file's coordinates whatever its format declares (a robot link's
// mesh is in the link's frame, as ROS tools read it).
enum class MeshAxes { kZUp, kAsWritten };
TriangleMesh readMesh(const std::string& path, MeshAxes axes = MeshAxes::kZUp);

// readMesh once per file (path, size and modification time) in this process, shared: a robot's
// meshes are read at every scene compile.
std::shared_ptr<const TriangleMesh> readMeshCached(const std::string& path, MeshAxes axes);

// Whether MuJoCo 2.2 reads the file itself (STL, OBJ, MSH by extension); the others are given
// to it inline.
bool mujocoReadsMesh(const std::string& path);

// The mesh as MJCF's inline data: the values of a <mesh>'s `vertex` (times scale) and `face`.
struct InlineMesh {
  std::string vertex, face;
};
InlineMesh inlineMesh(const TriangleMesh& mesh, double scale = 1.0);

// Whether every edge is shared by exactly two faces that run it in opposite directions: a
// closed, consistently oriented surface, whose enclosed volume is meaningful.
bool isClosed(const TriangleMesh& mesh);

// The solid's properties by the divergence theorem (signed tetrahedra from the origin); the
// sign is made positive, so an inside-out closed mesh measures the same.
MassProperties massProperties(const std::vector<Eigen::Vector3d>& vertices,
                              const std::vector<Eigen::Vector3i>& faces);

// The convex hull's faces, as MuJoCo computes it for collision (qhull, through a one-mesh
// model), indexing mesh.vertices. Throws MeshError when qhull finds no hull (flat input).
std::vector<Eigen::Vector3i> convexHullFaces(const TriangleMesh& mesh, const std::string& file);

// A mesh object's geometry, shared by every instance of its spec.
struct ObjectMesh {
  TriangleMesh visual;                  // what is drawn (and, without parts, what collides)
  std::vector<TriangleMesh> parts;      // the convex collision parts
  bool closed = false;         // of the visual mesh
  // Of the solid the mass comes from: the visual mesh when it is closed, else its hull.
  MassProperties solid;
  double mesh_volume = 0.0;    // of the visual mesh, 0 when it is not closed
  double hull_volume = 0.0;    // of the visual mesh's convex hull
  // The most vertices on the convex hull of the visual mesh or of one part: MuJoCo 2.2 compiles
  // a mesh in time that grows with the square of this (about 2.7 s for 44 700, 45 s for
  // 189 000), and every episode compiles its scene.
  int largest_hull_vertices = 0;
  Eigen::AlignedBox3d bounds;  // of the visual mesh, file units
  // The largest distance of a vertex from the frame's z axis: the footprint radius about the
  // origin (file units).
  double radial_extent = 0.0;
  // Seen from above, about the z axis through the origin: the farthest surface at each 5-degree
  // bearing. `round` when those agree within 7% over 80% of the bearings (a bottle, a mug
  // without its handle); body_radius is their median (file units). Ground truth compares a
  // detected cylinder with this, a detected box with the bounds.
  bool round = false;
  double body_radius = 0.0;
};

// Reads and measures the visual mesh and the collision parts (each read with readMesh). Each
// file is read and measured once per process while it is unchanged, its failure included.
std::shared_ptr<const ObjectMesh> loadObjectMesh(const std::string& file, const std::vector<std::string>& part_files);

}  // namespace graspsim::scenario
