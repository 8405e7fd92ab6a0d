#pragma once
// One entry point for every generated tile. A tile is made from a parameter struct of its type
// (TerrainParams); "level -> parameters" is a separate mapping (params_for_level), so tiles can
// also be made from exact parameter values (params_with_difficulty), e.g. the real-world settings.

#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "terrains/barrier.h"
#include "terrains/beam.h"
#include "terrains/difficulty_table.h"
#include "terrains/discrete.h"
#include "terrains/gap.h"
#include "terrains/platform.h"
#include "terrains/slope.h"
#include "terrains/stairs.h"
#include "terrains/stones.h"
#include "terrains/terrain_mesh.h"
#include "terrains/terrain_types.h"
#include "terrains/track_layout.h"

namespace unipoint {

// Alternatives in TerrainType order, so index() == terrain_index(type).
using TerrainParams = std::variant<StairsParams, PlatformParams, GapParams, SlopeParams,
                                   DiscreteParams, BeamParams, StonesParams, BarrierParams>;

TerrainType params_type(const TerrainParams& params);
// The type's difficulty values in paper_difficulty_ranges() order (two for stones, else one).
std::vector<double> difficulty_values(const TerrainParams& params);
// Default geometry of `type` with its difficulty parameters set to `values` (in table order).
// Throws std::runtime_error when the count is wrong or a value is not positive.
TerrainParams params_with_difficulty(TerrainType type, std::span<const double> values);
// The paper's level: every difficulty parameter at easy + (hard - easy) * level / 9; with
// `level0`, the easy end of the parameters it names is its value (difficulty_table.h).
TerrainParams params_for_level(TerrainType type, int level, const LevelZeroValues& level0 = {});

// The tile of `params`. `seed` picks the random layout (only `discrete` has one; the same seed
// gives the same layout at every level, so levels differ only in difficulty); `level` is stored
// in the metadata (-1 for exact-parameter tiles, which also get meta.exact_parameters = true).
// The mesh is validated before it is returned.
TerrainMesh generate_tile(const TerrainParams& params, std::uint64_t seed, int level = -1,
                          const TrackLayout& layout = {});
// generate_tile(params_for_level(type, level, level0), seed, level, layout).
TerrainMesh generate_level_tile(TerrainType type, int level, std::uint64_t seed,
                                const TrackLayout& layout = {}, const LevelZeroValues& level0 = {});

}  // namespace unipoint
