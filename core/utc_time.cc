#include "core/utc_time.h"

#include <chrono>
#include <ctime>

namespace unipoint {

std::string utc_now_iso8601() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);  // not std::gmtime: its static buffer is shared by every thread
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace unipoint
