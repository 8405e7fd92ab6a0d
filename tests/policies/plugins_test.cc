// The three plug-in kinds against the example linear policy, and fault handling: a NaN, a wrong
// shape, an error, a crash and a hang are reported as faults and never take the caller down.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "policies/network_policy.h"
#include "policies/plugin_policy.h"
#include "policies/policy.h"

namespace unipoint {
namespace {

// The example linear policy of docs/observation.md, written once more here as the reference.
std::vector<float> reference_actions(const Observation& obs) {
  std::vector<float> out;
  for (int b = 0; b < obs.batch; ++b) {
    const float* x = obs.proprio_history.data.data() + (b * kProprioHistory + kProprioHistory - 1) * kProprioDim;
    const float* c = obs.command.data.data() + b * kCommandDim;
    for (int j = 0; j < kNumActions; ++j) {
      double acc = (j - 11) / 32.0;
      for (int i = 0; i < 78; ++i)
        acc += ((7 * j + 3 * i) % 17 - 8) / 64.0 * (i < 75 ? x[i] : c[i - 75]);
      out.push_back(static_cast<float>(std::clamp(acc, -1.0, 1.0)));
    }
  }
  return out;
}

// Inputs on a 1/256 grid: every product and partial sum of the example policy is exact in float,
// so every implementation, whatever its summation order, must agree bit for bit.
Observation dyadic_observation(int batch, std::uint64_t seed) {
  Observation obs;
  obs.allocate(batch, field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand));
  RandomEngine rng = make_stream(seed, 0, 0, StreamPurpose::kGeneric);
  for (float& v : obs.proprio_history.data)
    v = static_cast<float>(static_cast<int>(uniform_index(rng, 257)) - 128) / 256.0f;
  for (float& v : obs.command.data)
    v = static_cast<float>(static_cast<int>(uniform_index(rng, 257)) - 128) / 256.0f;
  return obs;
}

std::vector<std::string> example_specs() {
  return {std::string("plugin:") + UNIPOINT_EXAMPLE_C_PLUGIN,
          std::string("process:python3 ") + UNIPOINT_EXAMPLE_PROCESS_PLUGIN,
          std::string("torchscript:") + UNIPOINT_EXAMPLE_TORCHSCRIPT};
}

TEST(Plugins, EachKindRoundTripsTheExamplePolicyExactly) {
  const Observation obs = dyadic_observation(4, 17);
  const std::vector<float> want = reference_actions(obs);
  // the reference is not trivially clamped everywhere
  EXPECT_GT(std::count_if(want.begin(), want.end(), [](float a) { return std::abs(a) < 1; }), 20);
  for (const std::string& spec : example_specs()) {
    std::unique_ptr<Policy> policy = open_policy(spec);
    EXPECT_EQ(policy->inputs().fields,
              field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand)) << spec;
    for (int round = 0; round < 2; ++round) {
      ActionBatch out;
      const PolicyResult r = policy->act_mean(obs, &out);
      ASSERT_TRUE(r.ok()) << spec << ": " << r.message;
      EXPECT_EQ(out.actions.shape, (std::vector<std::int64_t>{4, 23})) << spec;
      EXPECT_EQ(out.actions.data, want) << spec;
      const int ids[] = {0, 2};
      policy->reset(ids);
    }
  }
}

TEST(Plugins, CAndProcessExamplesAgreeBitForBitOnArbitraryFloats) {
  // both accumulate in float32 in the same order
  Observation obs = dyadic_observation(3, 2);
  RandomEngine rng = make_stream(3, 0, 0, StreamPurpose::kGeneric);
  for (float& v : obs.proprio_history.data) v = static_cast<float>(normal(rng, 0.0, 0.3));
  for (float& v : obs.command.data) v = static_cast<float>(normal(rng, 0.0, 0.3));
  ActionBatch c, p;
  ASSERT_TRUE(open_policy(example_specs()[0])->act_mean(obs, &c).ok());
  ASSERT_TRUE(open_policy(example_specs()[1])->act_mean(obs, &p).ok());
  EXPECT_EQ(c.actions.data, p.actions.data);
  const std::vector<float> ref = reference_actions(obs);
  for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(c.actions.data[i], ref[i], 1e-5);
}

TEST(Plugins, CPluginFaultsAreReportedNotFatal) {
  const Observation obs = dyadic_observation(2, 1);
  const std::string lib = UNIPOINT_EXAMPLE_C_PLUGIN;
  const std::pair<const char*, PolicyStatus> cases[] = {{"mode=nan", PolicyStatus::kNonFinite},
                                                        {"mode=short", PolicyStatus::kWrongShape},
                                                        {"mode=error", PolicyStatus::kError}};
  for (const auto& [config, status] : cases) {
    auto policy = open_policy("plugin:" + lib + "?" + config);
    ActionBatch out;
    const PolicyResult r = policy->act_mean(obs, &out);
    EXPECT_EQ(r.status, status) << config << ": " << r.message;
    EXPECT_NE(r.message.find("example_linear_c"), std::string::npos) << r.message;
  }
  try {
    open_policy("plugin:" + lib + "?mode=bogus");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown config 'mode=bogus'"), std::string::npos) << e.what();
  }
}

