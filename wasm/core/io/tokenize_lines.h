// Text formats read as numbered lines (TRC, magnetic CSV) or numbered lines of whitespace-separated tokens
// (BVH, ASF/AMC), so that every error can name its line.
#pragma once

#include <string_view>
#include <vector>

namespace keypose {

struct TokenLine {
  int number = 0;                        // 1-based line number in the file
  std::vector<std::string_view> tokens;  // views into the text: the text must outlive them
};

struct TextLine {
  std::string_view text;  // without its line ending; a view into the text
  int number = 0;         // 1-based
};

// Every line, blank ones included; \n, \r\n and \r all end a line.
std::vector<TextLine> split_lines(std::string_view text);

// Lines without tokens are left out; so are lines whose first token starts with comment_char (0: none).
std::vector<TokenLine> tokenize_lines(std::string_view text, char comment_char = 0);

// A whole token as a finite number (no trailing characters, no inf/nan); false otherwise.
bool parse_finite_double(std::string_view token, double& out);

}  // namespace keypose
