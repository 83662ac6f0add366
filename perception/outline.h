// Outlines of points in a plane: convex hull, minimum-area rectangle and circle fit, for telling
// a box's top face from a can's lid and for measuring them.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace graspsim::perception {

// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<Eigen::Vector2f> convexHull(std::vector<Eigen::Vector2f> points);

// Whether p lies inside a counter-clockwise convex polygon, at least `margin` from every edge.
bool insideConvex(const std::vector<Eigen::Vector2f>& hull, const Eigen::Vector2f& p, float margin = 0.0f);

// Area of a simple polygon (positive when counter-clockwise).
float polygonArea(const std::vector<Eigen::Vector2f>& polygon);

struct Rectangle {
  Eigen::Vector2f center = Eigen::Vector2f::Zero();
  Eigen::Vector2f axis = Eigen::Vector2f::UnitX();  // unit, along size.x()
  Eigen::Vector2f size = Eigen::Vector2f::Zero();   // full extents along axis and its left normal
};

// The smallest-area rectangle holding the hull (one side lies on a hull edge); nullopt for
// fewer than 3 hull points.
std::optional<Rectangle> minAreaRectangle(const std::vector<Eigen::Vector2f>& hull);

// Distance from p to the rectangle's boundary.
float distanceToBoundary(const Rectangle& r, const Eigen::Vector2f& p);

struct Circle {
  Eigen::Vector2f center = Eigen::Vector2f::Zero();
  float radius = 0;
};

// Algebraic least-squares circle (Kasa) through the points; nullopt for fewer than 3 points or
// collinear ones.
std::optional<Circle> fitCircle(const std::vector<Eigen::Vector2f>& points);

// RMS distance of the points to a boundary given as a distance function.
template <typename DistanceFn>
float rmsDistance(const std::vector<Eigen::Vector2f>& points, DistanceFn distance) {
  double sum = 0;
  for (const Eigen::Vector2f& p : points) sum += double(distance(p)) * double(distance(p));
  return points.empty() ? 0.0f : float(std::sqrt(sum / double(points.size())));
}

}  // namespace graspsim::perception
