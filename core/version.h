#pragma once
// Version of UniPoint Bench and of the libraries it was built against, for --version and for
// every run's manifest.json.

#include <string>

namespace unipoint {

struct BuildInfo {
  std::string version;           // project version, e.g. "0.1.0"
  std::string git_commit;        // commit the build was configured at ("unknown" outside git)
  std::string build_type;        // CMake build type
  std::string compiler;          // compiler id and version
  std::string bullet_version;    // from btGetVersion()
  std::string bullet_precision;  // "single" or "double"
  std::string embree_version;    // from Embree's config header
};

// Everything known without libtorch (torch's version lives in policies/, behind its own header).
BuildInfo build_info();

}  // namespace unipoint
