#include "planner/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graspsim::planner {
namespace {

constexpr double kUnbounded = 1e12;   // s_dot^2 or s_ddot where no limit binds
constexpr double kTinyRate = 1e-9;    // |q'_j| below which joint j is at rest along the path

// q(s) and its first two derivatives with respect to the path parameter s.
struct PathPoint {
  ArmVector q, dq, ddq;
};

// C1 piecewise-cubic (Hermite) curve through the waypoints, parameterized by chord length.
class SplinePath {
 public:
  SplinePath(const std::vector<ArmVector>& waypoints, double max_blend_angle) {
    for (const ArmVector& q : waypoints) {
      if (q_.empty() || (q - q_.back()).norm() > 1e-12) q_.push_back(q);
    }
    s_.assign(q_.size(), 0.0);
    for (size_t i = 1; i < q_.size(); ++i) s_[i] = s_[i - 1] + (q_[i] - q_[i - 1]).norm();
    computeTangents(max_blend_angle);
  }

  int segments() const { return static_cast<int>(q_.size()) - 1; }
  double start(int i) const { return s_[i]; }
  double length(int i) const { return s_[i + 1] - s_[i]; }
  const ArmVector& waypoint(int i) const { return q_[i]; }
  bool stopsAt(int i) const { return stop_[i]; }

  // On segment i at sigma in [0, 1] (its start to its end).
  PathPoint at(int i, double sigma) const {
    const double h = length(i), s = sigma, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -d00, d11 = 3 * s2 - 2 * s;
    const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -e00, e11 = 6 * s - 2;
    const ArmVector &qa = q_[i], &qb = q_[i + 1], ma = h * m_out_[i], mb = h * m_in_[i + 1];
    return {h00 * qa + h10 * ma + h01 * qb + h11 * mb,
            (d00 * qa + d10 * ma + d01 * qb + d11 * mb) / h,
            (e00 * qa + e10 * ma + e01 * qb + e11 * mb) / (h * h)};
  }

 private:
  // At a gentle turn the tangent is the three-point derivative of the chord-length
  // parameterization on both sides; elsewhere (the ends, sharp turns) each segment's own
  // direction, which keeps a segment between two such waypoints straight. The motion stops at
  // the sharp turns: its direction changes there.
  void computeTangents(double max_blend_angle) {
    const ArmVector zero = ArmVector::Zero(q_.front().size());
    m_in_.assign(q_.size(), zero);
    m_out_.assign(q_.size(), zero);
    stop_.assign(q_.size(), true);
    for (int i = 0; i < segments(); ++i) {
      m_out_[i] = m_in_[i + 1] = (q_[i + 1] - q_[i]) / length(i);
    }
    for (int i = 1; i < segments(); ++i) {
      const ArmVector d_in = m_in_[i], d_out = m_out_[i];
      const double turn = std::acos(std::clamp(d_in.dot(d_out), -1.0, 1.0));
      if (turn > max_blend_angle) continue;
      const double h_in = length(i - 1), h_out = length(i);
      m_in_[i] = m_out_[i] = (h_out * d_in + h_in * d_out) / (h_in + h_out);
      stop_[i] = false;
    }
  }

