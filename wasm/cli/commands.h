// The keypose command's subcommands: one file each (cmd_<name>.cpp), each registering itself with
// `const CommandRegistration kRegistration{"name", "usage line", run_name};`. JSON on stdout (docs/cli.md).
#pragma once

#include <string>
#include <vector>

namespace keypose::cli {

using Args = std::vector<std::string>;  // the arguments after the subcommand's name

// Returns the process exit code: 0 success, kUsageExit for a usage error and kInputErrorExit for bad input;
// both print a JSON error object on stdout (docs/cli.md).
using CommandFn = int (*)(const Args& args);
constexpr int kUsageExit = 2;
constexpr int kInputErrorExit = 2;

struct Command {
  std::string name;
  std::string usage;
  CommandFn run;
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  CommandRegistration(std::string name, std::string usage, CommandFn run) {
    command_registry().push_back({std::move(name), std::move(usage), run});
  }
};

}  // namespace keypose::cli