TEST(Plugins, ProcessPluginFaultsAreReportedAndTheCallerGoesOn) {
  const Observation obs = dyadic_observation(2, 1);
  ProcessPolicyOptions options;
  options.act_timeout_s = 1.0;
  const std::pair<const char*, PolicyStatus> cases[] = {{"nan", PolicyStatus::kNonFinite},
                                                        {"shape", PolicyStatus::kWrongShape},
                                                        {"crash", PolicyStatus::kCrashed},
                                                        {"hang", PolicyStatus::kTimeout}};
  for (const auto& [fault, status] : cases) {
    auto policy = open_process_policy({"python3", UNIPOINT_EXAMPLE_PROCESS_PLUGIN, "--fault", fault}, options);
    ActionBatch out;
    const PolicyResult r = policy->act_mean(obs, &out);
    EXPECT_EQ(r.status, status) << fault << ": " << r.message;
    if (status == PolicyStatus::kCrashed) {
      EXPECT_NE(r.message.find("signal 6"), std::string::npos) << r.message;
    }
    if (status == PolicyStatus::kTimeout || status == PolicyStatus::kCrashed) {
      // the dead process is reported again, then reset() restarts it (and it faults again)
      EXPECT_EQ(policy->act_mean(obs, &out).status, PolicyStatus::kCrashed);
      const int ids[] = {0};
      policy->reset(ids);
      EXPECT_EQ(policy->act_mean(obs, &out).status, status);
    }
  }
  // a healthy plug-in in the same process still works after all of that
  ActionBatch out;
  ASSERT_TRUE(open_policy(example_specs()[1])->act_mean(obs, &out).ok());
  EXPECT_EQ(out.actions.data, reference_actions(obs));
}

TEST(Plugins, BadPluginFilesAreClearErrors) {
  auto message = [](const std::string& spec) -> std::string {
    try {
      open_policy(spec);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(message("plugin:/nonexistent/libx.so").find("no such file"), std::string::npos);
  // a TorchScript file is not a shared library
  EXPECT_NE(message(std::string("plugin:") + UNIPOINT_EXAMPLE_TORCHSCRIPT).find("cannot be loaded"),
            std::string::npos);
  // nor a TorchScript module a checkpoint
  EXPECT_NE(message(std::string("ckpt:") + UNIPOINT_EXAMPLE_TORCHSCRIPT).find("not a UniPoint network checkpoint"),
            std::string::npos) << message(std::string("ckpt:") + UNIPOINT_EXAMPLE_TORCHSCRIPT);
  EXPECT_NE(message("process:/nonexistent/binary").find("cannot start"), std::string::npos)
      << message("process:/nonexistent/binary");
  EXPECT_NE(message("nonsense").find("expected a network name"), std::string::npos);
}

TEST(Policy, CheckActionsFindsShapeAndNonFiniteValues) {
  FloatTensor a;
  a.resize({2, 23});
  EXPECT_TRUE(check_actions(a, 2, 23, "p").ok());
  EXPECT_EQ(check_actions(a, 3, 23, "p").status, PolicyStatus::kWrongShape);
  a.data[30] = INFINITY;
  const PolicyResult r = check_actions(a, 2, 23, "p");
  EXPECT_EQ(r.status, PolicyStatus::kNonFinite);
  EXPECT_NE(r.message.find("action 7 of environment 1 is infinite"), std::string::npos) << r.message;
}

TEST(Observation, ValidateNamesTheFieldAndShapes) {
  Observation obs;
  obs.allocate(2, kAllObsFields);
  EXPECT_NO_THROW(obs.validate(kAllObsFields));
  EXPECT_EQ(obs.depth.shape, (std::vector<std::int64_t>{2, 2, 64, 88}));
  EXPECT_EQ(obs.privileged.shape, (std::vector<std::int64_t>{2, 282}));
  obs.height_map.resize({2, 16, 10});
  try {
    obs.validate(kAllObsFields);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'height_map': expected [2, 17, 11], got [2, 16, 10]"),
              std::string::npos) << e.what();
  }
  EXPECT_EQ(obs_field_from_name("token_mask"), ObsField::kTokenMask);
  EXPECT_THROW(obs_field_from_name("tokenmask"), std::runtime_error);
  EXPECT_EQ(token_frame_encoding(0), 0.0f);
  EXPECT_EQ(token_frame_encoding(2), 0.5f);
  EXPECT_EQ(token_frame_encoding(4), 1.0f);
}

}  // namespace
}  // namespace unipoint
