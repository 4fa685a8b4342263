// Small vector and quaternion arithmetic in double for the contact refinement, which works frame by
// frame on a few joints (a tensor op per joint and frame would cost more than the whole stage).
// Quaternions are (w, x, y, z), Hamilton product, rotating v as q v q* (as rotations.h).
#pragma once
#include <algorithm>
#include <cmath>

namespace hitmm::refine {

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
inline V3 flat(V3 a) { return {a.x, 0.0, a.z}; }  // onto the ground plane
inline V3 unit_or(V3 a, V3 fallback) {
  const double n = norm(a);
  return n > 1e-9 ? a * (1.0 / n) : fallback;
}

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Quat normalized(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return n > 0 ? Quat{q.w / n, q.x / n, q.y / n, q.z / n} : Quat{};
}
inline V3 rotate(Quat q, V3 v) {
  const V3 u{q.x, q.y, q.z};
  const V3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
// Shortest-arc rotation taking direction a onto direction b.
inline Quat between(V3 a, V3 b) {
  const double na = norm(a), nb = norm(b);
  if (na < 1e-12 || nb < 1e-12) return {};
  a = a * (1.0 / na);
  b = b * (1.0 / nb);
  const double c = dot(a, b);
  if (c < -1.0 + 1e-12) {  // opposite: half a turn about any axis perpendicular to a
    V3 axis = cross(a, std::abs(a.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0});
    axis = axis * (1.0 / norm(axis));
    return {0.0, axis.x, axis.y, axis.z};
  }
  const V3 axis = cross(a, b);
  return normalized({1.0 + c, axis.x, axis.y, axis.z});
}

// The rotation by `angle` radians about the unit vector `axis`.
inline Quat axis_angle(V3 axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s};
}

// 0 at x <= 0, 1 at x >= 1, smoothstep in between.
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace hitmm::refine
