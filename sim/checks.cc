#include "sim/checks.h"

#include <array>
#include <cmath>
#include <utility>

namespace graspsim::sim {
namespace {

std::string geomName(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  return name != nullptr ? name : "geom " + std::to_string(geom);
}

}  // namespace

PadContacts padContacts(const World& world, int object) {
  const mjData* d = world.data();
  const SceneIds& ids = world.scene().ids();
  // By body: a mesh object touches through its convex parts.
  const mjModel* m = world.model();
  const int target = ids.object_body[object];
  PadContacts out;
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const bool first = m->geom_bodyid[g1] == target;
    if (!first && m->geom_bodyid[g2] != target) continue;
    const int other = first ? g2 : g1;
    out.left |= other == ids.pad_left_geom;
    out.right |= other == ids.pad_right_geom;
  }
  return out;
}

std::string unexpectedRobotContact(const World& world, int grasp_object) {
  return unexpectedRobotContact(world.scene(), world.data(), grasp_object);
}

std::string unexpectedRobotContact(const Scene& scene, const mjData* d, int grasp_object) {
  const mjModel* m = scene.model();
  const SceneIds& ids = scene.ids();
  const int target_body = grasp_object >= 0 ? ids.object_body[grasp_object] : -2;
  auto isFinger = [&](int body) { return body == ids.finger_left_body || body == ids.finger_right_body; };
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
    const bool r1 = scene.isRobotBody(b1), r2 = scene.isRobotBody(b2);
    if (!r1 && !r2) continue;
    if ((b2 == target_body && isFinger(b1)) || (b1 == target_body && isFinger(b2))) continue;
    // Built by appending: GCC 12 -O3 warns falsely (-Wrestrict) on a chain of '+'.
    std::string pair = "'";
    pair += geomName(m, g1);
    pair += "' vs '";
    pair += geomName(m, g2);
    pair += "'";
    return pair;
  }
  return {};
}

std::string simulationFault(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  static constexpr std::array<std::pair<int, const char*>, 4> kWarnings = {{
      {mjWARN_BADQPOS, "MuJoCo reported a bad qpos"},
      {mjWARN_BADQVEL, "MuJoCo reported a bad qvel"},
      {mjWARN_BADQACC, "MuJoCo reported a bad qacc (and reset the state)"},
      {mjWARN_BADCTRL, "MuJoCo reported a bad ctrl"},
  }};
  std::string fault;
  for (const auto& [warning, text] : kWarnings) {
    if (d->warning[warning].number > 0) {
      fault = text;
      break;
    }
  }
  for (int i = 0; i < m->nq && fault.empty(); ++i) {
    if (!std::isfinite(d->qpos[i])) fault = "qpos is not finite";
  }
  for (int i = 0; i < m->nv && fault.empty(); ++i) {
    if (!std::isfinite(d->qvel[i])) fault = "qvel is not finite";
  }
  if (fault.empty()) return fault;
  fault += " at t = ";
  fault += std::to_string(d->time);
  fault += " s";
  return fault;
}

}  // namespace graspsim::sim
