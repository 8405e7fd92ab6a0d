// `unipoint render`: one evaluation episode of a policy on one tile, rendered off-screen to MP4
// (or a PNG still), and/or its path as CSV (--trajectory). The episode is episode (T, L, seed 0,
// env 0, rollout 0) of `unipoint bench --seed S` under the nominal condition, so a video shows
// exactly what a benchmark run scored.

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
};

// the method's name in the text strip: a built-in network's own name, else the file's stem
std::string method_name(const RenderArgs& a) {
  if (!a.name.empty()) return a.name;
  const auto colon = a.policy.find(':');
  const std::string path = colon == std::string::npos ? a.policy : a.policy.substr(colon + 1);
  const std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? a.policy : stem;
}

void run_render(const RenderArgs& a) {
  Protocol p;
  p.name = "render";
  p.run_seed = a.seed;
  p.methods = {MethodSpec{method_name(a), a.policy}};
  p.terrains = {a.type};
  parse_terrain_type(a.type);  // a bad name fails here, with the list of valid ones
  check_level(a.level);
  p.levels = {a.level};
  p.conditions = {EvalCondition{}};
  p.training_seeds = p.envs = p.rollouts = 1;
  p.command_vx_mps = a.command_vx;

  EpisodeVideoOptions o;
  o.width = a.width;
  o.height = a.height;
  o.camera = parse_camera_mode(a.camera);
  o.overlays = parse_overlays(a.overlay);
  o.video.fps = a.fps;
  o.video.crf = a.crf;
  o.still_time_s = a.still_time;
  EnvConfig env;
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
  const EpisodeSpec spec = plan_episodes(p).front();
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
    std::cerr << "render: " << p.methods[0].name << " on " << a.type << " level " << a.level
              << " seed " << a.seed << ": " << to_string(rec.outcome) << " after " << rec.duration_s
              << " s, " << rec.distance_m << " m along the track; " << trajectory.rows().size()
              << " trajectory rows\n";
    std::cout << a.trajectory << "\n";
    if (a.out.empty()) return;
  } else if (out.extension() == ".mp4") {
    // a first pass without pictures gives the outcome for the text strip from the first frame
    o.outcome = runner.run(spec).outcome;
  }
  const EpisodeVideoResult r = record_episode_video(runner, spec, out, o);
  std::cerr << "render: " << p.methods[0].name << " on " << a.type << " level " << a.level
            << " seed " << a.seed << ": " << to_string(r.record.outcome) << " after "
            << r.record.duration_s << " s; " << r.frames << " frame(s) " << a.width << "x"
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
  sub->add_option("--type", a->type, "Terrain type")->capture_default_str();
  sub->add_option("--level", a->level, "Level 0..9")->capture_default_str();
  sub->add_option("--seed", a->seed, "Run seed (tiles and episode, as bench --seed)")
      ->capture_default_str();
  sub->add_option("--command", a->command_vx, "Forward command (m/s)")->capture_default_str();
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
