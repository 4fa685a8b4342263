#include "hitmm/motion/rotations.h"

#include <ATen/ATen.h>

#include <string>
#include <vector>

#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

std::string shape_str(const at::Tensor& t) { return c10::str(t.sizes()); }

void check_last(const at::Tensor& t, int64_t n, const char* fn, const char* what) {
  if (t.dim() < 1 || t.size(-1) != n) {
    throw InvalidArgument(std::string(fn) + ": expected " + what + " of shape [..., " +
                          std::to_string(n) + "], got " + shape_str(t));
  }
}

void check_matrix(const at::Tensor& m, const char* fn) {
  if (m.dim() < 2 || m.size(-1) != 3 || m.size(-2) != 3) {
    throw InvalidArgument(std::string(fn) + ": expected matrices of shape [..., 3, 3], got " +
                          shape_str(m));
  }
}

at::Tensor comp(const at::Tensor& t, int64_t i) { return t.select(-1, i); }

at::Tensor dot3(const at::Tensor& a, const at::Tensor& b) { return (a * b).sum(-1); }  // [...]

// Cross product over the last dim, broadcasting the leading dims.
at::Tensor cross3(const at::Tensor& a, const at::Tensor& b) {
  at::Tensor ax = comp(a, 0), ay = comp(a, 1), az = comp(a, 2);
  at::Tensor bx = comp(b, 0), by = comp(b, 1), bz = comp(b, 2);
  return at::stack({ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx}, -1);
}

at::Tensor vec_norm(const at::Tensor& v) { return at::linalg_vector_norm(v, 2, {-1}, true); }

at::Tensor safe_normalize(const at::Tensor& v, double eps = 1e-12) {
  return v / vec_norm(v).clamp_min(eps);
}

// Quaternion from scalar part [...] and vector part [..., 3].
at::Tensor make_quat(const at::Tensor& w, const at::Tensor& xyz) {
  return at::cat({w.unsqueeze(-1), xyz}, -1);
}

at::Tensor quat_w(const at::Tensor& q) { return comp(q, 0); }
at::Tensor quat_xyz(const at::Tensor& q) { return q.narrow(-1, 1, 3); }

// Makes w >= 0 so that each rotation has one representative.
at::Tensor quat_positive_w(const at::Tensor& q) {
  return at::where(quat_w(q).unsqueeze(-1) < 0, -q, q);
}

// A unit vector perpendicular to each unit vector u [..., 3].
at::Tensor any_perpendicular(const at::Tensor& u) {
  at::Tensor ex = at::zeros_like(u);
  ex.select(-1, 0).fill_(1);
  at::Tensor ey = at::zeros_like(u);
  ey.select(-1, 1).fill_(1);
  at::Tensor use_x = (comp(u, 0).abs() < 0.6).unsqueeze(-1);
  return safe_normalize(cross3(u, at::where(use_x, ex, ey)));
}

}  // namespace

at::Tensor quat_identity(at::IntArrayRef batch, at::TensorOptions opts) {
  std::vector<int64_t> shape(batch.begin(), batch.end());
  shape.push_back(4);
  at::Tensor q = at::zeros(shape, opts);  // [..., 4]
  q.select(-1, 0).fill_(1);
  return q;
}

at::Tensor quat_normalize(const at::Tensor& q) {
  check_last(q, 4, "quat_normalize", "quaternions");
  return safe_normalize(q);
}

at::Tensor quat_conjugate(const at::Tensor& q) {
  check_last(q, 4, "quat_conjugate", "quaternions");
  return make_quat(quat_w(q), -quat_xyz(q));
}

at::Tensor quat_multiply(const at::Tensor& a, const at::Tensor& b) {
  check_last(a, 4, "quat_multiply", "quaternions a");
  check_last(b, 4, "quat_multiply", "quaternions b");
  at::Tensor aw = comp(a, 0), ax = comp(a, 1), ay = comp(a, 2), az = comp(a, 3);
  at::Tensor bw = comp(b, 0), bx = comp(b, 1), by = comp(b, 2), bz = comp(b, 3);
  return at::stack({aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                    aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw},
                   -1);
}

at::Tensor quat_rotate(const at::Tensor& q, const at::Tensor& v) {
  check_last(q, 4, "quat_rotate", "quaternions");
  check_last(v, 3, "quat_rotate", "vectors");
  // v' = v + 2w (u x v) + 2 u x (u x v), u = vector part of the unit quaternion.
  at::Tensor u = quat_xyz(q);
  at::Tensor uv = cross3(u, v);
  return v + 2 * quat_w(q).unsqueeze(-1) * uv + 2 * cross3(u, uv);
}

