#pragma once
// Exact-value terrain settings of a protocol (`settings:` in the YAML): a named tile whose
// difficulty parameters are set directly instead of by a level, e.g. the paper's real-world
// 70 cm platform, which falls between levels 7 (0.717 m) and 6 (0.650 m) of the table. Episodes
// on a setting carry its name in the terrain column of episodes.csv and level -1.

#include <cstdint>
#include <string>
#include <vector>

#include "core/config_yaml.h"
#include "terrains/terrain_generator.h"
#include "terrains/terrain_types.h"

namespace unipoint {

struct ExactSetting {
  std::string name;           // e.g. "platform_70cm"; must not be a terrain type name
  TerrainType type = TerrainType::kStairs;
  std::vector<double> values; // the type's difficulty parameters in table order, SI
                              // (slope: rise over run)
  bool backward = false;      // walked backward: spawn at the +x end, command -v_x, success =
                              // crossing the goal line in -x
  double stairs_tread_m = 0;  // stairs only, `tread:`: the tread depth; 0 keeps the generator's
                              // (StairsParams, 0.30 m)
};

// One `settings:` entry: {name, terrain, <parameter>: value..., direction: forward|backward,
// tread: m (stairs only)}.
// The parameters are the type's names of the difficulty table (`unipoint terrain list`), in
// metres; a slope may give `incline_deg` instead of `incline_rise_over_run`. Errors name the
// key and what was expected.
ExactSetting read_exact_setting(const ConfigNode& node);

// The setting's tile: generate_tile(params_with_difficulty(...), seed, -1) with the setting's
// tread if it has one, reversed for a backward setting (reverse_track_direction). Its metadata
// has exact_parameters = true and the tread among its geometry values.
TerrainMesh make_setting_tile(const ExactSetting& setting, std::uint64_t seed,
                              const TrackLayout& layout = {});

}  // namespace unipoint
