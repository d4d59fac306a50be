// Per-thread force and torque accumulators. A half neighbour list writes to both particles of a
// pair, so threads accumulate privately and the buffers are summed in thread order: the result is
// the same for the same thread count, run after run. Thread 0 adds straight into the particles'
// own force and torque arrays; threads 1..T-1 into buffers of their own, which the reduction adds
// and clears in one pass (a one-thread run has no buffers at all).
#pragma once

#include <vector>

#include "dem/particles.h"

namespace tillage::dem {

class ForceBuffers {
 public:
  void resize(int threads, size_t n);
  int threads() const { return threads_; }
  size_t particles() const { return particles_; }
  // Before a step's force engines: thread 0 writes into p.force / p.torque (which hold the step's
  // body and applied forces by then), and buffers left over by a step that never reached its
  // reduction are cleared.
  void begin_step(Particles& p);
  // Thread t's arrays; a thread without any (more threads than at resize(), or thread 0 before
  // begin_step) is a logic error that stops the program here rather than writing past them.
  Vec3* force(int t);
  Vec3* torque(int t);
  void zero();
  // Adds threads 1..T-1's buffers into p.force / p.torque in thread order, clearing them.
  void reduce_into(Particles& p);
  size_t bytes() const;

 private:
  size_t checked(int t) const;
  int threads_ = 0;
  size_t particles_ = 0;
  Particles* bound_ = nullptr;  // thread 0's arrays, from begin_step
  bool pending_ = false;        // handed out since the last reduction
  std::vector<std::vector<Vec3>> force_, torque_;  // threads 1..T-1
};

int omp_threads();
int omp_thread_id();

}  // namespace tillage::dem
