// SPDX-License-Identifier: GPL-3.0-or-later
// Progress reporting and interruption through the user's `callback`, following
// the pattern of CGAL's `jet_estimate_normals`: the callback receives the
// advancement of the whole run in [0, 1] and stops the run by returning false.
// Under `Parallel_tag` it is called from one of the worker threads, never from
// two at once.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PROGRESS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PROGRESS_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>

namespace CGAL {
namespace Feature_curves {
namespace internal {

class Progress
{
public:
  // The callback is copied: CGAL 5.5's `choose_parameter` may hand out a
  // reference to a temporary.
  explicit Progress(std::function<bool(double)> callback = {})
    : m_callback(std::move(callback))
  {}

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Starts a step of `size` items that covers [begin, end) of the whole run.
  void start_step(std::size_t size, double begin, double end)
  {
    m_size = std::max<std::size_t>(size, 1);
    m_begin = begin;
    m_end = end;
    m_done.store(0);
    m_report_every = std::max<std::size_t>(m_size / 256, 1);
    report(begin);
  }

  // Counts `n` items done; calls the callback now and then.  Returns false once
  // the run is interrupted.  Safe to call from several threads.
  bool advance(std::size_t n = 1)
  {
    if (m_interrupted.load(std::memory_order_relaxed)) return false;
    if (!m_callback) return true;
    const std::size_t before = m_done.fetch_add(n, std::memory_order_relaxed);
    if ((before + n) / m_report_every != before / m_report_every) {
      const double fraction = std::min(1.0, double(before + n) / double(m_size));
      report(m_begin + (m_end - m_begin) * fraction);
    }
    return !m_interrupted.load(std::memory_order_relaxed);
  }

  // Reports an absolute advancement; returns false once interrupted.
  bool report(double advancement)
  {
    if (!m_callback || m_interrupted.load()) return !m_interrupted.load();
    std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
    if (lock.owns_lock() && !m_callback(std::min(1.0, std::max(0.0, advancement))))
      m_interrupted.store(true);
    return !m_interrupted.load();
  }

  bool interrupted() const { return m_interrupted.load(); }

private:
  std::function<bool(double)> m_callback;
  std::mutex m_mutex;
  std::atomic<bool> m_interrupted{false};
  std::atomic<std::size_t> m_done{0};
  std::size_t m_size = 1;
  std::size_t m_report_every = 1;
  double m_begin = 0.0;
  double m_end = 1.0;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PROGRESS_H
