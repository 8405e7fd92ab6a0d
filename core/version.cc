#include "core/version.h"

#include <LinearMath/btScalar.h>
#include <embree3/rtcore_config.h>

#include <string>

#include "core/git_commit_generated.h"
#include "core/version_generated.h"

namespace unipoint {

BuildInfo build_info() {
  BuildInfo info;
  info.version = UNIPOINT_VERSION_STRING;
  info.git_commit = UNIPOINT_GIT_COMMIT;
  info.build_type = UNIPOINT_BUILD_TYPE;
  info.compiler = UNIPOINT_COMPILER;
  // btGetVersion() reports e.g. 324 for 3.24
  const int bt = btGetVersion();
  info.bullet_version = std::to_string(bt / 100) + "." + std::to_string(bt % 100);
#if defined(BT_USE_DOUBLE_PRECISION)
  info.bullet_precision = "double";
#else
  info.bullet_precision = "single";
#endif
  info.embree_version = RTC_VERSION_STRING;
  return info;
}

}  // namespace unipoint
