#pragma once
// Summary statistics of a set of non-negative errors, as the toolbox's results writer reports them.
#include <cstddef>
#include <limits>
#include <vector>

namespace coral::eval {

struct ErrorStatistics {
  std::size_t count = 0;
  // NaN when count == 0.
  double rmse = std::numeric_limits<double>::quiet_NaN();    // sqrt(mean(e^2))
  double mean = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();  // mean of the two middle values for even counts
  double max = std::numeric_limits<double>::quiet_NaN();
};

ErrorStatistics errorStatistics(const std::vector<double>& errors);

}  // namespace coral::eval
