// Wall-clock seconds spent in each part of the step - integration, neighbour list, each force
// engine, the reduction of the threads' forces, the guard - since the last reset: where a scene's
// time goes (tillage_bench, docs/performance.md). A clock read costs tens of nanoseconds, a step
// of the smallest scene tens of microseconds.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace tillage::dem {

class StepCosts {
 public:
  // Adds the time from its construction to its end to one part.
  class Timer {
   public:
    Timer(StepCosts& costs, size_t part) : costs_(costs), part_(part), start_(std::chrono::steady_clock::now()) {}
    ~Timer() { costs_.seconds_[part_].second += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;

   private:
    StepCosts& costs_;
    size_t part_;
    std::chrono::steady_clock::time_point start_;
  };

  // The part of this name, added (at zero) the first time it is asked for.
  size_t part(const std::string& name) {
    for (size_t k = 0; k < seconds_.size(); ++k)
      if (seconds_[k].first == name) return k;
    seconds_.emplace_back(name, 0.0);
    return seconds_.size() - 1;
  }
  Timer time(size_t part) { return Timer(*this, part); }
  // Each part's seconds, in the order the parts first ran.
  const std::vector<std::pair<std::string, double>>& seconds() const { return seconds_; }
  void reset() {
    for (auto& s : seconds_) s.second = 0.0;
  }

 private:
  std::vector<std::pair<std::string, double>> seconds_;
};

}  // namespace tillage::dem
