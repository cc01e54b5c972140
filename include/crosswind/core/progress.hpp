#pragma once
/// \file progress.hpp
/// \brief Progress of a long run: one line rewritten in place on a terminal, a log line
/// every so often otherwise (a file, a pipe, CTest).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include <crosswind/core/log.hpp>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace crosswind {

/// True when stdout is a terminal.
inline bool stdout_is_terminal() {
#if defined(__unix__) || defined(__APPLE__)
  return isatty(fileno(stdout)) != 0;
#else
  return false;
#endif
}

/// \brief Shows how far a run has come: simulated time, steps per second of wall time,
/// the estimated time left, and whatever else the caller puts in the line.
///
/// Host-only; `update` is cheap when nothing is shown (one clock read).
class Progress {
public:
  /// \param t_end        the simulated end time [s] (> 0), for the percentage and the ETA
  /// \param enabled      false: show nothing (--quiet)
  /// \param log_interval wall time between log lines when stdout is not a terminal [s]
  Progress(double t_end, bool enabled, double log_interval)
      : t_end_(t_end), enabled_(enabled), terminal_(stdout_is_terminal()), log_interval_(log_interval),
        start_(clock::now()), last_(start_) {}

  /// Reports the state after `steps` steps at simulated time `t` [s]; `detail` ends the line.
  void update(double t, long steps, const std::string& detail) {
    if (!enabled_) return;
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < (terminal_ ? 0.25 : log_interval_)) return;
    last_ = now;
    const std::string line = format(t, steps, elapsed(), detail);
    if (terminal_) {
      fmt::print("\r{:<100}", line);
      std::fflush(stdout);
      shown_ = true;
    } else {
      log::info("{}", line);
    }
  }

  /// Ends the updating line (so the next output starts on a fresh line).
  void finish() {
    if (shown_) {
      fmt::print("\n");
      std::fflush(stdout);
      shown_ = false;
    }
  }

  /// Wall time since construction [s].
  double elapsed() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

  /// The text of one progress line (also used by tests).
  std::string format(double t, long steps, double wall, const std::string& detail) const {
    const double fraction = t_end_ > 0.0 ? t / t_end_ : 0.0;
    const double rate = wall > 0.0 ? steps / wall : 0.0;
    std::string eta = "?";
    if (fraction > 0.0 && fraction < 1.0) eta = duration(wall * (1.0 - fraction) / fraction);
    return fmt::format("t = {:.4g} s ({:.1f} %), step {}, {:.3g} steps/s, ETA {}{}{}", t, 100.0 * fraction, steps, rate,
                       eta, detail.empty() ? "" : ", ", detail);
  }

  /// "42 s", "3 min 05 s", "2 h 07 min".
  static std::string duration(double s) {
    if (!std::isfinite(s) || s < 0.0) return "?";
    const long n = static_cast<long>(std::lround(s));
    if (n < 60) return fmt::format("{:.1f} s", s);
    if (n < 3600) return fmt::format("{} min {:02d} s", n / 60, static_cast<int>(n % 60));
    return fmt::format("{} h {:02d} min", n / 3600, static_cast<int>((n % 3600) / 60));
  }

private:
  using clock = std::chrono::steady_clock;
  double t_end_;
  bool enabled_, terminal_;
  double log_interval_;
  clock::time_point start_, last_;
  bool shown_ = false;
};

} // namespace crosswind
