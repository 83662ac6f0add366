// Statistics of a batch's results.
#pragma once

#include <utility>
#include <vector>

namespace graspsim::results {

// Wilson score interval of a binomial proportion (successes of n) at z (1.96: 95%); [0, 1] for
// n = 0. Keeps within [0, 1] and is sensible at 0 and n successes, unlike the normal
// approximation.
std::pair<double, double> wilsonInterval(int successes, int n, double z = 1.96);

// Exact McNemar test: the two-sided binomial p-value of `b` against `c` discordant pairs under
// p = 1/2 (1 when there are none).
double mcnemarExact(int b, int c);

// Fisher's exact test of a 2x2 table [[a, b], [c, d]]: the two-sided p-value, summing every table
// with the same margins that is no more probable than the observed one.
double fisherExact(int a, int b, int c, int d);

// Newcombe's interval (method 10: from the two Wilson intervals) of the difference p1 - p2 of
// paired proportions, from the paired table: both succeed, only 1 succeeds, only 2 succeeds,
// neither succeeds. Newcombe, Stat Med 17:2635 (1998).
std::pair<double, double> newcombePaired(int both, int only1, int only2, int neither, double z = 1.96);

// Newcombe's hybrid score interval of p1 - p2 for independent proportions s1/n1 and s2/n2.
// Newcombe, Stat Med 17:873 (1998), method 10.
std::pair<double, double> newcombeIndependent(int s1, int n1, int s2, int n2, double z = 1.96);

// The q-quantile (0 <= q <= 1) of v by the nearest-rank rule; 0 when v is empty.
double quantile(std::vector<double> v, double q);

}  // namespace graspsim::results
