#include "core/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace unipoint {
namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  std::ostringstream o;
  if (s >= 3600) {
    o << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << "m";
  } else if (s >= 60) {
    o << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  } else {
    o << s << "s";
  }
  return o.str();
}

ProgressMode ProgressReporter::detect_mode() {
  const char* ci = std::getenv("CI");
  const bool in_ci = ci != nullptr && *ci != '\0' && std::strcmp(ci, "false") != 0 &&
                     std::strcmp(ci, "0") != 0;
  return (!in_ci && ::isatty(STDERR_FILENO)) ? ProgressMode::kBar : ProgressMode::kPlain;
}

ProgressReporter::ProgressReporter(std::string label, std::uint64_t total, std::ostream& out,
                                   ProgressMode mode, double plain_interval_s, Clock clock)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      mode_(mode == ProgressMode::kAuto ? detect_mode() : mode),
      plain_interval_s_(plain_interval_s),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      start_s_(clock_()),
      last_print_s_(start_s_) {}

void ProgressReporter::advance(std::uint64_t n) {
  done_ += n;
  if (mode_ == ProgressMode::kSilent || finished_) return;
  const double now = clock_();
  // a bar redraws at most 10 times a second; plain lines at the configured interval
  const double interval = mode_ == ProgressMode::kBar ? 0.1 : plain_interval_s_;
  if (now - last_print_s_ >= interval) {
    last_print_s_ = now;
    print(false);
  }
}

void ProgressReporter::finish() {
  if (finished_) return;
  finished_ = true;
  if (mode_ != ProgressMode::kSilent) print(true);
}

void ProgressReporter::print(bool final_line) {
  const double elapsed = clock_() - start_s_;
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double left =
      (rate > 0 && total_ > done_) ? static_cast<double>(total_ - done_) / rate : 0.0;
  const double fraction =
      total_ > 0 ? std::min(1.0, static_cast<double>(done_) / static_cast<double>(total_)) : 1.0;

  std::ostringstream line;
  line << label_ << " ";
  if (mode_ == ProgressMode::kBar) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    line << "[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] ";
  }
  line << done_ << "/" << total_ << " (" << std::fixed << std::setprecision(0) << fraction * 100
       << "%) " << std::setprecision(1) << rate << "/s elapsed " << format_duration(elapsed);
  if (!final_line) line << " left " << format_duration(left);
  if (!status_.empty()) line << " | " << status_;

  if (mode_ == ProgressMode::kBar) {
    out_ << "\r\033[K" << line.str();
    if (final_line) out_ << "\n";
  } else {
    out_ << line.str() << "\n";
  }
  out_.flush();
}

}  // namespace unipoint
