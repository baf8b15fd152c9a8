// One command's options, declared once: each binds a flag to the variable it sets, with its value type, help
// text and (taken from the variable) its default. parse() reads the arguments, --name VALUE or --name=VALUE
// in any order, and reports every usage error in one format with one exit code (kUsageExit, docs/cli.md):
//
//   Options options("convert", kUsage);
//   options.number("--sigma", prepare.smooth_sigma_s, "low-pass sigma in seconds (0: none)", {0})
//       .text("--asf", asf, "the ASF skeleton of an AMC take")
//       .positionals(files, 2, 2);
//   if (auto exit = options.parse(args)) return *exit;
//
// Messages: "keypose convert: --sigma: 'abc' is not a number", "... unknown option '--sgima'", "... --dims
// is required", "... --dims: 0 is out of range (at least 1)". --help (or -h) prints the usage line and the
// option table on stdout and exits 0.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace keypose::cli {

// Inclusive bounds of a number option.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

class Options {
 public:
  Options(std::string command, std::string usage);

  // Options with a value. A number is finite; an integer is whole (an unsigned one is not negative).
  Options& number(const std::string& flag, double& target, const std::string& help, Bounds bounds = {});
  Options& integer(const std::string& flag, int& target, const std::string& help, Bounds bounds = {});
  Options& integer(const std::string& flag, std::uint64_t& target, const std::string& help);
  Options& text(const std::string& flag, std::optional<std::string>& target, const std::string& help);
  Options& choice(const std::string& flag, std::string& target, const std::vector<std::string>& values,
                  const std::string& help);
  // May be given any number of times; the values in order.
  Options& list(const std::string& flag, std::vector<std::string>& target, const std::string& help);
  // A switch without a value: true when given.
  Options& flag(const std::string& flag, bool& target, const std::string& help);
  // Marks the option declared last as required.
  Options& required();
  // The arguments that are not options (min..max of them, in order).
  Options& positionals(std::vector<std::string>& target, std::size_t min,
                       std::size_t max = std::numeric_limits<std::size_t>::max());

  // Sets the bound variables from args. nullopt: go on; otherwise the exit code to return (0 after --help,
  // kUsageExit after a usage error, which is already printed).
  std::optional<int> parse(const Args& args);
  // True when the flag was among the arguments parse() read.
  bool given(const std::string& flag) const;
  // A usage error the command finds after parse() (options that exclude each other, a malformed
  // KEY=VALUE): printed in the same format; returns kUsageExit.
  int fail(const std::string& message) const;
  // The usage line and one line per option: flag, value, help, default.
  std::string help() const;

 private:
  struct Spec {
    std::string flag;
    std::string value_name;  // empty for a switch
    std::string help;
    std::string default_text;
    bool repeatable = false;
    bool required = false;
    bool seen = false;
    // Sets the target from the value text; an error message (without the flag) when it does not fit.
    std::function<std::optional<std::string>(const std::string&)> set;
  };
  Options& add(Spec spec);
  Spec* find(const std::string& flag);

  std::string command_;
  std::string usage_;
  std::vector<Spec> specs_;
  std::vector<std::string>* positionals_ = nullptr;
  std::size_t min_positionals_ = 0, max_positionals_ = 0;
};

// The number parse() accepts: the whole text a finite number (no trailing characters, no inf/nan).
bool parse_number(const std::string& text, double& out);
// The integer parse() accepts: the whole text a whole number that fits an int.
bool parse_integer(const std::string& text, int& out);

}  // namespace keypose::cli
