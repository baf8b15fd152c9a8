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

// The command list: on stdout with exit 0 when asked for (--help, -h, help), on stderr with the usage exit
// code after a usage error.
int usage(std::FILE* out, int exit_code) {
  auto commands = keypose::cli::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::fprintf(out, "usage: keypose COMMAND [ARGS]   (JSON on stdout; see docs/cli.md)\n");
  for (const auto& c : commands) std::fprintf(out, "  keypose %s\n", c.usage.c_str());
  std::fprintf(out, "keypose COMMAND --help lists a command's options; keypose --version its version.\n");
  return exit_code;
}

const keypose::cli::Command* find_command(const std::string& name) {
  for (const auto& c : keypose::cli::command_registry())
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr, keypose::cli::kUsageExit);
  const std::string name = argv[1];
  if (name == "--version") {
    std::printf("keypose %s\n", KEYPOSE_VERSION);
    return 0;
  }
  if (name == "--help" || name == "-h" || (name == "help" && argc == 2)) return usage(stdout, 0);
  // "keypose help CMD" is "keypose CMD --help".
  if (name == "help" && argc == 3)
    if (const auto* c = find_command(argv[2])) return c->run({"--help"});
  if (const auto* c = find_command(name)) return c->run(keypose::cli::Args(argv + 2, argv + argc));
  const std::string unknown = name == "help" ? std::string(argv[2]) : name;
  keypose::cli::print_error(keypose::make_error(keypose::ErrorCode::kInvalidArgument,
                                                "keypose: unknown command '" + unknown + "'"));
  return usage(stderr, keypose::cli::kUsageExit);
}
