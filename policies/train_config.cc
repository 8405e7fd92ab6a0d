#include "policies/train_config.h"

#include <stdexcept>

namespace unipoint {
namespace {

LearningRateSchedule schedule_from_node(const ConfigNode& n) {
  const std::string s = n.as<std::string>();
  if (s == "fixed") return LearningRateSchedule::kFixed;
  if (s == "adaptive") return LearningRateSchedule::kAdaptive;
  n.fail("expected 'fixed' or 'adaptive', got '" + s + "'");
}

PpoConfig read_ppo_config(const ConfigNode& node) {
  PpoConfig c;
  MapReader r(node);
  r.read("learning_rate", &c.learning_rate);
  if (auto n = r.child("schedule")) c.schedule = schedule_from_node(*n);
  r.read("desired_kl", &c.desired_kl);
  r.read("min_learning_rate", &c.min_learning_rate);
  r.read("max_learning_rate", &c.max_learning_rate);
  r.read("gamma", &c.gamma);
  r.read("gae_lambda", &c.gae_lambda);
  r.read("clip_range", &c.clip_range);
  r.read("grad_norm_cap", &c.grad_norm_cap);
  r.read("entropy_coef", &c.entropy_coef);
  r.read("value_loss_coef", &c.value_loss_coef);
  r.read("clip_value_loss", &c.clip_value_loss);
  r.read("steps_per_env", &c.steps_per_env);
  r.read("minibatches", &c.minibatches);
  r.read("epochs", &c.epochs);
  r.read("normalize_advantages", &c.normalize_advantages);
  r.read("normalize_observations", &c.normalize_observations);
  r.read("normalized_clip", &c.normalized_clip);
  r.read("symmetry_loss_weight", &c.symmetry_loss_weight);
  r.read("symmetry_sample_fraction", &c.symmetry_sample_fraction);
  r.finish();
  auto check = [&](bool ok, const char* key, const char* expected) {
    if (!ok) node.fail_key(key, expected);
  };
  check(c.learning_rate > 0, "learning_rate", "expected a learning rate > 0");
  check(c.gamma > 0 && c.gamma <= 1, "gamma", "expected gamma in (0, 1]");
  check(c.gae_lambda >= 0 && c.gae_lambda <= 1, "gae_lambda", "expected lambda in [0, 1]");
  check(c.clip_range > 0, "clip_range", "expected a clip range > 0");
  check(c.steps_per_env >= 1, "steps_per_env", "expected at least 1 step per environment");
  check(c.minibatches >= 1, "minibatches", "expected at least 1 minibatch");
  check(c.epochs >= 1, "epochs", "expected at least 1 epoch");
  check(c.normalized_clip > 0, "normalized_clip", "expected a clip > 0");
  check(c.symmetry_loss_weight >= 0, "symmetry_loss_weight", "expected a weight >= 0 (0: no symmetry loss)");
  check(c.symmetry_sample_fraction > 0 && c.symmetry_sample_fraction <= 1, "symmetry_sample_fraction",
        "expected a fraction in (0, 1] of each minibatch (1: every sample)");
  return c;
}

}  // namespace

std::string_view learning_rate_schedule_name(LearningRateSchedule s) {
  return s == LearningRateSchedule::kFixed ? "fixed" : "adaptive";
}

TrainConfig default_train_config(NetworkKind policy) {
  TrainConfig c;
  c.policy = policy;
  finalize_train_config(&c);
  return c;
}

void finalize_train_config(TrainConfig* c) {
  c->network.kind = c->policy;
  const ObsFieldMask f = network_kind_info(c->policy).actor_fields;
  c->env.simulate_sensors =
      (f & (field_bit(ObsField::kTokens) | field_bit(ObsField::kDepth))) != 0;
  // the depth CNN reads images only: no LiDAR sweep, no cloud; UniPoint no images
  // (engine/sensor_rig.h)
  c->env.sensors.points = (f & field_bit(ObsField::kTokens)) != 0;
  c->env.sensors.images = (f & field_bit(ObsField::kDepth)) != 0;
}

TrainConfig read_train_config(const ConfigNode& node) {
  TrainConfig c;
  MapReader r(node);
  if (auto n = r.child("policy")) {
    try {
      c.policy = network_kind_from_name(n->as<std::string>());
    } catch (const std::runtime_error& e) {
      n->fail(e.what());
    }
  }
  r.read("seed", &c.seed);
  r.read("num_envs", &c.num_envs);
  r.read("threads", &c.threads);
  r.read("learn_threads", &c.learn_threads);
  r.read("update_workers", &c.update_workers);
  r.read("update_chunk_samples", &c.update_chunk_samples);
  r.read("iterations", &c.iterations);
  r.read("checkpoint_every", &c.checkpoint_every);
  r.read("keep_snapshot_every", &c.keep_snapshot_every);
  if (auto n = r.child("network")) {
    MapReader nr(*n);
    if (auto m = nr.child("log_std_mode")) {
      const std::string s = m->as<std::string>();
      if (s == "state_independent") c.network.log_std = LogStdMode::kStateIndependent;
      else if (s == "state_dependent") c.network.log_std = LogStdMode::kStateDependent;
      else m->fail("expected 'state_independent' or 'state_dependent', got '" + s + "'");
    }
    nr.read("init_log_std", &c.network.init_log_std);
    nr.read("gait_clock", &c.network.gait_clock);
    nr.read("mean_head_init_scale", &c.mean_head_init_scale);
    nr.finish();
    if (!(c.mean_head_init_scale >= 0.0f && c.mean_head_init_scale <= 1.0f))
      n->fail_key("mean_head_init_scale", "expected a factor in [0, 1]");
  }
  if (auto n = r.child("ppo")) c.ppo = read_ppo_config(*n);
  if (auto n = r.child("env")) c.env = read_env_config(*n);
  if (auto n = r.child("curriculum")) {
    MapReader cr(*n);
    cr.read("max_initial_level", &c.curriculum.max_initial_level);
    if (auto values = cr.child("level0_values")) {
      if (!values->is_map() && !values->is_null())
        values->fail("expected a map from difficulty parameter to its level-0 value, e.g. {step_height: 0.03}");
      if (values->is_map()) {
        for (const std::string& name : values->keys()) {
          const double v = values->find(name)->as<double>();
          try {
            check_level_zero_values(LevelZeroValues{{name, v}});
          } catch (const std::invalid_argument& e) {
            values->fail_key(name, e.what());
          }
          c.curriculum.level0_values[name] = v;
        }
      }
    }
    if (auto weights = cr.child("terrain_weights")) {
      // a type the map does not name keeps its weight of 1
      if (!weights->is_map())
        weights->fail("expected a map from terrain type to its weight, e.g. {stairs: 3}");
      for (const std::string& name : weights->keys()) {
        TerrainType type{};
        try {
          type = parse_terrain_type(name);
        } catch (const std::runtime_error& e) {
          weights->fail_key(name, e.what());
        }
        const int w = weights->find(name)->as<int>();
        if (w < 0 || w > kMaxTerrainWeight)
          weights->fail_key(name, "expected a weight of 0 to " + std::to_string(kMaxTerrainWeight) +
                                      ", got " + std::to_string(w));
        c.curriculum.type_weights[static_cast<std::size_t>(terrain_index(type))] = w;
      }
      try {
        (void)terrain_type_cycle(c.curriculum.type_weights);  // left to refuse: all 0
      } catch (const std::invalid_argument& e) {
        weights->fail(std::string(e.what()) + "; expected at least one above 0");
      }
    }
    cr.finish();
    if (c.curriculum.max_initial_level < 0 || c.curriculum.max_initial_level >= kNumLevels)
      n->fail_key("max_initial_level", "expected a level in [0, 9]");
  }
  r.finish();
  if (c.num_envs < 1) node.fail_key("num_envs", "expected at least 1 environment");
  if (c.threads < 1) node.fail_key("threads", "expected at least 1 thread");
  if (c.learn_threads < 1) node.fail_key("learn_threads", "expected at least 1 thread");
  if (c.update_workers < 1) node.fail_key("update_workers", "expected at least 1 worker");
  if (c.update_workers > 1 && c.learn_threads != 1)
    node.fail_key("update_workers", "expected learn_threads: 1 beside update_workers > 1 (each "
                                    "worker runs OpenBLAS on one thread), got learn_threads: " +
                                        std::to_string(c.learn_threads));
  if (c.update_chunk_samples < 0)
    node.fail_key("update_chunk_samples", "expected 0 (no chunks) or a positive number of samples");
  if (c.iterations < 1) node.fail_key("iterations", "expected at least 1 iteration");
  if (c.checkpoint_every < 1) node.fail_key("checkpoint_every", "expected at least 1 iteration");
  if (c.ppo.minibatches > c.num_envs * c.ppo.steps_per_env)
    node.fail_key("ppo", "more minibatches than samples per iteration");
  finalize_train_config(&c);
  return c;
}

}  // namespace unipoint
