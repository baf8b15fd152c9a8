#include "core/io/tokenize_lines.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace keypose {

std::vector<TokenLine> tokenize_lines(std::string_view text, char comment_char) {
  std::vector<TokenLine> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view row = text.substr(pos, end - pos);
    TokenLine line{number, {}};
    std::size_t i = 0;
    while (i < row.size()) {
      while (i < row.size() && std::isspace(static_cast<unsigned char>(row[i]))) ++i;
      std::size_t j = i;
      while (j < row.size() && !std::isspace(static_cast<unsigned char>(row[j]))) ++j;
      if (j > i) line.tokens.push_back(row.substr(i, j - i));
      i = j;
    }
    const bool comment = comment_char != 0 && !line.tokens.empty() && line.tokens[0][0] == comment_char;
    if (!line.tokens.empty() && !comment) lines.push_back(std::move(line));
    pos = end + 1;
  }
  return lines;
}

bool parse_finite_double(std::string_view token, double& out) {
  char buffer[64];  // strtod needs a terminated string; numbers in these formats are short
  if (token.empty() || token.size() >= sizeof buffer) return false;
  std::copy(token.begin(), token.end(), buffer);
  buffer[token.size()] = '\0';
  char* end = nullptr;
  out = std::strtod(buffer, &end);
  return end == buffer + token.size() && std::isfinite(out);
}

std::vector<TextLine> split_lines(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = 0;
  int number = 1;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n' || text[i] == '\r') {
      if (i == text.size() && start == i) break;
      lines.push_back({text.substr(start, i - start), number++});
      if (i + 1 < text.size() && text[i] == '\r' && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  return lines;
}

}  // namespace keypose
