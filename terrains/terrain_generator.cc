#include "terrains/terrain_generator.h"

#include <stdexcept>
#include <string>

#include "core/random_stream.h"
#include "terrains/difficulty_table.h"

namespace unipoint {
namespace {

// the difficulty fields of each parameter struct, in difficulty-table order
std::vector<double*> difficulty_fields(TerrainParams& params) {
  struct Visitor {
    std::vector<double*> operator()(StairsParams& p) { return {&p.step_height_m}; }
    std::vector<double*> operator()(PlatformParams& p) { return {&p.platform_height_m}; }
    std::vector<double*> operator()(GapParams& p) { return {&p.gap_width_m}; }
    std::vector<double*> operator()(SlopeParams& p) { return {&p.rise_over_run}; }
    std::vector<double*> operator()(DiscreteParams& p) { return {&p.obstacle_height_m}; }
    std::vector<double*> operator()(BeamParams& p) { return {&p.beam_width_m}; }
    std::vector<double*> operator()(StonesParams& p) {
      return {&p.stone_size_m, &p.stone_spacing_m};
    }
    std::vector<double*> operator()(BarrierParams& p) { return {&p.barrier_height_m}; }
  };
  return std::visit(Visitor{}, params);
}

TerrainParams default_params(TerrainType type) {
  switch (type) {
    case TerrainType::kStairs: return StairsParams{};
    case TerrainType::kPlatform: return PlatformParams{};
    case TerrainType::kGap: return GapParams{};
    case TerrainType::kSlope: return SlopeParams{};
    case TerrainType::kDiscrete: return DiscreteParams{};
    case TerrainType::kBeam: return BeamParams{};
    case TerrainType::kStones: return StonesParams{};
    case TerrainType::kBarrier: return BarrierParams{};
  }
  throw std::logic_error("default_params: bad terrain type");
}

TrackSection build_section(const TerrainParams& params, const TrackLayout& layout,
                           std::uint64_t seed) {
  const double x0 = layout.start_length_m;
  struct Visitor {
    const TrackLayout& layout;
    double x0;
    std::uint64_t seed;
    TrackSection operator()(const StairsParams& p) { return build_stairs(p, layout, x0); }
    TrackSection operator()(const PlatformParams& p) { return build_platform(p, layout, x0); }
    TrackSection operator()(const GapParams& p) { return build_gap(p, layout, x0); }
    TrackSection operator()(const SlopeParams& p) { return build_slope(p, layout, x0); }
    TrackSection operator()(const DiscreteParams& p) {
      // the stream depends on the seed and the type only: levels share the layout
      RandomEngine rng = make_stream(seed, terrain_index(TerrainType::kDiscrete), 0,
                                     StreamPurpose::kTerrain);
      return build_discrete(p, layout, x0, rng);
    }
    TrackSection operator()(const BeamParams& p) { return build_beam(p, layout, x0); }
    TrackSection operator()(const StonesParams& p) { return build_stones(p, layout, x0); }
    TrackSection operator()(const BarrierParams& p) { return build_barrier(p, layout, x0); }
  };
  return std::visit(Visitor{layout, x0, seed}, params);
}

}  // namespace

TerrainType params_type(const TerrainParams& params) {
  return static_cast<TerrainType>(params.index());
}

std::vector<double> difficulty_values(const TerrainParams& params) {
  TerrainParams copy = params;
  std::vector<double> out;
  for (double* f : difficulty_fields(copy)) out.push_back(*f);
  return out;
}

TerrainParams params_with_difficulty(TerrainType type, std::span<const double> values) {
  TerrainParams params = default_params(type);
  const std::vector<DifficultyRange> ranges = difficulty_ranges(type);
  std::vector<double*> fields = difficulty_fields(params);
  if (values.size() != fields.size()) {
    std::string names;
    for (const DifficultyRange& r : ranges) names += (names.empty() ? "" : ", ") +
                                                     std::string(r.parameter);
    throw std::runtime_error(std::string(terrain_type_name(type)) + ": got " +
                             std::to_string(values.size()) + " difficulty values; expected " +
                             std::to_string(fields.size()) + " (" + names + ")");
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    require_positive(terrain_type_name(type), ranges[i].parameter, values[i]);
    *fields[i] = values[i];
  }
  return params;
}

TerrainParams params_for_level(TerrainType type, int level, const LevelZeroValues& level0) {
  check_level(level);
  std::vector<double> values;
  for (const DifficultyRange& r : difficulty_ranges(type, level0)) values.push_back(level_value(r, level));
  return params_with_difficulty(type, values);
}

TerrainMesh generate_tile(const TerrainParams& params, std::uint64_t seed, int level,
                          const TrackLayout& layout) {
  const TerrainType type = params_type(params);
  const std::string name = std::string(terrain_type_name(type)) +
                           (level >= 0 ? " level " + std::to_string(level) : " (exact parameters)");
  if (level != -1) check_level(level);
  TerrainMesh mesh = assemble_track(layout, build_section(params, layout, seed), name);
  TerrainMetadata& m = mesh.meta;
  m.type = std::string(terrain_type_name(type));
  m.level = level;
  m.exact_parameters = level == -1;
  m.terrain_flag = terrain_index(type);
  m.seed = seed;
  const std::vector<DifficultyRange> ranges = difficulty_ranges(type);
  const std::vector<double> values = difficulty_values(params);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    m.difficulty.push_back({std::string(ranges[i].parameter), values[i]});
  }
  validate_mesh(mesh, name);
  return mesh;
}

TerrainMesh generate_level_tile(TerrainType type, int level, std::uint64_t seed,
                                const TrackLayout& layout, const LevelZeroValues& level0) {
  return generate_tile(params_for_level(type, level, level0), seed, level, layout);
}

}  // namespace unipoint
