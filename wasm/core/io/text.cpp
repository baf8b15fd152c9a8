#include "core/io/text.h"

#include <cctype>
#include <cstdio>

namespace keypose {

namespace {

bool is_padding(char c) {
  return c == '\0' || std::isspace(static_cast<unsigned char>(c));
}

std::string mapped(std::string_view s, int (*map)(int)) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(map(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_padding(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_padding(s.back())) s.remove_suffix(1);
  return s;
}

std::string to_lower(std::string_view s) {
  return mapped(s, [](int c) { return std::tolower(c); });
}

std::string to_upper(std::string_view s) {
  return mapped(s, [](int c) { return std::toupper(c); });
}

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

}  // namespace keypose
