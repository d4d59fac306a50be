#include "dem/force_buffers.h"

#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tillage::dem {

int omp_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int omp_thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

size_t ForceBuffers::checked(int t) const {
  if (t < 0 || t >= threads())
    throw std::logic_error("force buffers: thread " + std::to_string(t) + " of a parallel region, buffers for " +
                           std::to_string(threads()) + " threads (the thread count changed without Simulation::step())");
  if (t == 0 && (bound_ == nullptr || bound_->size() != particles_))
    throw std::logic_error("force buffers: thread 0's arrays are the particles' own, bound by begin_step() for " +
                           std::to_string(particles_) + " particles");
  return static_cast<size_t>(t);
}

void ForceBuffers::resize(int threads, size_t n) {
  threads_ = threads;
  particles_ = n;
  bound_ = nullptr;
  pending_ = false;
  const size_t own = threads > 1 ? static_cast<size_t>(threads - 1) : 0;
  force_.resize(own);
  torque_.resize(own);
  for (size_t t = 0; t < own; ++t) {
    force_[t].assign(n, Vec3::Zero());
    torque_[t].assign(n, Vec3::Zero());
  }
}

void ForceBuffers::begin_step(Particles& p) {
  if (pending_) zero();
  bound_ = &p;
}

Vec3* ForceBuffers::force(int t) {
  const size_t k = checked(t);
  pending_ = true;
  return k == 0 ? bound_->force.data() : force_[k - 1].data();
}

Vec3* ForceBuffers::torque(int t) {
  const size_t k = checked(t);
  pending_ = true;
  return k == 0 ? bound_->torque.data() : torque_[k - 1].data();
}

void ForceBuffers::zero() {
  const int nt = static_cast<int>(force_.size());
#pragma omp parallel for schedule(static)
  for (int t = 0; t < nt; ++t) {
    std::fill(force_[t].begin(), force_[t].end(), Vec3::Zero());
    std::fill(torque_[t].begin(), torque_[t].end(), Vec3::Zero());
  }
  pending_ = false;
}

void ForceBuffers::reduce_into(Particles& p) {
  pending_ = false;
  const int nt = static_cast<int>(force_.size());
  if (nt == 0) return;
  const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec3 f = p.force[i], m = p.torque[i];
    for (int t = 0; t < nt; ++t) {
      f += force_[t][i];
      m += torque_[t][i];
      force_[t][i].setZero();
      torque_[t][i].setZero();
    }
    p.force[i] = f;
    p.torque[i] = m;
  }
}

size_t ForceBuffers::bytes() const {
  size_t b = 0;
  for (size_t t = 0; t < force_.size(); ++t) b += (force_[t].capacity() + torque_[t].capacity()) * sizeof(Vec3);
  return b;
}

}  // namespace tillage::dem
