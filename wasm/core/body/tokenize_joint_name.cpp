#include "core/body/tokenize_joint_name.h"

#include <algorithm>
#include <cctype>

namespace keypose {

namespace {

bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool is_lower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}
bool is_alnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word), word.clear();
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (!is_alnum(c)) {
      flush();
      continue;
    }
    if (!word.empty()) {
      const char p = s[i - 1];  // the original character (the word holds it lower-cased)
      const bool camel = is_lower(p) && is_upper(c);
      // "XMLFile" → "XML", "File": an upper-case run ends before the capital of the next word.
      const bool run_end =
          is_upper(p) && is_upper(c) && i + 1 < s.size() && is_lower(s[i + 1]) && word.size() > 1;
      const bool digit_change = is_digit(p) != is_digit(c);
      if (camel || run_end || digit_change) flush();
    }
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  flush();
  return words;
}

bool is_prefix_word(const std::string& w) {
  static const std::vector<std::string> kPrefixes = {"mixamorig", "cc",  "base", "bip",  "bip01", "bip001",
                                                     "def",       "b",   "bone", "sk",   "jnt",   "joint",
                                                     "bn",        "rig", "char", "biped"};
  return std::find(kPrefixes.begin(), kPrefixes.end(), w) != kPrefixes.end();
}

bool is_suffix_word(const std::string& w) {
  static const std::vector<std::string> kSuffixes = {"jnt", "joint", "bone", "bn", "jx", "grp"};
  return std::find(kSuffixes.begin(), kSuffixes.end(), w) != kSuffixes.end();
}

char side_of_word(const std::string& w) {
  if (w == "l" || w == "left" || w == "lf" || w == "lt") return 'L';
  if (w == "r" || w == "right" || w == "rt") return 'R';
  return 0;
}

bool all_digits(const std::string& w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return is_digit(c); });
}

}  // namespace

JointNameTokens tokenize_joint_name(const std::string& name) {
  JointNameTokens t;
  const std::size_t cut = name.find_last_of(":|");
  const std::string local = cut == std::string::npos ? name : name.substr(cut + 1);
  t.helper = !local.empty() && local[0] == '_';
  std::vector<std::string> words = split_words(local);

  // Rig prefixes (and the digits that number them: "Bip01", "mixamorig7") from the front, suffixes from the
  // back; never the last word standing.
  while (words.size() > 1 &&
         (is_prefix_word(words.front()) || (all_digits(words.front()) && words.size() > 1)))
    words.erase(words.begin());
  if (words.size() > 1 && (words.back() == "end" || words.back() == "nub" || words.back() == "tip"))
    t.end_site = true, words.pop_back();
  while (words.size() > 1 && is_suffix_word(words.back())) words.pop_back();
  if (words.size() > 1 && (words.back() == "end" || words.back() == "nub"))
    t.end_site = true, words.pop_back();

  for (std::size_t i = 0; i < words.size(); ++i)
    if (const char s = side_of_word(words[i]); s && words.size() > 1) {
      t.side = s;
      words.erase(words.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    }
  if (!t.side && !words.empty()) {  // "LEFTHIP", "lefthip", "LEFTHANDINDEX1", "hipleft"
    for (const auto& [side_word, side] : {std::pair<std::string, char>{"left", 'L'}, {"right", 'R'}}) {
      std::string& first = words.front();
      std::string& last = words.back();
      if (first.size() > side_word.size() + 1 && first.compare(0, side_word.size(), side_word) == 0) {
        t.side = side, first = first.substr(side_word.size());
        break;
      }
      if (last.size() > side_word.size() + 1 &&
          last.compare(last.size() - side_word.size(), side_word.size(), side_word) == 0) {
        t.side = side, last = last.substr(0, last.size() - side_word.size());
        break;
      }
    }
  }
  t.words = words;
  for (const auto& w : words) t.word += w;
  return t;
}

}  // namespace keypose