  std::vector<ArmVector> q_;             // waypoints, no consecutive duplicates
  std::vector<ArmVector> m_in_, m_out_;  // tangents dq/ds arriving at and leaving each waypoint
  std::vector<bool> stop_;               // the motion is at rest at the waypoint
  std::vector<double> s_;                // path parameter at each waypoint
};

// A point of the grid along s. At a waypoint q'' (and, where the motion stops, q') differs
// between the segment arriving and the one leaving; elsewhere p_in and p_out are the same.
struct GridPoint {
  int segment;  // the one leaving the point
  double s;
  PathPoint p_in, p_out;
  bool stop;    // at a waypoint where the motion is at rest
};

struct Limits {
  ArmVector v, a;
};

// Joint j's acceleration limit at p as a bound on the path acceleration s_ddot at
// s_dot^2 = x: |q'_j s_ddot + q''_j x| <= a_j reads -half - beta x <= s_ddot <= half - beta x.
struct JointBound {
  double half, beta;
};
bool jointBound(const PathPoint& p, int j, const Limits& limits, JointBound& out) {
  const double rate = std::abs(p.dq[j]);
  if (rate < kTinyRate) return false;  // no bound on s_ddot (maxSpeedSquared bounds x instead)
  out = {limits.a[j] / rate, p.ddq[j] / p.dq[j]};
  return true;
}

// The largest s_dot^2 at b reachable from s_dot^2 = xa at a over ds with constant s_ddot within
// every joint's acceleration limit at both a (explicit) and b (implicit in xb).
double forwardBound(const PathPoint& a, double xa, const PathPoint& b, double ds,
                    const Limits& limits) {
  double u = kUnbounded;
  JointBound jb;
  for (int j = 0; j < limits.v.size(); ++j) {
    if (jointBound(a, j, limits, jb)) u = std::min(u, jb.half - jb.beta * xa);
  }
  double xb = xa + 2 * ds * u;
  // (xb - xa) / (2 ds) <= half - beta xb
  for (int j = 0; j < limits.v.size(); ++j) {
    if (!jointBound(b, j, limits, jb)) continue;
    const double gain = 1 / (2 * ds) + jb.beta;
    if (gain > 0) xb = std::min(xb, (jb.half + xa / (2 * ds)) / gain);
  }
  return std::max(0.0, xb);
}

// The largest s_dot^2 at a from which s_dot^2 = xb at b is reached over ds with constant s_ddot
// within every joint's acceleration limit at both b (explicit) and a (implicit in xa).
double backwardBound(const PathPoint& a, const PathPoint& b, double xb, double ds,
                     const Limits& limits) {
  double u = -kUnbounded;
  JointBound jb;
  for (int j = 0; j < limits.v.size(); ++j) {
    if (jointBound(b, j, limits, jb)) u = std::max(u, -jb.half - jb.beta * xb);
  }
  double xa = xb - 2 * ds * u;
  // (xb - xa) / (2 ds) >= -half - beta xa
  for (int j = 0; j < limits.v.size(); ++j) {
    if (!jointBound(a, j, limits, jb)) continue;
    const double gain = 1 / (2 * ds) - jb.beta;
    if (gain > 0) xa = std::min(xa, (jb.half + xb / (2 * ds)) / gain);
  }
  return std::max(0.0, xa);
}

// Largest s_dot^2 at p: every joint within its velocity limit and a feasible s_ddot left.
double maxSpeedSquared(const PathPoint& p, const Limits& limits) {
  double x = kUnbounded;
  for (int j = 0; j < limits.v.size(); ++j) {
    const double rate = std::abs(p.dq[j]);
    if (rate < kTinyRate) {
      if (std::abs(p.ddq[j]) > 0) x = std::min(x, limits.a[j] / std::abs(p.ddq[j]));
      continue;
    }
    x = std::min(x, std::pow(limits.v[j] / rate, 2));
    // Joint j's s_ddot interval must meet joint k's: a bound on x where their centres diverge.
    for (int k = 0; k < limits.v.size(); ++k) {
      const double rate_k = std::abs(p.dq[k]);
      if (k == j || rate_k < kTinyRate) continue;
      const double divergence = p.ddq[j] / p.dq[j] - p.ddq[k] / p.dq[k];
      if (divergence > 0) x = std::min(x, (limits.a[j] / rate + limits.a[k] / rate_k) / divergence);
    }
  }
  return x;
}

std::vector<GridPoint> makeGrid(const SplinePath& path, double resolution) {
  std::vector<GridPoint> grid;
  for (int i = 0; i < path.segments(); ++i) {
    const int n = std::max(2, static_cast<int>(std::ceil(path.length(i) / resolution)));
    for (int k = 0; k < n; ++k) {
      const double sigma = static_cast<double>(k) / n;
      const PathPoint p = path.at(i, sigma);
      const bool waypoint = k == 0 && i > 0;
      grid.push_back({i, path.start(i) + sigma * path.length(i),
                      waypoint ? path.at(i - 1, 1.0) : p, p, k == 0 && path.stopsAt(i)});
    }
  }
  const int last = path.segments() - 1;
  const PathPoint end = path.at(last, 1.0);
  grid.push_back({last, path.start(last) + path.length(last), end, end, true});
  return grid;
}

// s_dot^2 at every grid point: the largest profile that starts and ends at rest and keeps
// within the limits (forward pass at full acceleration, backward pass at full deceleration).
std::vector<double> speedProfile(const std::vector<GridPoint>& grid, const Limits& limits) {
  const size_t n = grid.size();
  std::vector<double> x(n);
  for (size_t k = 0; k < n; ++k) {
    const GridPoint& g = grid[k];
    x[k] = g.stop ? 0.0 : std::min(maxSpeedSquared(g.p_in, limits), maxSpeedSquared(g.p_out, limits));
  }
  for (size_t k = 0; k + 1 < n; ++k) {
    const double ds = grid[k + 1].s - grid[k].s;
    x[k + 1] = std::min(x[k + 1], forwardBound(grid[k].p_out, x[k], grid[k + 1].p_in, ds, limits));
  }
  for (size_t k = n - 1; k > 0; --k) {
    const double ds = grid[k].s - grid[k - 1].s;
    x[k - 1] = std::min(x[k - 1], backwardBound(grid[k - 1].p_out, grid[k].p_in, x[k], ds, limits));
  }
  return x;
}

// Knots from grid point k to k + 1 (excluding k's), the path acceleration constant between them
// and the knots at most knot_dt apart.
void appendInterval(const SplinePath& path, const GridPoint& a, const GridPoint& b, double xa,
                    double xb, double knot_dt, std::vector<sim::TrajectoryPoint>& knots) {
  const double ds = b.s - a.s, va = std::sqrt(xa), vb = std::sqrt(xb);
  if (va + vb <= 0) throw std::logic_error("timeParameterize: the speed profile stops mid-path");
  const double dt = 2 * ds / (va + vb), u = (xb - xa) / (2 * ds);
  const int m = std::max(1, static_cast<int>(std::ceil(dt / knot_dt)));
  const double t0 = knots.back().t;
  for (int k = 1; k < m; ++k) {
    const double tau = dt * k / m;
    const double s = a.s + va * tau + 0.5 * u * tau * tau;
    // An interval lies within a.segment; the last of a segment ends at its sigma = 1.
    const double sigma = std::clamp((s - path.start(a.segment)) / path.length(a.segment), 0.0, 1.0);
    const PathPoint p = path.at(a.segment, sigma);
    knots.push_back({t0 + tau, p.q, p.dq * (va + u * tau)});
  }
  knots.push_back({t0 + dt, b.p_in.q, b.p_in.dq * vb});
}

void checkArguments(const std::vector<ArmVector>& waypoints, const Limits& limits,
                    const TimeParameterizationOptions& o) {
  if (waypoints.empty()) throw std::invalid_argument("timeParameterize: no waypoints");
  for (const ArmVector& q : waypoints) {
    if (q.size() != limits.v.size() || q.size() != limits.a.size()) {
      throw std::invalid_argument("timeParameterize: waypoints and limits of different joint counts");
    }
  }
  if (!(limits.v.array() > 0).all() || !(limits.a.array() > 0).all()) {
    throw std::invalid_argument("timeParameterize: limits must be positive");
  }
  if (!(o.velocity_scale > 0 && o.velocity_scale <= 1 && o.acceleration_scale > 0 &&
        o.acceleration_scale <= 1 && o.max_blend_angle >= 0 && o.path_resolution > 0 &&
        o.knot_dt > 0)) {
    throw std::invalid_argument("timeParameterize: bad options");
  }
}

}  // namespace

sim::JointTrajectory timeParameterize(const std::vector<ArmVector>& waypoints,
                                      const ArmVector& velocity_limits,
                                      const ArmVector& acceleration_limits,
                                      const TimeParameterizationOptions& options) {
  const Limits limits{velocity_limits * options.velocity_scale,
                      acceleration_limits * options.acceleration_scale};
  checkArguments(waypoints, limits, options);
  const SplinePath path(waypoints, options.max_blend_angle);
  const ArmVector at_rest = ArmVector::Zero(waypoints.front().size());
  if (path.segments() == 0) return sim::JointTrajectory({{0.0, waypoints.front(), at_rest}});
  const std::vector<GridPoint> grid = makeGrid(path, options.path_resolution);
  const std::vector<double> x = speedProfile(grid, limits);
  std::vector<sim::TrajectoryPoint> knots;
  knots.reserve(2 * grid.size());
  knots.push_back({0.0, grid.front().p_out.q, at_rest});
  for (size_t k = 0; k + 1 < grid.size(); ++k) {
    appendInterval(path, grid[k], grid[k + 1], x[k], x[k + 1], options.knot_dt, knots);
  }
  return sim::JointTrajectory(std::move(knots));
}

}  // namespace graspsim::planner
