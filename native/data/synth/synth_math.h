// Small double-precision vector, quaternion, easing and random helpers for the procedural
// generator. Per-frame math stays in plain doubles: tensors are built once per clip.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace hitmm::synth {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFps = 30.0;

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline V3 operator*(double s, V3 a) { return a * s; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(V3 a) {
  const double n = norm(a);
  return n > 1e-12 ? a * (1.0 / n) : V3{0, 0, 1};
}
inline V3 lerp(V3 a, V3 b, double t) { return a + (b - a) * t; }
inline V3 flat(V3 a) { return {a.x, 0.0, a.z}; }

// Facing direction on the ground for a yaw about +Y (yaw 0 faces +Z), and the person's left.
inline V3 yaw_forward(double yaw) { return {std::sin(yaw), 0.0, std::cos(yaw)}; }
inline V3 yaw_left(double yaw) { return {std::cos(yaw), 0.0, -std::sin(yaw)}; }
inline double yaw_towards(V3 from, V3 to) { return std::atan2(to.x - from.x, to.z - from.z); }
inline double wrap_angle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline V3 rotate(Quat q, V3 v) {
  const V3 u{q.x, q.y, q.z};
  const V3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}
inline Quat axis_angle(V3 axis, double angle) {
  const V3 a = normalized(axis) * std::sin(angle / 2);
  return {std::cos(angle / 2), a.x, a.y, a.z};
}
inline Quat rot_x(double a) { return {std::cos(a / 2), std::sin(a / 2), 0, 0}; }
inline Quat rot_y(double a) { return {std::cos(a / 2), 0, std::sin(a / 2), 0}; }
inline Quat rot_z(double a) { return {std::cos(a / 2), 0, 0, std::sin(a / 2)}; }
// Yaw, then pitch about the body's left axis (positive bends forward), then roll about forward.
inline Quat ypr(double yaw, double pitch, double roll) { return rot_y(yaw) * rot_x(pitch) * rot_z(roll); }

inline double clamp01(double u) { return std::min(1.0, std::max(0.0, u)); }
// Ease-in/out (smoothstep) of u in [0, 1].
inline double ease(double u) {
  u = clamp01(u);
  return u * u * (3 - 2 * u);
}
// 0 before t0, 1 after t1, eased in between.
inline double ramp(double t, double t0, double t1) { return t1 <= t0 ? (t >= t1 ? 1.0 : 0.0) : ease((t - t0) / (t1 - t0)); }
// 0 outside [t0, t3], 1 on [t1, t2], eased ramps between.
inline double window(double t, double t0, double t1, double t2, double t3) {
  return std::min(ramp(t, t0, t1), 1.0 - ramp(t, t2, t3));
}

using Rng = std::mt19937_64;

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}
// The generator of clip `index` under `seed`: depends on nothing else.
inline Rng clip_rng(uint64_t seed, int64_t index) {
  return Rng(splitmix64(splitmix64(seed) ^ splitmix64(static_cast<uint64_t>(index) + 0x51ED270B27ULL)));
}
inline double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0));
}
inline int uniform_int(Rng& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(rng() % static_cast<uint64_t>(hi - lo + 1));
}
inline bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
template <class T>
const T& pick(Rng& rng, const std::vector<T>& options) {
  return options[rng() % options.size()];
}
inline std::string pick(Rng& rng, std::initializer_list<std::string> options) {
  return *(options.begin() + rng() % options.size());
}

}  // namespace hitmm::synth
