#include "scenario/objects.h"

namespace graspsim::scenario {

const char* shapeName(ShapeKind shape) {
  switch (shape) {
    case ShapeKind::kCylinder: return "cylinder";
    case ShapeKind::kBox: return "box";
    case ShapeKind::kMesh: return "mesh";
  }
  return "cylinder";
}

}  // namespace graspsim::scenario
