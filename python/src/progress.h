// Running a C++ call with the GIL released, while the calling thread reports
// the progress to the Python callback and watches for Ctrl-C.
//
// The library calls its callback from whichever thread runs the work (TBB's
// workers with Parallel_tag), where no Python code may run.  So the call runs
// in a thread of its own; its callback only stores the advancement, wakes
// the calling thread and returns whether to go on.  The calling thread waits
// with the GIL released, woken by each new advancement (so that a short run
// still hears the callback's answer before it ends) and every few
// milliseconds, to call the Python callback with the latest advancement and
// to run Python's signal handlers (PyErr_CheckSignals).  A
// callback returning False, or raising, and a KeyboardInterrupt all set the
// flag that makes the library's callback return false: the library then
// stops at its next check, and the call returns its interrupted result or
// raises the exception once the thread has ended.
#ifndef FEATURE_CURVES_PYTHON_PROGRESS_H
#define FEATURE_CURVES_PYTHON_PROGRESS_H

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace feature_curves_python {

namespace py = pybind11;

class Progress_relay
{
public:
  /// `callback`: None or a callable taking the advancement in [0, 1]; it
  /// stops the run by returning False (None and other values go on).
  explicit Progress_relay(py::object callback) : m_callback(std::move(callback)) {}

  /// The callback handed to the library, safe to call from any thread.
  std::function<bool(double)> library_callback()
  {
    return [this](double advancement) {
      {
        // Under the lock, so that the wake-up cannot fall between the calling
        // thread's check of the advancement and its wait.
        std::lock_guard<std::mutex> lock(m_mutex);
        m_advancement.store(advancement, std::memory_order_relaxed);
      }
      m_wake.notify_one();
      return !m_stop.load(std::memory_order_relaxed);
    };
  }

  /// Runs `work(callback)` in another thread with the GIL released and
  /// returns its result; rethrows what it threw, or the Python exception of
  /// the callback or of a signal handler.  Called with the GIL held.
  template <class Work>
  auto run(Work&& work) -> decltype(work(std::function<bool(double)>()))
  {
    typedef decltype(work(std::function<bool(double)>())) Result;
    std::optional<Result> result;
    std::exception_ptr failure;
    bool finished = false;
    const std::function<bool(double)> callback = library_callback();
    const bool reporting = !m_callback.is_none(); // else only the signals are polled
    std::thread worker([&] {
      try {
        result.emplace(work(callback));
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m_mutex);
      finished = true;
      m_wake.notify_one();
    });
    for (bool over = false; !over;) {
      {
        py::gil_scoped_release release;
        std::unique_lock<std::mutex> lock(m_mutex);
        m_wake.wait_for(lock, std::chrono::milliseconds(m_poll_milliseconds), [&] {
          return finished || (reporting && !m_stop.load() && m_advancement.load(std::memory_order_relaxed) != m_reported);
        });
        over = finished;
      }
      poll();
    }
    worker.join();
    if (m_error) {
      m_error->restore();
      throw py::error_already_set();
    }
    if (failure) std::rethrow_exception(failure);
    return std::move(*result);
  }

  /// Whether the run was asked to stop (by the callback or a signal).
  bool stopped() const { return m_stop.load(); }

private:
  // With the GIL held: the signal handlers, then the callback with the
  // latest advancement if it moved.  Never throws: the first exception is
  // kept for after the thread has ended.
  void poll()
  {
    if (m_stop.load()) return;
    if (PyErr_CheckSignals() != 0) { // KeyboardInterrupt, or what another handler raised
      m_stop.store(true);
      m_error.emplace(); // takes the pending exception
      return;
    }
    const double advancement = m_advancement.load(std::memory_order_relaxed);
    if (m_callback.is_none() || advancement < 0 || advancement == m_reported) return;
    m_reported = advancement;
    try {
      const py::object answer = m_callback(advancement);
      if (answer.ptr() == Py_False) m_stop.store(true);
    } catch (py::error_already_set& e) {
      m_stop.store(true);
      m_error.emplace(std::move(e));
    }
  }

  py::object m_callback;
  std::atomic<double> m_advancement{-1.0};
  std::atomic<bool> m_stop{false};
  std::mutex m_mutex;            // guards the wake-ups of the calling thread
  std::condition_variable m_wake; // a new advancement, or the end of the run
  double m_reported = -1.0;
  std::optional<py::error_already_set> m_error;
  int m_poll_milliseconds = 10;
};

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PROGRESS_H
