// Statistics of a batch's results.
#pragma once

#include <utility>
#include <vector>

namespace graspsim::batch {

// Wilson score interval of a binomial proportion (successes of n) at z (1.96: 95%); [0, 1] for
// n = 0. Keeps within [0, 1] and is sensible at 0 and n successes, unlike the normal
// approximation.
std::pair<double, double> wilsonInterval(int successes, int n, double z = 1.96);

// The q-quantile (0 <= q <= 1) of v by the nearest-rank rule; 0 when v is empty.
double quantile(std::vector<double> v, double q);

}  // namespace graspsim::batch
