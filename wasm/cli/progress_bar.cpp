#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace keypose::cli {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char out[32];
  if (s >= 3600)
    std::snprintf(out, sizeof out, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(out, sizeof out, "%ldm%02lds", s / 60, s % 60);
  return out;
}

}  // namespace

ProgressBar::ProgressBar(int total, std::string unit)
    : total_(total),
      unit_(std::move(unit)),
      enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

void ProgressBar::update(int done, const std::string& note) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  draw(done, note);
}

void ProgressBar::finish(int done, const std::string& note) {
  if (!enabled_) return;
  draw(done, note);
  std::fputc('\n', stderr);
}

void ProgressBar::draw(int done, const std::string& note) {
  constexpr int kWidth = 28;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  const std::string eta = rate > 0 ? clock_text((total_ - done) / rate) : "--";
  std::fprintf(stderr, "\r[%s] %d/%d %s  %.1f/s  ETA %s  %s\x1b[K", bar.c_str(), done, total_, unit_.c_str(),
               rate, eta.c_str(), note.c_str());
  std::fflush(stderr);
}

}  // namespace keypose::cli
