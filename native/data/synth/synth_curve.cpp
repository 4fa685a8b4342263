#include "synth_curve.h"

#include <cmath>

#include "synth_math.h"

namespace hitmm::synth {

double Curve::at_keys(double t) const {
  if (keys_.empty()) return initial_;
  if (t <= keys_.front().t) return keys_.front().v;
  if (t >= keys_.back().t) return keys_.back().v;
  size_t i = 1;
  while (keys_[i].t < t) ++i;
  const Key& a = keys_[i - 1];
  const Key& b = keys_[i];
  return a.v + (b.v - a.v) * ease((t - a.t) / std::max(1e-9, b.t - a.t));
}

double Curve::at(double t) const {
  double v = at_keys(t);
  for (const Burst& b : bursts_) {
    if (t <= b.t0 || t >= b.t1) continue;
    const double env = window(t, b.t0, b.t0 + b.fade, b.t1 - b.fade, b.t1);
    v += env * b.amp * std::sin(2 * kPi * b.freq * (t - b.t0) / kFps + b.phase);
  }
  return v;
}

void Curve::key(double t, double v) {
  if (!keys_.empty() && t <= keys_.back().t + 1e-9) {
    keys_.back().v = v;
    return;
  }
  keys_.push_back({t, v});
}

void Curve::move(double t0, double t1, double v) {
  // Keys only go forward in time: a move that starts before the last key starts from it.
  if (!keys_.empty()) t0 = std::max(t0, keys_.back().t);
  key(t0, at_keys(t0));
  key(std::max(t1, t0 + 1.0), v);
}

void Curve::pulse(double t0, double t1, double t2, double t3, double v) {
  const double base = at_keys(t0);
  move(t0, t1, v);
  move(t2, t3, base);
}

void Curve::oscillate(double t0, double t1, double amp, double freq_hz, double phase, double fade) {
  if (t1 <= t0) return;
  bursts_.push_back({t0, t1, amp, freq_hz, phase, std::min(fade, (t1 - t0) / 2)});
}

}  // namespace hitmm::synth
