#include "benchmarks/episode_video.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>

#include "benchmarks/episodes_csv.h"
#include "engine/render/scene_renderer.h"

namespace unipoint {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string strip_text(const EpisodeKey& k, const Env& env, const std::string& outcome) {
  char buf[256];
  const RobotState& st = env.state();
  // short enough for 640 px at the 2x font: method | terrain level | time | velocity/command
  std::snprintf(buf, sizeof(buf), "%s | %s L%d | %5.2f S | V %+.2f/%+.2f%s%s",
                k.method.c_str(), k.terrain.c_str(), k.level, st.time_s, st.v_WB_B().x(),
                env.command().x(), outcome.empty() ? "" : " | ", outcome.c_str());
  return upper(buf);
}

}  // namespace

void check_video_support() { SceneRenderer probe(16, 16); }

std::string episode_video_name(const EpisodeKey& k) {
  return k.method + "_" + k.condition + "_" + k.terrain + "_L" + std::to_string(k.level) + "_s" +
         std::to_string(k.seed) + "_e" + std::to_string(k.env) + "_r" + std::to_string(k.rollout);
}

EpisodeVideoResult record_episode_video(EnvEpisodeRunner& runner, const EpisodeSpec& spec,
                                        const std::filesystem::path& out,
                                        const EpisodeVideoOptions& o) {
  const std::string ext = out.extension().string();
  const bool still = ext == ".png";
  if (!still && ext != ".mp4") {
    throw std::runtime_error(out.string() + ": expected a .mp4 or .png file name");
  }
  const auto t0 = Clock::now();
  EpisodeVideoResult result;
  SceneRenderer renderer(o.width, o.height);
  std::unique_ptr<VideoWriter> video;
  if (!still) video = std::make_unique<VideoWriter>(out, o.width, o.height, o.video);
  result.codec = still ? "png" : video->codec_name();

  const TerrainMesh* terrain_drawn = nullptr;
  bool robot_set = false;
  int next_frame = 0;
  RgbImage image, still_image;
  const std::string outcome = o.outcome ? upper(to_string(*o.outcome)) : "";
  auto draw = [&](const EpisodeStepView& v) {
    if (!robot_set) renderer.set_robot(*v.env.robot().model), robot_set = true;
    if (terrain_drawn != &v.env.terrain()) {
      renderer.set_terrain(v.env.terrain());
      terrain_drawn = &v.env.terrain();
    }
    const std::vector<float> attention = o.overlays.tokens ? v.policy.last_attention()
                                                           : std::vector<float>{};
    const SceneFrame frame =
        scene_from_env(v.env, o.overlays, &v.obs, attention, strip_text(spec.key, v.env, outcome));
    const auto tr = Clock::now();
    renderer.render(camera_for_env(o.camera, v.env), frame, &image);
    result.render_s += seconds_since(tr);
  };
  auto encode = [&](int copies) {
    const auto te = Clock::now();
    for (int i = 0; i < copies; ++i) video->write(image);
    result.encode_s += seconds_since(te);
    result.frames += copies;
  };
  bool still_taken = false;
  const EpisodeObserver observer = [&](const EpisodeStepView& v) {
    const double t = v.env.state().time_s;
    if (still) {
      // the first step at or after the requested time, else the last one
      if (!still_taken && (t + 1e-9 >= o.still_time_s || v.final)) {
        draw(v);
        still_image = image;
        still_taken = true;
      }
      return;
    }
    // frame k shows the first control step at or after k / fps (real-time playback)
    if (v.final) {
      draw(v);
      encode(1 + static_cast<int>(std::lround(o.hold_end_s * o.video.fps)));
      return;
    }
    if (t + 1e-9 >= static_cast<double>(next_frame) / o.video.fps) {
      draw(v);
      encode(1);
      ++next_frame;
    }
  };
  result.record = runner.run_observed(spec, observer);
  if (still) {
    write_png(out, still_image);
    result.frames = 1;
  } else {
    video->finish();
  }
  result.episode_s = seconds_since(t0);
  return result;
}

std::vector<std::filesystem::path> write_benchmark_videos(
    const Protocol& protocol, std::shared_ptr<const EnvRunnerShared> shared,
    const std::filesystem::path& episodes_file, const std::filesystem::path& out_dir,
    const std::string& which, int max_videos, const EpisodeVideoOptions& options) {
  if (which != "failures" && which != "all") {
    throw std::runtime_error("--video " + which + ": expected failures, all or none");
  }
  std::map<EpisodeKey, EpisodeRecord> done;
  for (EpisodeRecord& r : read_episodes_csv(episodes_file)) done[r.key] = std::move(r);
  std::vector<std::filesystem::path> written;
  EnvEpisodeRunner runner(std::move(shared), 0);
  int chosen = 0;
  for (const EpisodeSpec& spec : plan_episodes(protocol)) {
    if (chosen >= max_videos) break;
    const auto it = done.find(spec.key);
    if (it == done.end()) continue;  // another shard's, or not run yet
    if (which == "failures" && it->second.outcome == EpisodeEnd::kSuccess) continue;
    ++chosen;
    const std::filesystem::path file = out_dir / "videos" / (episode_video_name(spec.key) + ".mp4");
    if (std::filesystem::exists(file)) continue;
    EpisodeVideoOptions o = options;
    o.outcome = it->second.outcome;
    const EpisodeVideoResult r = record_episode_video(runner, spec, file, o);
    // the replay must be the benchmark's episode; say so loudly if it is not
    if (r.record.outcome != it->second.outcome ||
        std::abs(r.record.duration_s - it->second.duration_s) > 1e-3) {
      std::cerr << "bench: warning: the replay of " << episode_video_name(spec.key) << " ended "
                << to_string(r.record.outcome) << " at " << r.record.duration_s
                << " s, the run recorded " << to_string(it->second.outcome) << " at "
                << it->second.duration_s << " s\n";
    }
    std::cerr << "bench: video " << file.string() << " (" << r.frames << " frames, "
              << r.codec << ", " << r.episode_s << " s)\n";
    written.push_back(file);
  }
  return written;
}

}  // namespace unipoint
