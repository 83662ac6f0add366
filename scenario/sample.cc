// Sampling: one concrete draw of a scenario (scenario::sample), documented at sample() in
// scenario.h.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "common/seeds.h"
#include "scenario/object_mesh.h"
#include "scenario/sample.h"

namespace graspsim::scenario {

using common::deriveSeed;
using common::SeedStream;

int SceneInstance::targetIndex() const {
  if (!scenario) return -1;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == scenario->task.target) return static_cast<int>(i);
  }
  return -1;
}

namespace {

constexpr int kPlacementTries = 1000;
constexpr double kMinGap = 0.005;  // between footprints, m: objects must not touch at start

std::mt19937_64 seededRng(uint64_t seed) { return std::mt19937_64(deriveSeed(seed, SeedStream::kSceneSample, 0)); }

// Draws within the support validated at load: a normal is truncated to mean +- 3 sigma by
// redrawing. A degenerate distribution consumes no random numbers.
double draw(const Distribution& d, std::mt19937_64& rng) {
  if (d.kind == Distribution::Kind::kFixed || d.lo() == d.hi()) return d.a;
  for (int i = 0; i < 100; ++i) {
    const double v = d.sample(rng);
    if (v >= d.lo() && v <= d.hi()) return v;
  }
  return d.a;  // unreachable in practice: 100 draws outside 3 sigma
}

// Draws an object's shape and material; the order is documented at sample() in the header.
ObjectInstance drawObjectShape(const ObjectSpec& spec, std::mt19937_64& rng) {
  ObjectInstance o;
  o.name = spec.name;
  o.shape = spec.shape;
  o.rgba = spec.rgba;
  if (spec.shape == ShapeKind::kCylinder) {
    o.radius = draw(spec.radius, rng);
    o.height = draw(spec.height, rng);
  } else if (spec.shape == ShapeKind::kBox) {
    const double x = draw(spec.size_xy[0], rng), y = draw(spec.size_xy[1], rng);
    o.height = draw(spec.height, rng);
    o.size = Eigen::Vector3d(x, y, o.height);
  } else {
    o.mesh = spec.mesh;
    o.scale = draw(spec.scale, rng);
    o.size = spec.mesh->bounds.sizes() * o.scale;
    o.height = o.size.z();
  }
  if (spec.density) {
    const double s = o.scale;
    o.mass = draw(*spec.density, rng) * spec.mesh->solid.volume * s * s * s;
  } else {
    o.mass = draw(spec.mass, rng);
  }
  o.friction = draw(spec.friction, rng);
  return o;
}

double footprintRadius(const ObjectInstance& o) {
  if (o.shape == ShapeKind::kCylinder) return o.radius;
  if (o.shape == ShapeKind::kMesh) return o.mesh->radial_extent * o.scale;
  return 0.5 * std::hypot(o.size.x(), o.size.y());
}

struct Footprint {
  Eigen::Vector2d centre;
  double radius;
};

bool onTable(const TableSpec& t, const Footprint& f) {
  return std::abs(f.centre.x() - t.center_xy[0]) + f.radius <= t.size[0] / 2 &&
         std::abs(f.centre.y() - t.center_xy[1]) + f.radius <= t.size[1] / 2;
}

bool clearOf(const std::vector<Footprint>& placed, const Footprint& f) {
  return std::all_of(placed.begin(), placed.end(), [&](const Footprint& other) {
    return (other.centre - f.centre).norm() >= other.radius + f.radius + kMinGap;
  });
}

Footprint placeOnTable(const Scenario& s, const ObjectSpec& spec, const std::string& name, double radius,
                       const std::vector<Footprint>& placed, std::mt19937_64& rng) {
  for (int i = 0; i < kPlacementTries; ++i) {
    // y before x: the order in which GCC evaluated the arguments of the former
    // Vector2d(draw(x), draw(y)), kept explicit so that instances do not change.
    const double y = draw(spec.xy[1], rng);
    const double x = draw(spec.xy[0], rng);
    const Footprint f{Eigen::Vector2d(x, y), radius};
    if (onTable(s.table, f) && clearOf(placed, f)) return f;
  }
  std::string message = s.file + ": cannot place object '";
  message.append(name);
  message.append("' on the table clear of the others after " + std::to_string(kPlacementTries) + " tries");
  throw SampleError(message);
}

// The body frame `above` the table top at the footprint's centre, turned by yaw.
Eigen::Isometry3d uprightPose(const Footprint& f, double table_height, double above, double yaw_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(f.centre.x(), f.centre.y(), table_height + above));
  X.rotate(Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  return X;
}

Eigen::Vector3d drawPoint(const std::array<Distribution, 3>& p, std::mt19937_64& rng) {
  const double x = draw(p[0], rng), y = draw(p[1], rng), z = draw(p[2], rng);
  return {x, y, z};
}

}  // namespace

