// The progress bar of the `feature_curves` tool, fed by the library's
// `callback` named parameter.
//
// The library calls the callback from whichever thread advances the run (a TBB
// worker under Parallel_tag), never from two at once; `update()` only stores
// the value in an atomic (and, in LINES style, wakes the bar's thread when a
// tenth is passed).  A thread of the bar's own draws it a few times a second,
// so that drawing never slows the workers down and the bar moves on (its
// clock) in phases that report little.
#ifndef FEATURE_CURVES_TOOL_PROGRESS_BAR_H
#define FEATURE_CURVES_TOOL_PROGRESS_BAR_H

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>

namespace feature_curves_tool {

class Progress_bar
{
public:
  /// How the bar is drawn.
  enum class Style
  {
    TERMINAL, ///< redrawn in place with '\r', erased at the end
    LINES     ///< one line per tenth of the run (10% to 100%), for logs and pipes
  };

  /// Draws on `os` once `delay_seconds` have passed (nothing at all for a
  /// shorter run), then every `interval_seconds`.
  Progress_bar(std::ostream& os, Style style, double delay_seconds, double interval_seconds = 0.1)
    : m_os(os), m_style(style), m_delay(delay_seconds), m_interval(interval_seconds),
      m_start(std::chrono::steady_clock::now()), m_thread([this] { loop(); })
  {}

  Progress_bar(const Progress_bar&) = delete;
  Progress_bar& operator=(const Progress_bar&) = delete;

  ~Progress_bar() { finish(false); }

  /// Records the advancement in [0, 1]; callable from any thread.
  void update(double advancement)
  {
    if (!(advancement >= 0)) advancement = 0;
    advancement = std::min(advancement, 1.0);
    double current = m_advancement.load();
    while (advancement > current) {
      if (m_advancement.compare_exchange_weak(current, advancement)) {
        if (m_style == Style::LINES && tenth_of(advancement) > tenth_of(current)) m_wake.notify_all();
        return;
      }
    }
  }

  /// Stops the drawing thread.  In TERMINAL style the bar is erased; in LINES
  /// style a run that `completed` after the delay ends with the lines of the
  /// tenths not yet printed, up to 100%.
  void finish(bool completed)
  {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      if (m_stopping) return;
      m_stopping = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable()) m_thread.join();
    if (m_style == Style::TERMINAL) {
      if (m_drawn) m_os << '\r' << std::string(m_last_width, ' ') << '\r' << std::flush;
    } else if (completed && elapsed() >= m_delay) {
      draw_tenths(10, elapsed());
    }
  }

  /// Whether the bar was drawn at least once.
  bool drawn() const { return m_drawn; }

  /// The bar for an advancement and a time: "[########            ]  40%  1.2 s".
  static std::string text(double advancement, double seconds, int width = 30)
  {
    advancement = std::min(1.0, std::max(0.0, advancement));
    const int full = int(std::floor(advancement * width + 1e-9));
    std::ostringstream s;
    s << "feature_curves [" << std::string(std::size_t(full), '#') << std::string(std::size_t(width - full), ' ')
      << "] ";
    const int percent = int(std::floor(100 * advancement + 1e-9));
    if (percent < 100) s << ' ';
    if (percent < 10) s << ' ';
    s << percent << "%  ";
    char time[32];
    std::snprintf(time, sizeof(time), "%.1f s", seconds);
    s << time;
    return s.str();
  }

private:
  static int tenth_of(double advancement) { return int(std::floor(10 * advancement + 1e-9)); }

  double elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }

  void loop()
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    while (!m_stopping) {
      m_wake.wait_for(lock, std::chrono::duration<double>(m_interval));
      if (m_stopping) break;
      const double t = elapsed();
      if (t < m_delay) continue;
      draw(m_advancement.load(), t);
    }
  }

  void draw(double advancement, double seconds)
  {
    if (m_style == Style::TERMINAL) {
      const std::string line = text(advancement, seconds);
      m_os << '\r' << line << std::flush;
      m_last_width = std::max(m_last_width, line.size());
      m_drawn = true;
      return;
    }
    draw_tenths(tenth_of(advancement), seconds);
  }

  // The lines of the tenths after the last one printed, up to `tenth`: each
  // tenth gets its line, even when the run passed several between two draws.
  void draw_tenths(int tenth, double seconds)
  {
    if (m_last_tenth >= tenth) return;
    while (m_last_tenth < tenth) {
      ++m_last_tenth;
      m_os << text(m_last_tenth / 10.0, seconds) << '\n';
    }
    m_os << std::flush;
    m_drawn = true;
  }

  std::ostream& m_os;
  Style m_style;
  double m_delay, m_interval;
  std::chrono::steady_clock::time_point m_start;
  std::atomic<double> m_advancement{0.0};
  std::mutex m_mutex;
  std::condition_variable m_wake;
  bool m_stopping = false;
  bool m_drawn = false;
  int m_last_tenth = 0; // the last tenth printed in LINES style (none yet: 0%)
  std::size_t m_last_width = 0;
  std::thread m_thread; // last: started once every other member is ready
};

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_PROGRESS_BAR_H
