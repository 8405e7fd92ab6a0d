#include "core/machine_info.h"

#include <unistd.h>

#include <fstream>
#include <thread>

namespace unipoint {

std::string machine_description() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  }
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, host " + host;
}

}  // namespace unipoint
