// keypose: the native command over the same core as the browser app (batch use, benchmarks).
#include <algorithm>
#include <cstdio>
#include <string>

#include "cli/cli_io.h"
#include "cli/commands.h"

namespace keypose::cli {

std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}

}  // namespace keypose::cli

namespace {

int usage() {
  auto commands = keypose::cli::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::fprintf(stderr, "usage: keypose COMMAND [ARGS]   (JSON on stdout; see docs/cli.md)\n");
  for (const auto& c : commands) std::fprintf(stderr, "  keypose %s\n", c.usage.c_str());
  return keypose::cli::kUsageExit;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string name = argv[1];
  if (name == "--version") {
    std::printf("keypose %s\n", KEYPOSE_VERSION);
    return 0;
  }
  for (const auto& c : keypose::cli::command_registry())
    if (c.name == name) return c.run(keypose::cli::Args(argv + 2, argv + argc));
  keypose::cli::print_error(
      keypose::make_error(keypose::ErrorCode::kInvalidArgument, "keypose: unknown command '" + name + "'"));
  return usage();
}
