// `unipoint terrain export|list|grid`: write a tile as a mesh file with its metadata, print the
// table of types x levels, and build the whole grid once to report its cost.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "benchmarks/cli/command_registry.h"
#include "terrains/custom_terrain.h"
#include "terrains/difficulty_table.h"
#include "terrains/terrain_export.h"
#include "terrains/terrain_generator.h"
#include "terrains/terrain_grid.h"

namespace unipoint::cli {
namespace {

struct ExportArgs {
  std::string type;
  int level = -1;
  std::vector<double> values;
  std::uint64_t seed = 0;
  std::string from;
  std::string out;
};

void run_export(const ExportArgs& a) {
  TerrainMesh mesh;
  if (!a.from.empty()) {
    if (!a.type.empty() || a.level != -1 || !a.values.empty()) {
      throw std::runtime_error("terrain export: --from takes no --type, --level or --value");
    }
    mesh = load_custom_terrain(a.from);
  } else {
    if (a.type.empty()) throw std::runtime_error("terrain export: --type is required (or --from)");
    const TerrainType type = parse_terrain_type(a.type);
    if ((a.level == -1) == a.values.empty()) {
      throw std::runtime_error(
          "terrain export: give either --level 0..9 or the exact difficulty value(s) with "
          "--value");
    }
    mesh = a.values.empty() ? generate_level_tile(type, a.level, a.seed)
                            : generate_tile(params_with_difficulty(type, a.values), a.seed);
  }
  for (const auto& p : export_terrain(mesh, a.out)) std::cout << p.string() << "\n";
}

std::string format_value(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

void run_list(bool csv) {
  if (csv) {
    std::cout << "terrain,parameter,unit";
    for (int l = 0; l < kNumLevels; ++l) std::cout << ",level_" << l;
    std::cout << "\n";
  } else {
    std::cout << std::left << std::setw(10) << "terrain" << std::setw(23) << "parameter"
              << std::setw(5) << "unit";
    for (int l = 0; l < kNumLevels; ++l) std::cout << std::setw(8) << ("L" + std::to_string(l));
    std::cout << "\n";
  }
  for (const DifficultyRange& r : paper_difficulty_ranges()) {
    if (csv) {
      std::cout << terrain_type_name(r.type) << "," << r.parameter << "," << r.unit;
      for (int l = 0; l < kNumLevels; ++l) std::cout << "," << format_value(level_value(r, l));
      std::cout << "\n";
    } else {
      std::cout << std::left << std::setw(10) << terrain_type_name(r.type) << std::setw(23)
                << r.parameter << std::setw(5) << r.unit;
      for (int l = 0; l < kNumLevels; ++l) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%.3f", level_value(r, l));
        std::cout << std::setw(8) << buf;
      }
      std::cout << "\n";
    }
  }
}

void run_grid(std::uint64_t seed, bool csv) {
  TerrainGridOptions options;
  options.seed = seed;
  const TerrainGrid grid(options);
  std::cout << (csv ? "terrain,level,triangles,vertices,track_length_m,time_limit_s,"
                      "generate_ms,bullet_ms,embree_ms\n"
                    : "terrain   level triangles track_m limit_s gen_ms  bullet_ms embree_ms\n");
  for (TerrainType t : kAllTerrainTypes) {
    for (int l = 0; l < kNumLevels; ++l) {
      const TerrainTile& tile = grid.tile(t, l);
      const TerrainMetadata& m = tile.mesh->meta;
      char buf[256];
      if (csv) {
        std::snprintf(buf, sizeof buf, "%s,%d,%zu,%zu,%.3f,%.0f,%.4f,%.4f,%.4f\n", m.type.c_str(),
                      l, tile.mesh->num_triangles(), tile.mesh->num_vertices(),
                      m.bounds.x_max - m.bounds.x_min, m.time_limit_s, tile.generate_s * 1e3,
                      tile.bullet_s * 1e3, tile.embree_s * 1e3);
      } else {
        std::snprintf(buf, sizeof buf, "%-9s %5d %9zu %7.2f %7.0f %7.3f %9.3f %9.3f\n",
                      m.type.c_str(), l, tile.mesh->num_triangles(),
                      m.bounds.x_max - m.bounds.x_min, m.time_limit_s, tile.generate_s * 1e3,
                      tile.bullet_s * 1e3, tile.embree_s * 1e3);
      }
      std::cout << buf;
    }
  }
  const TerrainGridStats& s = grid.stats();
  std::cerr << "grid: 80 tiles in " << s.total_s * 1e3 << " ms; triangles " << s.triangles
            << " (per tile " << s.min_triangles << ".." << s.max_triangles << "); memory: meshes "
            << s.mesh_bytes / 1024.0 << " KiB, Bullet " << s.bullet_bytes / 1024.0
            << " KiB, Embree " << s.embree_bytes / 1024.0 << " KiB\n";
}

CommandRegistrar reg(40, "terrain", [](CLI::App& app) {
  auto* terrain = app.add_subcommand("terrain", "Terrain tiles: export, list, grid");
  terrain->require_subcommand(1);

  auto args = std::make_shared<ExportArgs>();
  auto* exp = terrain->add_subcommand(
      "export", "Write one tile as OBJ, PLY, STL, glTF or GLB (by extension) plus FILE.json");
  exp->add_option("--type", args->type,
                  "stairs, platform, gap, slope, discrete, beam, stones or barrier");
  exp->add_option("--level", args->level, "difficulty level 0..9");
  exp->add_option("--value", args->values,
                  "exact difficulty value(s) in SI units instead of a level (stones: size "
                  "spacing)");
  exp->add_option("--seed", args->seed, "layout seed (discrete obstacles)");
  exp->add_option("--from", args->from, "a custom terrain (YAML primitives or a mesh) to convert");
  exp->add_option("--out", args->out, "output file: .obj .ply .stl .gltf .glb")->required();
  exp->callback([args] { run_export(*args); });

  auto csv = std::make_shared<bool>(false);
  auto* list = terrain->add_subcommand("list", "The difficulty parameters of every type x level");
  list->add_flag("--csv", *csv, "CSV instead of a table");
  list->callback([csv] { run_list(*csv); });

  auto grid_seed = std::make_shared<std::uint64_t>(0);
  auto grid_csv = std::make_shared<bool>(false);
  auto* grid = terrain->add_subcommand(
      "grid", "Build the 8 x 10 grid (meshes, Bullet shapes, Embree scenes) and report its cost");
  grid->add_option("--seed", *grid_seed, "layout seed");
  grid->add_flag("--csv", *grid_csv, "CSV instead of a table");
  grid->callback([grid_seed, grid_csv] { run_grid(*grid_seed, *grid_csv); });
});

}  // namespace
}  // namespace unipoint::cli
