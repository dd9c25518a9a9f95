#include "src/sim/progress.h"

#include <unistd.h>

#include <algorithm>

namespace auvdive {

ProgressBar::ProgressBar(std::string label, double total, bool quiet)
    : ProgressBar(std::move(label), total, quiet, stderr, std::chrono::seconds(10)) {}

ProgressBar::ProgressBar(std::string label, double total, bool quiet, std::FILE* stream,
                         std::chrono::milliseconds line_interval)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1.0),
      stream_(stream),
      active_(!quiet && stream != nullptr),
      terminal_(stream != nullptr && isatty(fileno(stream))),
      line_interval_(line_interval),
      start_(std::chrono::steady_clock::now()),
      last_(terminal_ ? start_ - std::chrono::seconds(1) : start_) {}

ProgressBar::~ProgressBar() {
  if (active_ && terminal_ && !finished_) std::fputc('\n', stream_);
}

void ProgressBar::update(double done, const std::string& suffix) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(100) : line_interval_;
  if (now - last_ < interval) return;
  last_ = now;
  draw(done, suffix);
}

void ProgressBar::finish(const std::string& suffix) {
  if (!active_ || finished_) return;
  finished_ = true;
  if (!terminal_) return;
  draw(total_, suffix);
  std::fputc('\n', stream_);
}

void ProgressBar::draw(double done, const std::string& suffix) {
  const double frac = std::clamp(done / total_, 0.0, 1.0);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = frac > 1e-6 ? elapsed * (1 - frac) / frac : 0.0;
  if (!terminal_) {
    std::fprintf(stream_, "%s: %5.1f%%  %s  elapsed %.0f s, left %.0f s\n", label_.c_str(),
                 100 * frac, suffix.c_str(), elapsed, eta);
    std::fflush(stream_);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth + 0.5);
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stream_, "\r%s [%s] %5.1f%%  %s  elapsed %.1f s, left %.1f s\033[K", label_.c_str(),
               bar.c_str(), 100 * frac, suffix.c_str(), elapsed, eta);
  std::fflush(stream_);
}

}  // namespace auvdive
