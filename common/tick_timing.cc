#include "common/tick_timing.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace marblebot {

double DurationSamples::quantile(double q) const {
  if (samples_.empty()) return 0.0;
  std::vector<float> copy = samples_;
  const auto rank =
      static_cast<std::size_t>(std::clamp(std::ceil(q * static_cast<double>(copy.size())) - 1.0,
                                          0.0, static_cast<double>(copy.size() - 1)));
  std::nth_element(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(rank), copy.end());
  return copy[rank];
}

double DurationSamples::mean() const {
  if (samples_.empty()) return 0.0;
  return std::accumulate(samples_.begin(), samples_.end(), 0.0) /
         static_cast<double>(samples_.size());
}

}  // namespace marblebot
