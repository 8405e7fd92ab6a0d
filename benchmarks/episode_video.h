#pragma once
// Videos and stills of evaluation episodes: an episode is replayed through the same runner the
// benchmark used (EnvEpisodeRunner::run_observed, so its trajectory is the benchmark's bit for
// bit) and rendered off-screen (engine/render) to MP4 or PNG. The benchmark itself never renders:
// `bench --video` replays only the chosen episodes after the run.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "benchmarks/env_runner.h"
#include "engine/render/camera.h"
#include "engine/render/env_scene.h"
#include "engine/render/video_writer.h"

namespace unipoint {

struct EpisodeVideoOptions {
  int width = 640, height = 480;
  CameraMode camera = CameraMode::kChase;
  OverlayOptions overlays{true, true, true};
  VideoOptions video;                  // fps, quality
  double still_time_s = 1.0;           // PNG: the frame at this simulated time (or the last)
  double hold_end_s = 0.6;             // MP4: the last frame repeated this long
  std::optional<EpisodeEnd> outcome;   // shown in the text strip from the start when known
};

struct EpisodeVideoResult {
  EpisodeRecord record;      // what the replay produced
  int frames = 0;            // written (MP4) or 1 (PNG)
  double episode_s = 0.0;    // wall time of the replay, rendering and encoding included
  double render_s = 0.0;     // of which rendering
  double encode_s = 0.0;     // of which encoding
  std::string codec;         // "libx264", ... or "png"
};

// Replays `spec` on `runner` and writes `out` (.mp4 or .png, by its extension).
EpisodeVideoResult record_episode_video(EnvEpisodeRunner& runner, const EpisodeSpec& spec,
                                        const std::filesystem::path& out,
                                        const EpisodeVideoOptions& options);

// `bench --video failures|all`: after a run, the episodes of `episodes_file` that failed (or all
// of them), at most `max_videos` in plan order, each replayed into out_dir/videos/<key>.mp4.
// Existing videos are kept (a resumed run does not redo them). Returns the files written.
std::vector<std::filesystem::path> write_benchmark_videos(
    const Protocol& protocol, std::shared_ptr<const EnvRunnerShared> shared,
    const std::filesystem::path& episodes_file, const std::filesystem::path& out_dir,
    const std::string& which, int max_videos, const EpisodeVideoOptions& options);

// Throws the renderer's error (OSMesa missing, ...) now, so `bench --video` fails before the run
// rather than after it.
void check_video_support();

// The file name of an episode's video: method_condition_terrain_L<level>_s<seed>_e<env>_r<rollout>.
std::string episode_video_name(const EpisodeKey& key);

}  // namespace unipoint