at::Tensor quat_between(const at::Tensor& u, const at::Tensor& v) {
  check_last(u, 3, "quat_between", "vectors u");
  check_last(v, 3, "quat_between", "vectors v");
  // Double precision keeps the half-way vector accurate close to the antiparallel case.
  at::Tensor ud = u.to(at::kDouble), vd = v.to(at::kDouble);
  at::Tensor un = safe_normalize(ud), vn = safe_normalize(vd);
  at::Tensor half = un + vn;             // [..., 3]
  at::Tensor half_len = vec_norm(half);  // [..., 1]
  at::Tensor h = half / half_len.clamp_min(1e-300);
  // q = (u.h, u x h): rotation by twice the angle between u and the bisector h.
  at::Tensor q_half = make_quat(dot3(un, h), cross3(un, h));  // [..., 4]
  at::Tensor q_flip = make_quat(at::zeros_like(comp(un, 0)), any_perpendicular(un));
  at::Tensor q = at::where(half_len < 1e-9, q_flip, q_half);
  at::Tensor degenerate = (vec_norm(ud) < 1e-12) | (vec_norm(vd) < 1e-12);
  at::Tensor ident = at::zeros_like(q);
  ident.select(-1, 0).fill_(1);
  q = at::where(degenerate, ident, q);
  return safe_normalize(q).to(at::promote_types(u.scalar_type(), v.scalar_type()));
}

at::Tensor quat_slerp(const at::Tensor& a, const at::Tensor& b, const at::Tensor& t) {
  check_last(a, 4, "quat_slerp", "quaternions a");
  check_last(b, 4, "quat_slerp", "quaternions b");
  at::Tensor an = safe_normalize(a), bn = safe_normalize(b);
  at::Tensor d = dot3(an, bn).unsqueeze(-1);  // [..., 1]
  bn = at::where(d < 0, -bn, bn);             // shorter arc
  d = d.abs().clamp_max(1.0);
  at::Tensor tt = t.to(an.scalar_type()).unsqueeze(-1);  // [..., 1]
  at::Tensor theta = at::acos(d);
  at::Tensor sin_theta = at::sin(theta);
  at::Tensor close = d > 0.9995;
  at::Tensor safe_sin = at::where(close, at::ones_like(sin_theta), sin_theta);
  at::Tensor wa = at::where(close, 1 - tt, at::sin((1 - tt) * theta) / safe_sin);
  at::Tensor wb = at::where(close, tt, at::sin(tt * theta) / safe_sin);
  return safe_normalize(wa * an + wb * bn);
}

at::Tensor quat_continuous(const at::Tensor& q, int64_t dim) {
  check_last(q, 4, "quat_continuous", "quaternions");
  const int64_t nd = q.dim();
  const int64_t d = dim < 0 ? dim + nd : dim;
  if (d < 0 || d >= nd - 1) {
    throw InvalidArgument("quat_continuous: expected dim in [" + std::to_string(-nd) + ", " +
                          std::to_string(nd - 2) + "] excluding the quaternion dim, got " +
                          std::to_string(dim) + " for shape " + shape_str(q));
  }
  const int64_t n = q.size(d);
  if (n < 2) return q.clone();
  at::Tensor dots = (q.narrow(d, 1, n - 1) * q.narrow(d, 0, n - 1)).sum(-1, true);
  at::Tensor flips = at::where(dots < 0, -at::ones_like(dots), at::ones_like(dots));
  // Flipping element i flips its dot with element i+1, so the signs accumulate.
  at::Tensor signs = at::cat({at::ones_like(q.narrow(d, 0, 1).narrow(-1, 0, 1)), flips}, d);
  return q * at::cumprod(signs, d);
}

at::Tensor quat_to_matrix(const at::Tensor& q) {
  check_last(q, 4, "quat_to_matrix", "quaternions");
  at::Tensor qn = safe_normalize(q);
  at::Tensor w = comp(qn, 0), x = comp(qn, 1), y = comp(qn, 2), z = comp(qn, 3);
  at::Tensor r0 =
      at::stack({1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)}, -1);
  at::Tensor r1 =
      at::stack({2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)}, -1);
  at::Tensor r2 =
      at::stack({2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}, -1);
  return at::stack({r0, r1, r2}, -2);  // [..., 3, 3], rows
}

