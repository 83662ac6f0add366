#include "planner/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace graspsim::planner {

namespace {

std::string geomName(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  return name != nullptr ? name : "geom " + std::to_string(geom);
}

bool excludedByModel(const mjModel* m, int body1, int body2) {
  // MuJoCo's rules (mj_collision): bodies welded together, a body and its parent, <exclude>.
  const int weld1 = m->body_weldid[body1], weld2 = m->body_weldid[body2];
  if (weld1 == weld2) return true;
  const int parent1 = m->body_weldid[m->body_parentid[weld1]];
  const int parent2 = m->body_weldid[m->body_parentid[weld2]];
  if (!mjDISABLED(mjDSBL_FILTERPARENT) && weld1 != 0 && weld2 != 0 &&
      (weld1 == parent2 || weld2 == parent1)) {
    return true;
  }
  // MuJoCo 2.2 encodes an <exclude> as ((body1 + 1) << 16) + body2 + 1, body1 < body2.
  const int lo = std::min(body1, body2), hi = std::max(body1, body2);
  for (int i = 0; i < m->nexclude; ++i) {
    if (m->exclude_signature[i] == ((lo + 1) << 16) + hi + 1) return true;
  }
  return false;
}

bool compatible(const mjModel* m, int g1, int g2) {
  return (m->geom_contype[g1] & m->geom_conaffinity[g2]) || (m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

void setPose(mjData* d, int geom, const Eigen::Isometry3d& X) {
  Eigen::Map<Eigen::Vector3d>(d->geom_xpos + 3 * geom) = X.translation();
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * geom) = X.linear();
}

}  // namespace

CollisionChecker::CollisionChecker(PlanningScene planning_scene)
    : planning_scene_(std::move(planning_scene)),
      lower_(scene().armLowerLimits()),
      upper_(scene().armUpperLimits()) {
  listPairs();
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::listPairs() {
  const mjModel* m = scene().model();
  const sim::SceneIds& ids = scene().ids();
  const PlanningScene& ps = planning_scene_;
  const AllowedCollisions& acm = ps.allowedCollisions();
  const int held = ps.attached() ? ids.object_geom[ps.attached()->object] : -1;
  const std::vector<int> gripper = ps.gripperBodies();

  std::vector<int> robot, world;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    if (g == held) continue;
    (scene().isRobotBody(m->geom_bodyid[g]) ? robot : world).push_back(g);
  }
  auto add = [&](int g1, int g2, double allowed_depth = 0.0, bool self = false) {
    const int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
    if (!compatible(m, g1, g2) || acm.allowed(b1, b2)) return;
    const int t1 = m->geom_type[g1], t2 = m->geom_type[g2];
    if (mjCOLLISIONFUNC[std::min(t1, t2)][std::max(t1, t2)] == nullptr) return;
    pairs_.push_back({g1, g2, allowed_depth, self});
  };
  // Most invalid states touch the table or an object: those pairs first, so checks stop early.
  for (int w : world) {
    for (int r : robot) {
      if (m->body_weldid[m->geom_bodyid[r]] != 0) add(r, w);  // the base never moves
    }
  }
  if (held >= 0) {
    for (int w : world) {
      const bool object = std::find(ids.object_geom.begin(), ids.object_geom.end(), w) != ids.object_geom.end();
      add(held, w, object ? 2 * ps.padding() : 0.0);
    }
    for (int r : robot) {
      const int b = m->geom_bodyid[r];
      if (m->body_weldid[b] == 0) continue;
      // Self pairs for clearance: the held object always sits near the wrist.
      if (std::find(gripper.begin(), gripper.end(), b) == gripper.end()) add(held, r, 0.0, true);
    }
  }
  for (std::size_t i = 0; i < robot.size(); ++i) {
    for (std::size_t j = i + 1; j < robot.size(); ++j) {
      const int b1 = m->geom_bodyid[robot[i]], b2 = m->geom_bodyid[robot[j]];
      if (b1 != b2 && !excludedByModel(m, b1, b2)) add(robot[i], robot[j], 0.0, true);
    }
  }
}

long CollisionChecker::checks() const { return checks_.load(); }

void CollisionChecker::placeGeoms(const ArmVector& q, mjData* d) const {
  const sim::SceneIds& ids = scene().ids();
  for (int i = 0; i < q.size(); ++i) d->qpos[ids.arm_qpos[i]] = q[i];
  d->qpos[ids.finger_left_qpos] = d->qpos[ids.finger_right_qpos] = 0.5 * planning_scene_.gripperWidth();
  mj_kinematics(scene().model(), d);  // positions only: places the geoms
  placeObjects(d);
}

void CollisionChecker::placeObjects(mjData* d) const {
  const sim::SceneIds& ids = scene().ids();
  for (int i = 0; i < planning_scene_.objectCount(); ++i) {
    setPose(d, ids.object_geom[i], planning_scene_.objectPose(i));
  }
  if (const auto& held = planning_scene_.attached()) {
    setPose(d, ids.object_geom[held->object], sim::sitePose(scene().model(), d, ids.tcp_site) * held->X_TO);
  }
}

void CollisionChecker::requireArmSize(const ArmVector& q) const {
  if (q.size() != lower_.size()) {
    throw std::logic_error("CollisionChecker: " + std::to_string(q.size()) + " joint values for an arm of " +
                           std::to_string(lower_.size()));
  }
}

double CollisionChecker::clearance(const ArmVector& q, double max_distance) const {
  requireArmSize(q);
  const WorldPool::Lease lease(planning_scene_.worlds());
  const mjModel* m = scene().model();
  mjData* d = lease.world()->data();
  placeGeoms(q, d);
  mjContact contacts[mjMAXCONPAIR];
  double nearest = max_distance;
  for (const GeomPair& pair : pairs_) {
    if (pair.self) continue;
    int g1 = pair.geom1, g2 = pair.geom2;
    const Eigen::Map<const Eigen::Vector3d> p1(d->geom_xpos + 3 * g1), p2(d->geom_xpos + 3 * g2);
    const double r1 = m->geom_rbound[g1], r2 = m->geom_rbound[g2];
    if (r1 > 0 && r2 > 0 && (p1 - p2).norm() > r1 + r2 + nearest) continue;
    if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
    const int n = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]](m, d, contacts, g1, g2, nearest);
    for (int c = 0; c < n; ++c) nearest = std::min(nearest, contacts[c].dist + pair.allowed_depth);
  }
  return nearest;
}

