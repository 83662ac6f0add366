#include "results/stats.h"

#include <algorithm>
#include <cmath>

namespace graspsim::results {

std::pair<double, double> wilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {

double logChoose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

}  // namespace

double mcnemarExact(int b, int c) {
  const int n = b + c, k = std::min(b, c);
  if (n == 0) return 1.0;
  double tail = 0;  // P(X <= k), X ~ Bin(n, 1/2)
  for (int i = 0; i <= k; ++i) tail += std::exp(logChoose(n, i) - n * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

double fisherExact(int a, int b, int c, int d) {
  const int row1 = a + b, col1 = a + c, n = a + b + c + d;
  // P(first cell = x) with the margins fixed: hypergeometric.
  const auto logP = [&](int x) {
    return logChoose(row1, x) + logChoose(n - row1, col1 - x) - logChoose(n, col1);
  };
  const double observed = logP(a);
  double p = 0;
  for (int x = std::max(0, col1 - (n - row1)); x <= std::min(row1, col1); ++x) {
    const double lp = logP(x);
    if (lp <= observed + 1e-7) p += std::exp(lp);  // the relative tolerance R's fisher.test uses
  }
  return std::min(1.0, p);
}

std::pair<double, double> newcombePaired(int both, int only1, int only2, int neither, double z) {
  const int n = both + only1 + only2 + neither;
  if (n == 0) return {-1.0, 1.0};
  const double p1 = static_cast<double>(both + only1) / n, p2 = static_cast<double>(both + only2) / n;
  const auto [l1, u1] = wilsonInterval(both + only1, n, z);
  const auto [l2, u2] = wilsonInterval(both + only2, n, z);
  // The correlation of the pairs, with Newcombe's continuity correction of its numerator.
  const double margins = static_cast<double>(both + only1) * (only2 + neither) * (both + only2) * (only1 + neither);
  const double cross = static_cast<double>(both) * neither - static_cast<double>(only1) * only2;
  const double corrected = cross > n / 2.0 ? cross - n / 2.0 : cross < 0 ? cross : 0.0;
  const double phi = margins > 0 ? corrected / std::sqrt(margins) : 0.0;
  const double d = p1 - p2;
  const double lower = d - std::sqrt(std::max(0.0, (p1 - l1) * (p1 - l1) - 2 * phi * (p1 - l1) * (u2 - p2) +
                                                       (u2 - p2) * (u2 - p2)));
  const double upper = d + std::sqrt(std::max(0.0, (p2 - l2) * (p2 - l2) - 2 * phi * (p2 - l2) * (u1 - p1) +
                                                       (u1 - p1) * (u1 - p1)));
  return {std::max(-1.0, lower), std::min(1.0, upper)};
}

std::pair<double, double> newcombeIndependent(int s1, int n1, int s2, int n2, double z) {
  if (n1 <= 0 || n2 <= 0) return {-1.0, 1.0};
  const double p1 = static_cast<double>(s1) / n1, p2 = static_cast<double>(s2) / n2, d = p1 - p2;
  const auto [l1, u1] = wilsonInterval(s1, n1, z);
  const auto [l2, u2] = wilsonInterval(s2, n2, z);
  return {std::max(-1.0, d - std::sqrt((p1 - l1) * (p1 - l1) + (u2 - p2) * (u2 - p2))),
          std::min(1.0, d + std::sqrt((u1 - p1) * (u1 - p1) + (p2 - l2) * (p2 - l2)))};
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace graspsim::results
