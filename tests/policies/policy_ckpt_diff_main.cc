// policy_ckpt_diff A.ckpt B.ckpt TOL: runs two network checkpoints on the same fixed batch of
// observations (deterministic pseudo-random values in every field either network reads, the
// critic's included) and compares what they compute: mean actions, log-std and values. A weight
// or an observation-normalizer statistic that differs shows up in these outputs. Prints the
// largest absolute difference per output (and the outputs' magnitude) and exits 1 when one
// exceeds TOL (or the networks differ in kind). Used by tests/policies/mpi_train_equal.sh.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/random_stream.h"
#include "policies/network_policy.h"

namespace {

using namespace unipoint;

constexpr int kBatch = 16;

Observation fixed_observation(ObsFieldMask fields, int num_tokens) {
  Observation obs;
  obs.allocate(kBatch, fields, num_tokens);
  RandomEngine rng = make_stream(20240917, 0, 0, StreamPurpose::kTerrain);
  for (int f = 0; f < kNumObsFields; ++f) {
    const auto field = static_cast<ObsField>(f);
    if (!(fields & field_bit(field))) continue;
    for (float& x : obs.field(field).data)
      x = field == ObsField::kTokenMask ? (uniform_index(rng, 4) > 0 ? 1.0f : 0.0f)
                                        : static_cast<float>(standard_normal(rng));
  }
  return obs;
}

struct Diff {
  double max_abs_diff = 0, max_abs = 0;
};

Diff compare(const FloatTensor& a, const FloatTensor& b, const char* what) {
  if (a.shape != b.shape)
    throw std::runtime_error(std::string(what) + ": shapes " + a.shape_string() + " and " +
                             b.shape_string() + " differ");
  Diff d;
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    const double x = a.data[i], y = b.data[i];
    d.max_abs = std::max({d.max_abs, std::abs(x), std::abs(y)});
    // a NaN counts as an infinite difference
    d.max_abs_diff = std::max(d.max_abs_diff, std::isfinite(x - y) ? std::abs(x - y) : INFINITY);
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s A.ckpt B.ckpt TOL\n", argv[0]);
    return 2;
  }
  try {
    const double tol = std::stod(argv[3]);
    const auto a = NetworkPolicy::load_checkpoint(argv[1]);
    const auto b = NetworkPolicy::load_checkpoint(argv[2], a->config().kind);
    a->set_fast_path(false);  // both through the torch forward
    b->set_fast_path(false);
    const PolicyInputs in = a->inputs();
    const ObsFieldMask fields = in.fields | field_bit(ObsField::kProprioHistory) |
                                field_bit(ObsField::kCommand) | field_bit(ObsField::kPrivileged);
    const Observation obs = fixed_observation(fields, in.num_tokens > 0 ? in.num_tokens : kNumTokens);
    ActionBatch act_a, act_b;
    for (const auto& p : {std::pair{a.get(), &act_a}, std::pair{b.get(), &act_b}}) {
      const PolicyResult r = p.first->act(obs, ActMode::kMean, nullptr, p.second);
      if (!r.ok()) throw std::runtime_error("act: " + r.message);
    }
    struct Row {
      const char* name;
      Diff d;
    };
    const Row rows[] = {
        {"mean_action", compare(act_a.actions, act_b.actions, "mean_action")},
        {"log_std", compare(a->log_std(obs), b->log_std(obs), "log_std")},
        {"value", compare(a->value(obs), b->value(obs), "value")},
    };
    bool ok = true;
    for (const Row& r : rows) {
      std::printf("%-12s max |diff| %.3e (max |output| %.3e)\n", r.name, r.d.max_abs_diff, r.d.max_abs);
      ok = ok && r.d.max_abs_diff <= tol;
    }
    if (!ok) {
      std::printf("FAILED: the checkpoints' outputs differ by more than %g\n", tol);
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FAILED: %s\n", e.what());
    return 1;
  }
}