// Optical frame looking from eye at target: z forward, x = z cross world-up (image right),
// y = z cross x (image down), so world up is image up. Looking straight down or up there is
// no horizon; world +x is then taken as image up.
Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (z.cross(up).norm() < 1e-6) up = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = z.cross(up).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

namespace {

CameraInstance drawCamera(const Scenario& s, const CameraSpec& spec, std::mt19937_64& rng) {
  CameraInstance c;
  c.name = spec.name;
  c.width = spec.width;
  c.height = spec.height;
  c.fovy_deg = spec.fovy_deg;
  c.near = spec.near;
  c.far = spec.far;
  c.shadows = spec.shadows;
  c.noise = spec.noise;
  const Eigen::Vector3d eye = drawPoint(spec.position, rng);
  c.X_WC.translation() = eye;
  if (spec.quaternion) {
    c.X_WC.linear() = spec.quaternion->toRotationMatrix();
  } else if (spec.look_at) {
    const Eigen::Vector3d target = drawPoint(*spec.look_at, rng);
    if ((target - eye).norm() < 1e-9) {
      throw SampleError(s.file + ": camera '" + spec.name + "' looks at its own position");
    }
    c.X_WC.linear() = lookAtRotation(eye, target);
  }
  return c;
}

// The number of copies of an object: first draw for a counted object, none for lo == hi.
int drawCount(const ObjectSpec& spec, std::mt19937_64& rng) {
  if (!spec.count) return 1;
  const auto [lo, hi] = *spec.count;
  if (lo >= hi) return lo;
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace

// Draw order (documented at sample() in the header): each object in file order
// (its count, then per copy see drawObjectShape, y, x per try, yaw); each camera in file order
// (position x, y, z, then look_at x, y, z).
SceneInstance sample(const Scenario& scenario, uint64_t seed) {
  std::mt19937_64 rng = seededRng(seed);
  SceneInstance inst;
  inst.scenario = &scenario;
  inst.seed = seed;
  std::vector<Footprint> placed;
  for (size_t i = 0; i < scenario.objects.size(); ++i) {
    const ObjectSpec& spec = scenario.objects[i];
    const int copies = drawCount(spec, rng);
    for (int k = 1; k <= copies; ++k) {
      ObjectInstance o = drawObjectShape(spec, rng);
      o.spec = static_cast<int>(i);
      if (spec.count) o.name = spec.name + "_" + std::to_string(k);
      const Footprint f = placeOnTable(scenario, spec, o.name, footprintRadius(o), placed, rng);
      placed.push_back(f);
      // A mesh's frame is its file's origin: its lowest vertex goes on the table.
      const double centre_z = o.mesh ? -o.mesh->bounds.min().z() * o.scale : o.height / 2;
      o.X_WO = uprightPose(f, scenario.table.height, centre_z, draw(spec.yaw_deg, rng));
      inst.objects.push_back(std::move(o));
    }
  }
  for (const CameraSpec& spec : scenario.cameras) {
    inst.cameras.push_back(drawCamera(scenario, spec, rng));
  }
  return inst;
}

}  // namespace graspsim::scenario
