// `unipoint render`: one evaluation episode of a policy on one tile, rendered off-screen to MP4
// (or a PNG still), and/or its path as CSV (--trajectory). The episode is episode (T, L, seed 0,
// env 0, rollout 0) of `unipoint bench --seed S` under the nominal condition, so a video shows
// exactly what a benchmark run scored. With --protocol FILE it is any episode of that protocol
// (its settings, environments, rollouts, conditions and command), e.g. the fifth environment of
// low_obstacles' 3 cm stairs: the row of its episodes.csv with the same key.

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/episode_trajectory.h"
#include "benchmarks/episode_video.h"
#include "terrains/terrain_types.h"

namespace unipoint::cli {
namespace {

struct RenderArgs {
  std::string policy = "blind";
  std::string name;
  std::string type = "stairs";
  int level = 0;
  std::uint64_t seed = 0;
  double command_vx = 1.0;
  std::string camera = "chase";
  std::string overlay = "points,tokens,arrows";
  int width = 640, height = 480, fps = 25, crf = 23;
  double still_time = 1.0;
  std::string out;
  std::string trajectory;
  // --protocol: an episode of a protocol file instead of (T, L, env 0) of a one-tile protocol
  std::string protocol;
  std::string env_config;  // as bench --env-config
  std::string condition = EvalCondition{}.name;
  int env = 0, rollout = 0;
  bool seed_given = false, command_given = false;
};

// the method's name in the text strip: a built-in network's own name, else the file's stem
std::string method_name(const RenderArgs& a) {
  if (!a.name.empty()) return a.name;
  const auto colon = a.policy.find(':');
  const std::string path = colon == std::string::npos ? a.policy : a.policy.substr(colon + 1);
  const std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? a.policy : stem;
}

// "stairs level 0, env 0, rollout 0, run seed 0, nominal", for the log line
std::string episode_name(const Protocol& p, const EpisodeSpec& s) {
  std::string name = s.key.terrain;
  if (s.key.level >= 0) name += " level " + std::to_string(s.key.level);
  return name + ", env " + std::to_string(s.key.env) + ", rollout " + std::to_string(s.key.rollout) +
         ", run seed " + std::to_string(p.run_seed) + ", " + s.key.condition;
}

// The one-episode protocol of the terrain-and-level options, or the episode of --protocol with
// the policy as its one method.
std::pair<Protocol, EpisodeSpec> episode_to_render(const RenderArgs& a) {
  const MethodSpec method{method_name(a), a.policy};
  Protocol p;
  if (a.protocol.empty()) {
    if (a.env != 0 || a.rollout != 0 || a.condition != EvalCondition{}.name) {
      throw std::invalid_argument(
          "render: --env, --rollout and --condition pick an episode of --protocol FILE; without it "
          "the episode is env 0, rollout 0, nominal");
    }
    p.name = "render";
    p.run_seed = a.seed;
    p.methods = {method};
    p.terrains = {a.type};
    parse_terrain_type(a.type);  // a bad name fails here, with the list of valid ones
    check_level(a.level);
    p.levels = {a.level};
    p.conditions = {EvalCondition{}};
    p.training_seeds = p.envs = p.rollouts = 1;
    p.command_vx_mps = a.command_vx;
    return {p, plan_episodes(p).front()};
  }
  p = load_protocol(a.protocol);
  p.methods = {method};  // the plan's seeds do not depend on the method
  if (a.seed_given) p.run_seed = a.seed;
  if (a.command_given) p.command_vx_mps = a.command_vx;
  const int level = p.settings.empty() ? a.level : -1;
  const EpisodeSpec spec =
      planned_episode(p, EpisodeKey{method.name, a.condition, a.type, level, 0, a.env, a.rollout});
  // only this episode's condition is built
  std::erase_if(p.conditions, [&](const EvalCondition& c) { return c.name != a.condition; });
  return {p, spec};
}

void run_render(const RenderArgs& a) {
  const auto [p, spec] = episode_to_render(a);
  EpisodeVideoOptions o;
  o.width = a.width;
  o.height = a.height;
  o.camera = parse_camera_mode(a.camera);
  o.overlays = parse_overlays(a.overlay);
  o.video.fps = a.fps;
  o.video.crf = a.crf;
  o.still_time_s = a.still_time;
  EnvConfig env;
  if (!a.env_config.empty()) env = read_env_config(ConfigNode::load_file(a.env_config));
  // point overlays need the sensors even for a policy that reads none (they draw from their own
  // streams, so the robot's trajectory does not change)
  if (o.overlays.points || o.overlays.tokens || o.camera == CameraMode::kSensor) {
    env.simulate_sensors = true;
  }
  // videos show the whole cloud: full casting, which gives the policy the same tokens as the
  // crop-aware casting of evaluation (engine/sensor_rig.h), so the episode is the same
  env.sensors.crop_aware_casting = false;
  const auto shared = make_env_runner_shared(p, env, /*points_for_every_policy=*/env.simulate_sensors);
  EnvEpisodeRunner runner(shared, 0);
  if (a.out.empty() && a.trajectory.empty()) {
    throw std::runtime_error("render: nothing to write: give --out FILE.mp4|FILE.png and/or --trajectory FILE.csv");
  }
  const std::filesystem::path out(a.out);
  if (!a.trajectory.empty()) {
    // a pass without pictures: the same episode bit for bit (observers only read)
    TrajectoryRecorder trajectory;
    const EpisodeRecord rec = runner.run_observed(spec, trajectory.observer());
    trajectory.write_csv(a.trajectory);
    o.outcome = rec.outcome;
    std::cerr << "render: " << p.methods[0].name << " on " << episode_name(p, spec) << ": "
              << to_string(rec.outcome) << " after " << rec.duration_s << " s, " << rec.distance_m
              << " m along the track (at most " << rec.max_progress_m << " m); "
              << trajectory.rows().size()
              << " trajectory rows\n";
    std::cout << a.trajectory << "\n";
    if (a.out.empty()) return;
  } else if (out.extension() == ".mp4") {
    // a first pass without pictures gives the outcome for the text strip from the first frame
    o.outcome = runner.run(spec).outcome;
  }
  const EpisodeVideoResult r = record_episode_video(runner, spec, out, o);
  std::cerr << "render: " << p.methods[0].name << " on " << episode_name(p, spec) << ": "
            << to_string(r.record.outcome) << " after " << r.record.duration_s << " s; " << r.frames
            << " frame(s) " << a.width << "x"
            << a.height << " (" << r.codec << ") in " << r.episode_s << " s (render "
            << r.render_s << " s, encode " << r.encode_s << " s)\n";
  std::cout << out.string() << "\n";
}

CommandRegistrar render_registrar(40, "render", [](CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render one episode off-screen (OSMesa) to MP4 (H.264) or a PNG still");
  sub->add_option("--policy", a->policy, "Policy SPEC as for bench (built-in name, ckpt:FILE, "
                  "*.pt, *.so, process:CMD)")->capture_default_str();
  sub->add_option("--name", a->name, "Method name in the text strip (default from the SPEC)");
  sub->add_option("--type", a->type, "Terrain type, or with --protocol one of its tiles (a "
                  "terrain type, or the name of an exact-value setting)")->capture_default_str();
  sub->add_option("--level", a->level, "Level 0..9 (ignored for a protocol's settings)")
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "Run seed (tiles and episode, as bench --seed; with "
                  "--protocol its run_seed unless given)")
      ->capture_default_str()->each([a](const std::string&) { a->seed_given = true; });
  sub->add_option("--command", a->command_vx, "Forward command (m/s; with --protocol its "
                  "command_vx_mps unless given)")
      ->capture_default_str()->each([a](const std::string&) { a->command_given = true; });
  sub->add_option("--protocol", a->protocol, "Render an episode of this protocol (a file, or a "
                  "name in benchmarks/protocols/): the one of --type, --level, --env, --rollout "
                  "and --condition, training seed 0, as `bench --protocol` runs it");
  sub->add_option("--env-config", a->env_config, "Environment YAML, as bench --env-config "
                  "(default: the paper's)");
  sub->add_option("--env", a->env, "With --protocol: environment index")->capture_default_str();
  sub->add_option("--rollout", a->rollout, "With --protocol: rollout index")->capture_default_str();
  sub->add_option("--condition", a->condition, "With --protocol: evaluation condition")
      ->capture_default_str();
  sub->add_option("--camera", a->camera, "chase|side|top|sensor")
      ->check(CLI::IsMember({"chase", "side", "top", "sensor"}))->capture_default_str();
  sub->add_option("--overlay", a->overlay, "Comma list of points,tokens,arrows, or none")
      ->capture_default_str();
  sub->add_option("--width", a->width, "Image width (even)")->capture_default_str();
  sub->add_option("--height", a->height, "Image height (even)")->capture_default_str();
  sub->add_option("--fps", a->fps, "Video frame rate")->capture_default_str();
  sub->add_option("--crf", a->crf, "H.264 quality (0 lossless .. 51)")->capture_default_str();
  sub->add_option("--time", a->still_time, "PNG: simulated time of the still (s)")
      ->capture_default_str();
  sub->add_option("--out", a->out, "Output FILE.mp4 or FILE.png");
  sub->add_option("--trajectory", a->trajectory,
                  "Also (or only) write the episode's path as CSV: a row per control step with the "
                  "base position, yaw and velocity (world frame), the command, every driven joint's angle "
                  "and each foot's sole position, clearance over the terrain below and contact");
  sub->callback([a] { run_render(*a); });
});

}  // namespace
}  // namespace unipoint::cli
