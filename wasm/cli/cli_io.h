// What every subcommand shares: reading files, printing JSON results and errors.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/result.h"

namespace keypose::cli {

// The whole file, or an io_error naming the path.
Result<std::vector<std::uint8_t>> read_file_bytes(const std::string& path);
Result<bool> write_file_text(const std::string& path, const std::string& text);

// Prints {"error": {"code", "message"}} on stdout and returns kInputErrorExit.
int print_error(const Error& error);
// Prints the JSON document (indented) on stdout and returns 0.
int print_json(const nlohmann::json& doc);
// A usage error: {"error": {"code": "invalid_argument", "message"}} on stdout, "usage: keypose USAGE" on
// stderr; returns kUsageExit. Commands report through Options (cli/options.h), which calls this.
int usage_error(const std::string& usage,
                const std::string& message = "the arguments do not match the usage");

}  // namespace keypose::cli