bool CollisionChecker::isValid(const ArmVector& q, std::string* why) const {
  requireArmSize(q);
  for (int i = 0; i < q.size(); ++i) {
    if (q[i] < lower_[i] || q[i] > upper_[i]) {
      if (why != nullptr) *why = "joint " + std::to_string(i) + " outside its limits";
      return false;
    }
  }
  ++checks_;
  const WorldPool::Lease lease(planning_scene_.worlds());
  const mjModel* m = scene().model();
  mjData* d = lease.world()->data();
  placeGeoms(q, d);
  mjContact contacts[mjMAXCONPAIR];
  int hit = -1;
  for (std::size_t k = 0; k < pairs_.size() && hit < 0; ++k) {
    int g1 = pairs_[k].geom1, g2 = pairs_[k].geom2;
    const Eigen::Map<const Eigen::Vector3d> p1(d->geom_xpos + 3 * g1), p2(d->geom_xpos + 3 * g2);
    // MuJoCo's own prefilter; a plane's bound is 0 (unbounded) and always passes.
    const double r1 = m->geom_rbound[g1], r2 = m->geom_rbound[g2];
    if (r1 > 0 && r2 > 0 && (p1 - p2).norm() > r1 + r2) continue;
    if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
    // Margin 0: the planning model's geoms have none; padding is in their sizes.
    const int n = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]](m, d, contacts, g1, g2, 0.0);
    for (int c = 0; c < n && hit < 0; ++c) {
      if (contacts[c].dist < -pairs_[k].allowed_depth) hit = static_cast<int>(k);
    }
  }
  if (hit < 0) return true;
  if (why != nullptr) {
    // Built by appending: GCC 12 -O3 warns falsely (-Wrestrict) on a chain of '+'.
    std::string pair = "'";
    pair += geomName(m, pairs_[hit].geom1);
    pair += "' vs '";
    pair += geomName(m, pairs_[hit].geom2);
    pair += "'";
    *why = pair;
  }
  return false;
}

std::vector<ArmVector> sampleValidConfigurations(const CollisionChecker& checker, int n,
                                                 std::mt19937_64& rng) {
  const sim::Scene& scene = checker.scene();
  sim::World world(checker.planningScene().modelPtr());
  const double table_top = scene.instance().scenario->table.height;
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi),
      above_horizontal(-std::numbers::pi, 0.0);
  std::vector<ArmVector> out;
  const long max_draws = 100000 + 2000L * n;
  for (long draw = 0; static_cast<int>(out.size()) < n; ++draw) {
    if (draw == max_draws) {
      throw NoValidConfiguration("found " + std::to_string(out.size()) + " of " + std::to_string(n) +
                                 " collision-free arm configurations above the table top (z = " +
                                 std::to_string(table_top) + " m) in " + std::to_string(max_draws) +
                                 " random draws: can the arm clear the table from its base?");
    }
    ArmVector q(scene.armDof());
    for (int i = 0; i < q.size(); ++i) q[i] = i == 1 ? above_horizontal(rng) : angle(rng);
    if (!checker.isValid(q)) continue;
    world.setArmQ(q);
    world.forward();
    // Body origins from the upper arm on (base and shoulder sit at the base height).
    bool above = true;
    for (int b = scene.ids().first_robot_body + 2; b <= scene.ids().last_robot_body; ++b) {
      above &= world.data()->xpos[3 * b + 2] > table_top + 0.02;
    }
    if (above) out.push_back(q);
  }
  return out;
}

}  // namespace graspsim::planner
