#pragma once
// Private: a fixed delay of N samples in a ring allocated at start-up.
#include <cstddef>
#include <vector>

namespace hil::rt {

class DelayLine {
 public:
  explicit DelayLine(std::size_t delay = 0) : ring_(delay + 1, 0.0) {}
  // Pushes the newest sample and returns the one pushed `delay` calls ago
  // (until the line has filled, the first sample stands for the ones before it).
  double push(double sample) {
    if (!primed_) {
      for (double& slot : ring_) slot = sample;
      primed_ = true;
    }
    ring_[head_] = sample;
    head_ = (head_ + 1) % ring_.size();
    return ring_[head_];
  }
  std::size_t delay() const { return ring_.size() - 1; }

 private:
  std::vector<double> ring_;
  std::size_t head_ = 0;
  bool primed_ = false;
};

}  // namespace hil::rt
