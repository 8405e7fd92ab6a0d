#pragma once
// The stop flag of long commands (bench, train): the first SIGINT/SIGTERM sets it so the command
// finishes what it is doing and writes; a second one kills as usual.

#include <atomic>
#include <csignal>

namespace unipoint::cli {

inline std::atomic<bool>& stop_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

inline void install_stop_signal() {
  auto on_signal = [](int) {
    stop_flag() = true;
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

}  // namespace unipoint::cli
