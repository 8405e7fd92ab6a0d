#pragma once
// Progress of long work (training iterations, benchmark episodes, grid generation).
// On a terminal: one bar redrawn in place. Elsewhere (a pipe, a log file, or CI=true): plain
// lines, at most one per `plain_interval_s`, plus the final one, so logs stay short and greppable.

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

namespace unipoint {

enum class ProgressMode { kAuto, kBar, kPlain, kSilent };

class ProgressReporter {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic

  // `total` units of work; `out` receives the output (std::cerr by default in callers).
  ProgressReporter(std::string label, std::uint64_t total, std::ostream& out,
                   ProgressMode mode = ProgressMode::kAuto, double plain_interval_s = 10.0,
                   Clock clock = {});

  // Records `n` more units done and redraws when due.
  void advance(std::uint64_t n = 1);
  // Sets a short free-text status shown after the counts ("reward 3.2").
  void set_status(std::string status) { status_ = std::move(status); }
  // Prints the final line (idempotent).
  void finish();

  std::uint64_t done() const { return done_; }
  ProgressMode resolved_mode() const { return mode_; }

  // The mode kAuto resolves to: kBar only when stderr is a terminal and CI is not set.
  static ProgressMode detect_mode();

 private:
  void print(bool final_line);

  std::string label_;
  std::uint64_t total_;
  std::ostream& out_;
  ProgressMode mode_;
  double plain_interval_s_;
  Clock clock_;
  double start_s_;
  double last_print_s_;
  std::uint64_t done_ = 0;
  std::string status_;
  bool finished_ = false;
};

// Formats seconds as "1h02m", "3m05s" or "42s".
std::string format_duration(double seconds);

}  // namespace unipoint
