// A one-line progress bar on stderr for long batch runs: done/total, rate and time left, redrawn at most
// five times a second. Silent when stderr is not a terminal (logs and CI stay clean).
#pragma once

#include <chrono>
#include <string>

namespace keypose::cli {

class ProgressBar {
 public:
  ProgressBar(int total, std::string unit);  // unit: "takes"
  // done of total finished; note: a short text after the bar (the counts so far).
  void update(int done, const std::string& note);
  // Redraws a last time and ends the line.
  void finish(int done, const std::string& note);

 private:
  void draw(int done, const std::string& note);
  int total_;
  std::string unit_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace keypose::cli
