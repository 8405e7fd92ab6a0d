#pragma once
// Subcommands of the `unipoint` executable register themselves here, one file each
// (benchmarks/cli/cmd_<name>.cc), so adding a command never edits main.cc.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace unipoint::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

// A file-scope CommandRegistrar adds its setup function; `order` sorts the help listing.
struct CommandRegistrar {
  CommandRegistrar(int order, std::string name, CommandSetup setup);
};

// Calls every registered setup on the top-level app, in `order`.
void register_all_commands(CLI::App& app);

}  // namespace unipoint::cli
