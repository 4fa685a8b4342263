#include "hitmm/train/progress.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace hitmm {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<int64_t>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", static_cast<long long>(s / 3600),
                  static_cast<long long>(s % 3600 / 60));
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", static_cast<long long>(s / 60),
                  static_cast<long long>(s % 60));
  } else {
    std::snprintf(buf, sizeof buf, "%llds", static_cast<long long>(s));
  }
  return buf;
}

ProgressBar::ProgressBar(std::string label, int64_t first, int64_t total, std::string unit,
                         int64_t log_every)
    : label_(std::move(label)), unit_(std::move(unit)), first_(first), total_(total),
      log_every_(std::max<int64_t>(log_every, 1)), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

double ProgressBar::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressBar::items_per_second() const {
  const double t = elapsed_seconds();
  return t > 0 ? static_cast<double>(items_) / t : 0.0;
}

std::string ProgressBar::line(int64_t step, const std::vector<std::pair<std::string, double>>& values) const {
  const double done = static_cast<double>(step - first_);
  const double per_step = done > 0 ? elapsed_seconds() / done : 0.0;
  const double eta = per_step * static_cast<double>(total_ - step);
  const int width = 24;
  const int filled = total_ > 0 ? static_cast<int>(width * step / total_) : width;
  std::ostringstream out;
  out << label_ << " [" << std::string(static_cast<size_t>(filled), '#')
      << std::string(static_cast<size_t>(width - filled), '.') << "] " << step << "/" << total_;
  out.setf(std::ios::fixed);
  out.precision(4);
  for (const auto& [name, value] : values) out << " " << name << "=" << value;
  out.precision(1);
  out << " | " << items_per_second() << " " << unit_ << "/s | elapsed "
      << format_duration(elapsed_seconds()) << " | ETA " << format_duration(eta);
  return out.str();
}

void ProgressBar::update(int64_t step, int64_t items,
                         const std::vector<std::pair<std::string, double>>& values) {
  items_ += items;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(250) && step != total_) return;
    std::cerr << "\r\033[K" << line(step, values) << std::flush;
  } else if (step % log_every_ == 0 || step == total_ || step == first_ + 1) {
    std::cerr << line(step, values) << "\n";
  }
  last_draw_ = now;
}

void ProgressBar::note(const std::string& message) {
  std::cerr << (tty_ ? "\r\033[K" : "") << message << "\n";
}

void ProgressBar::finish() {
  if (tty_) std::cerr << "\n";
}

}  // namespace hitmm
