#include "policies/network_kind.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace unipoint {
namespace {

// `--policy` takes the short names beside the network names; an unknown one is refused
// with both lists in the message.
TEST(PolicyKindFromName, ShortNamesAndNetworkNames) {
  EXPECT_EQ(policy_kind_from_name("height"), NetworkKind::kHeightSampling);
  EXPECT_EQ(policy_kind_from_name("cnn"), NetworkKind::kDepthCnn);
  for (const auto& k : network_kinds()) EXPECT_EQ(policy_kind_from_name(k.name), k.kind) << k.name;
  try {
    policy_kind_from_name("walker");
    FAIL() << "no error for an unknown name";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'walker'"), std::string::npos) << what;
    EXPECT_NE(what.find("unipoint"), std::string::npos) << what;
    EXPECT_NE(what.find("short names height, cnn"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace unipoint
