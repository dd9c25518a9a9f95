#include "src/sim/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace auvdive {

ProgressBar::ProgressBar(std::string label, double total, bool quiet)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1.0),
      active_(!quiet && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() {
  if (active_ && !finished_) std::fputc('\n', stderr);
}

void ProgressBar::update(double done, const std::string& suffix) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  draw(done, suffix);
}

void ProgressBar::finish(const std::string& suffix) {
  if (!active_ || finished_) return;
  draw(total_, suffix);
  std::fputc('\n', stderr);
  finished_ = true;
}

void ProgressBar::draw(double done, const std::string& suffix) {
  const double frac = std::clamp(done / total_, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth + 0.5);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = frac > 1e-6 ? elapsed * (1 - frac) / frac : 0.0;
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  %s  elapsed %.1f s, left %.1f s\033[K", label_.c_str(),
               bar.c_str(), 100 * frac, suffix.c_str(), elapsed, eta);
  std::fflush(stderr);
}

}  // namespace auvdive
