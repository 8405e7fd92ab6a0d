// `unipoint sensor dump` (one sensor frame as PLY) and `unipoint sensor tokens` (the 400 tokens of
// one step as CSV): the robot stands at the start of a tile for a few control steps, and what its
// sensors saw is written out for inspection and for the renderer's overlays.

#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "core/atomic_file.h"
#include "engine/env.h"
#include "terrains/terrain_generator.h"

namespace unipoint::cli {
namespace {

struct SensorArgs {
  std::string sensor = "jt128";
  std::string type = "stairs";
  int level = 0;
  std::uint64_t seed = 0;
  int steps = 10;
  bool self_occlusion = false;
  std::string out;
};

// Runs `steps` control steps of zero actions with every sensor on and no degradation, so the
// output shows the sensor model itself (with the robot's self-occlusion when asked).
std::unique_ptr<Env> standing_env(const SensorArgs& a, TerrainTile* tile) {
  const TerrainType type = parse_terrain_type(a.type);
  check_level(a.level);
  tile->mesh = std::make_shared<const TerrainMesh>(generate_level_tile(type, a.level, a.seed));
  tile->bullet = std::make_shared<const BulletTerrain>(*tile->mesh);
  tile->embree = std::make_shared<const EmbreeScene>(EmbreeDevice::shared(), *tile->mesh);
  EnvConfig cfg;
  cfg.domain_randomization = false;
  cfg.obs_noise.enabled = false;
  cfg.simulate_sensors = true;
  cfg.sensors.crop_aware_casting = false;  // the dump shows every point the sensors see
  cfg.sensors.self_occlusion = a.self_occlusion;
  DegradationConfig clean;
  clean.noise_sigma_m = clean.dropout = clean.outlier_fraction = 0.0f;
  clean.max_frame_lag = 0;
  cfg.sensors.degradation = clean;
  auto robot = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  auto env = std::make_unique<Env>(robot, cfg, a.seed, 0);
  env->reset(*tile, 0, Eigen::Vector3d::Zero());
  for (int i = 0; i < a.steps; ++i) env->step(Eigen::VectorXd::Zero(kNumActions));
  return env;
}

void dump(const SensorArgs& a) {
  PointSource source;
  if (a.sensor == "jt128") source = PointSource::kLidar;
  else if (a.sensor == "d435i_front") source = PointSource::kCameraFront;
  else if (a.sensor == "d435i_rear") source = PointSource::kCameraRear;
  else throw std::runtime_error("--sensor '" + a.sensor + "': expected jt128, d435i_front or d435i_rear");
  TerrainTile tile;
  const auto env = standing_env(a, &tile);
  const std::vector<Point>* frame = env->sensors()->latest_frame_B(source);
  if (!frame) throw std::runtime_error("sensor " + a.sensor + ": no completed frame after " +
                                       std::to_string(a.steps) + " steps");
  // ASCII PLY: base-frame position (m), capture time (s), source id
  AtomicFileWriter w(a.out);
  auto& o = w.stream();
  o << "ply\nformat ascii 1.0\ncomment unipoint sensor dump: " << a.sensor << " on " << a.type
    << " level " << a.level << (a.self_occlusion ? ", self-occlusion on" : "")
    << ", base frame at the frame's end\nelement vertex " << frame->size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty float time\n"
       "property uchar source\nend_header\n";
  for (const Point& p : *frame) {
    o << p.p.x() << " " << p.p.y() << " " << p.p.z() << " " << p.time_s << " "
      << static_cast<int>(p.source) << "\n";
  }
  w.commit();
  std::cerr << "sensor dump: " << frame->size() << " points -> " << a.out << "\n";
}

void tokens(const SensorArgs& a) {
  TerrainTile tile;
  const auto env = standing_env(a, &tile);
  Observation obs;
  const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
  obs.allocate(1, m);
  env->write_observation(m, 0, &obs);
  AtomicFileWriter w(a.out);
  auto& o = w.stream();
  o << "token,x_B_m,y_B_m,z_B_m,frame_code,valid\n";
  for (int t = 0; t < kNumTokens; ++t) {
    const float* tok = &obs.tokens.data[static_cast<std::size_t>(4 * t)];
    o << t << "," << tok[0] << "," << tok[1] << "," << tok[2] << "," << tok[3] << ","
      << obs.token_mask.data[static_cast<std::size_t>(t)] << "\n";
  }
  w.commit();
  std::cerr << "sensor tokens: " << kNumTokens << " tokens -> " << a.out << "\n";
}

void add_common(CLI::App* sub, SensorArgs& a) {
  sub->add_option("--type", a.type, "Terrain type")->capture_default_str();
  sub->add_option("--level", a.level, "Level 0..9")->capture_default_str();
  sub->add_option("--seed", a.seed, "Tile and run seed")->capture_default_str();
  sub->add_option("--steps", a.steps, "Control steps standing before the capture")->capture_default_str();
  sub->add_flag("--self-occlusion", a.self_occlusion,
                "The robot's own links block rays (as in training: policies/configs/unified.yaml)");
  sub->add_option("--out", a.out, "Output file")->required();
}

CommandRegistrar sensor_registrar(30, "sensor", [](CLI::App& app) {
  CLI::App* sensor = app.add_subcommand("sensor", "Sensor frames and point tokens, for inspection");
  sensor->require_subcommand(1);
  auto d = std::make_shared<SensorArgs>();
  CLI::App* ds = sensor->add_subcommand("dump", "One sensor frame as PLY (base frame, with time)");
  ds->add_option("--sensor", d->sensor, "jt128|d435i_front|d435i_rear")->capture_default_str();
  add_common(ds, *d);
  ds->callback([d] { dump(*d); });
  auto t = std::make_shared<SensorArgs>();
  CLI::App* ts = sensor->add_subcommand("tokens", "The policy's 400 point tokens of one step as CSV");
  add_common(ts, *t);
  ts->callback([t] { tokens(*t); });
});

}  // namespace
}  // namespace unipoint::cli
