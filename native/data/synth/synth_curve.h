// A scalar animation channel over frame time: eased keys plus enveloped sine bursts.
#pragma once
#include <utility>
#include <vector>

namespace hitmm::synth {

class Curve {
 public:
  explicit Curve(double initial = 0.0) : initial_(initial) {}

  // Value at frame time t: keys are joined by ease-in/out segments and held outside them.
  double at(double t) const;
  // Holds the current value until t0, then eases to v at t1 (t0 <= t1, not before the last key).
  void move(double t0, double t1, double v);
  // Eases from the value at t0 to v at t1 and back by t3, holding v on [t1, t2].
  void pulse(double t0, double t1, double t2, double t3, double v);
  // Adds amp * sin(2 pi freq (t - t0) / fps + phase) on [t0, t1] with eased fade-in and fade-out.
  void oscillate(double t0, double t1, double amp, double freq_hz, double phase = 0.0, double fade = 6.0);

 private:
  struct Key {
    double t, v;
  };
  struct Burst {
    double t0, t1, amp, freq, phase, fade;
  };
  void key(double t, double v);
  double at_keys(double t) const;
  double initial_;
  std::vector<Key> keys_;
  std::vector<Burst> bursts_;
};

}  // namespace hitmm::synth
