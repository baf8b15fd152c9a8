#include "cli/options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <utility>

#include "cli/cli_io.h"
#include "core/io/tokenize_lines.h"

namespace keypose::cli {

namespace {

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// "" when v is within the bounds, else what they are.
std::string out_of(const Bounds& b, double v) {
  if (v >= b.min && v <= b.max) return "";
  const std::string range = std::isinf(b.max)   ? "at least " + shown(b.min)
                            : std::isinf(b.min) ? "at most " + shown(b.max)
                                                : "from " + shown(b.min) + " to " + shown(b.max);
  return shown(v) + " is out of range (" + range + ")";
}

std::string joined(const std::vector<std::string>& values, const char* separator) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : separator) + v;
  return out;
}

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

// Sets `target` from a value that `parse` reads and `bounds` admit; else says what is wrong with the value.
template <typename T>
std::function<std::optional<std::string>(const std::string&)> bounded(T& target, Bounds bounds,
                                                                      bool (*parse)(const std::string&, T&),
                                                                      const char* not_parsed) {
  return [&target, bounds, parse, not_parsed](const std::string& value) -> std::optional<std::string> {
    T v{};
    if (!parse(value, v)) return quoted(value) + " " + not_parsed;
    if (auto range = out_of(bounds, v); !range.empty()) return range;
    target = v;
    return std::nullopt;
  };
}

}  // namespace

bool parse_number(const std::string& text, double& out) {
  return parse_finite_double(text, out);
}

bool parse_integer(const std::string& text, int& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    return false;
  out = static_cast<int>(v);
  return true;
}

Options::Options(std::string command, std::string usage)
    : command_(std::move(command)), usage_(std::move(usage)) {}

Options& Options::add(Spec spec) {
  specs_.push_back(std::move(spec));
  return *this;
}

Options::Spec* Options::find(const std::string& flag) {
  for (Spec& s : specs_)
    if (s.flag == flag) return &s;
  return nullptr;
}

Options& Options::number(const std::string& flag, double& target, const std::string& help, Bounds bounds) {
  return add({flag, "X", help, shown(target), false, false, false,
              bounded(target, bounds, parse_number, "is not a number")});
}

Options& Options::integer(const std::string& flag, int& target, const std::string& help, Bounds bounds) {
  return add({flag, "N", help, std::to_string(target), false, false, false,
              bounded(target, bounds, parse_integer, "is not a whole number")});
}

Options& Options::integer(const std::string& flag, std::uint64_t& target, const std::string& help) {
  return add({flag, "N", help, std::to_string(target), false, false, false,
              [&target](const std::string& value) -> std::optional<std::string> {
                errno = 0;
                char* end = nullptr;
                const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
                if (value.empty() || value[0] == '-' || errno != 0 || end != value.c_str() + value.size())
                  return quoted(value) + " is not a whole number >= 0";
                target = v;
                return std::nullopt;
              }});
}

Options& Options::text(const std::string& flag, std::optional<std::string>& target, const std::string& help) {
  return add({flag, "VALUE", help, target.value_or(""), false, false, false,
              [&target](const std::string& value) -> std::optional<std::string> {
                target = value;
                return std::nullopt;
              }});
}

Options& Options::choice(const std::string& flag, std::string& target, const std::vector<std::string>& values,
                         const std::string& help) {
  return add({flag, joined(values, "|"), help, target, false, false, false,
              [&target, values](const std::string& value) -> std::optional<std::string> {
                for (const auto& v : values)
                  if (v == value) {
                    target = value;
                    return std::nullopt;
                  }
                return quoted(value) + " is not one of " + joined(values, ", ");
              }});
}

Options& Options::list(const std::string& flag, std::vector<std::string>& target, const std::string& help) {
  return add({flag, "VALUE", help + " (repeatable)", "", true, false, false,
              [&target](const std::string& value) -> std::optional<std::string> {
                target.push_back(value);
                return std::nullopt;
              }});
}

Options& Options::flag(const std::string& flag, bool& target, const std::string& help) {
  return add(
      {flag, "", help, "", false, false, false, [&target](const std::string&) -> std::optional<std::string> {
         target = true;
         return std::nullopt;
       }});
}

Options& Options::required() {
  if (!specs_.empty()) specs_.back().required = true;
  return *this;
}

Options& Options::positionals(std::vector<std::string>& target, std::size_t min, std::size_t max) {
  positionals_ = &target;
  min_positionals_ = min;
  max_positionals_ = max;
  return *this;
}

std::optional<int> Options::parse(const Args& args) {
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << help();
      return 0;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      rest.push_back(arg);
      continue;
    }
    const auto eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    Spec* spec = find(name);
    if (!spec) return fail("unknown option " + quoted(name));
    if (spec->seen && !spec->repeatable) return fail(name + " is given more than once");
    spec->seen = true;
    std::string value;
    if (spec->value_name.empty()) {
      if (eq != std::string::npos) return fail(name + " takes no value");
    } else if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      return fail(name + " needs a value (" + spec->value_name + ")");
    }
    if (auto error = spec->set(value)) return fail(name + ": " + *error);
  }
  for (const Spec& s : specs_)
    if (s.required && !s.seen) return fail(s.flag + " is required");
  const std::size_t max = positionals_ ? max_positionals_ : 0;
  const std::size_t min = positionals_ ? min_positionals_ : 0;
  if (rest.size() < min || rest.size() > max) {
    const std::string expected = min == max          ? std::to_string(min)
                                 : rest.size() < min ? "at least " + std::to_string(min)
                                                     : "at most " + std::to_string(max);
    return fail("expected " + expected + " argument" + (min == 1 && max == 1 ? "" : "s") +
                " besides the options, got " + std::to_string(rest.size()));
  }
  if (positionals_) *positionals_ = std::move(rest);
  return std::nullopt;
}

bool Options::given(const std::string& flag) const {
  for (const Spec& s : specs_)
    if (s.flag == flag) return s.seen;
  return false;
}

int Options::fail(const std::string& message) const {
  return usage_error(usage_, "keypose " + command_ + ": " + message);
}

std::string Options::help() const {
  std::string out = "usage: keypose " + usage_ + "\n";
  for (const Spec& s : specs_) {
    std::string line = "  " + s.flag + (s.value_name.empty() ? "" : " " + s.value_name);
    line.resize(std::max<std::size_t>(line.size() + 2, 28), ' ');
    line += s.help;
    if (s.required)
      line += " (required)";
    else if (!s.default_text.empty())
      line += " (default " + s.default_text + ")";
    out += line + "\n";
  }
  return out;
}

}  // namespace keypose::cli
