#include "benchmarks/cli/command_registry.h"

#include <algorithm>
#include <vector>

namespace unipoint::cli {
namespace {

struct Entry {
  int order;
  std::string name;
  CommandSetup setup;
};

// function-local static: registrars in other translation units may run before this file's
// globals are initialized
std::vector<Entry>& registry() {
  static std::vector<Entry> entries;
  return entries;
}

}  // namespace

CommandRegistrar::CommandRegistrar(int order, std::string name, CommandSetup setup) {
  registry().push_back({order, std::move(name), std::move(setup)});
}

void register_all_commands(CLI::App& app) {
  auto entries = registry();
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  for (const Entry& e : entries) e.setup(app);
}

}  // namespace unipoint::cli