at::Tensor matrix_to_quat(const at::Tensor& m) {
  check_matrix(m, "matrix_to_quat");
  auto e = [&](int i, int j) { return m.select(-2, i).select(-1, j); };
  at::Tensor m00 = e(0, 0), m11 = e(1, 1), m22 = e(2, 2);
  // Each candidate row equals 4 q_k * (w, x, y, z) for k = w, x, y, z; the one with the largest
  // 4 q_k^2 (its own k-th entry) is well conditioned, also at 180 degrees.
  at::Tensor rw =
      at::stack({1 + m00 + m11 + m22, e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1)}, -1);
  at::Tensor rx =
      at::stack({e(2, 1) - e(1, 2), 1 + m00 - m11 - m22, e(1, 0) + e(0, 1), e(0, 2) + e(2, 0)}, -1);
  at::Tensor ry =
      at::stack({e(0, 2) - e(2, 0), e(1, 0) + e(0, 1), 1 - m00 + m11 - m22, e(1, 2) + e(2, 1)}, -1);
  at::Tensor rz =
      at::stack({e(1, 0) - e(0, 1), e(0, 2) + e(2, 0), e(1, 2) + e(2, 1), 1 - m00 - m11 + m22}, -1);
  at::Tensor cands = at::stack({rw, rx, ry, rz}, -2);  // [..., 4, 4]
  at::Tensor diag = at::stack({comp(rw, 0), comp(rx, 1), comp(ry, 2), comp(rz, 3)}, -1);
  at::Tensor idx = diag.argmax(-1, true);  // [..., 1]
  std::vector<int64_t> shape = idx.sizes().vec();
  shape.push_back(4);
  at::Tensor picked = cands.gather(-2, idx.unsqueeze(-1).expand(shape)).squeeze(-2);  // [..., 4]
  return quat_positive_w(safe_normalize(picked));
}

at::Tensor axis_angle_to_quat(const at::Tensor& aa) {
  check_last(aa, 3, "axis_angle_to_quat", "axis-angle vectors");
  at::Tensor theta = vec_norm(aa);  // [..., 1]
  at::Tensor small = theta < 1e-3;
  at::Tensor safe_theta = at::where(small, at::ones_like(theta), theta);
  at::Tensor t2 = theta * theta;
  // sin(theta / 2) / theta, with its Taylor series near zero.
  at::Tensor scale =
      at::where(small, 0.5 - t2 / 48 + t2 * t2 / 3840, at::sin(safe_theta / 2) / safe_theta);
  return make_quat(at::cos(theta / 2).squeeze(-1), aa * scale);
}

at::Tensor quat_to_axis_angle(const at::Tensor& q) {
  check_last(q, 4, "quat_to_axis_angle", "quaternions");
  at::Tensor qn = quat_positive_w(safe_normalize(q));
  at::Tensor xyz = quat_xyz(qn);
  at::Tensor w = quat_w(qn).unsqueeze(-1);  // [..., 1]
  at::Tensor s = vec_norm(xyz);             // [..., 1], sin(angle / 2)
  at::Tensor angle = 2 * at::atan2(s, w);
  at::Tensor small = s < 1e-3;
  at::Tensor safe_s = at::where(small, at::ones_like(s), s);
  at::Tensor safe_w = w.clamp_min(0.5);  // w ~ 1 wherever s is small
  at::Tensor r2 = (s / safe_w) * (s / safe_w);
  // angle / s = 2 atan(s / w) / s, with its series near s = 0.
  at::Tensor scale = at::where(small, (2 / safe_w) * (1 - r2 / 3), angle / safe_s);
  return xyz * scale;
}

at::Tensor axis_angle_to_matrix(const at::Tensor& aa) {
  check_last(aa, 3, "axis_angle_to_matrix", "axis-angle vectors");
  return quat_to_matrix(axis_angle_to_quat(aa));
}

at::Tensor matrix_to_axis_angle(const at::Tensor& m) {
  check_matrix(m, "matrix_to_axis_angle");
  return quat_to_axis_angle(matrix_to_quat(m));
}

at::Tensor matrix_to_rot6d(const at::Tensor& m) {
  check_matrix(m, "matrix_to_rot6d");
  return at::cat({m.select(-1, 0), m.select(-1, 1)}, -1);  // [..., 6] = columns 0 and 1
}

at::Tensor rot6d_to_matrix(const at::Tensor& r6) {
  check_last(r6, 6, "rot6d_to_matrix", "6D rotations");
  at::Tensor a = r6.narrow(-1, 0, 3), b = r6.narrow(-1, 3, 3);
  at::Tensor c0 = safe_normalize(a);
  at::Tensor c1 = safe_normalize(b - dot3(c0, b).unsqueeze(-1) * c0);
  at::Tensor c2 = cross3(c0, c1);
  return at::stack({c0, c1, c2}, -1);  // [..., 3, 3], columns c0 c1 c2
}

at::Tensor quat_to_rot6d(const at::Tensor& q) {
  check_last(q, 4, "quat_to_rot6d", "quaternions");
  return matrix_to_rot6d(quat_to_matrix(q));
}

at::Tensor rot6d_to_quat(const at::Tensor& r6) {
  check_last(r6, 6, "rot6d_to_quat", "6D rotations");
  return matrix_to_quat(rot6d_to_matrix(r6));
}

at::Tensor quat_from_yaw(const at::Tensor& angle) {
  at::Tensor half = angle / 2;
  at::Tensor zero = at::zeros_like(half);
  return at::stack({at::cos(half), zero, at::sin(half), zero}, -1);
}

}  // namespace hitmm
