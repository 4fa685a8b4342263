// Rotation conversions on tensors. Every function works on any leading batch shape [...] and
// keeps dtype and device. Conventions, fixed here for the whole project:
//   quaternion  [..., 4]   (w, x, y, z), unit, Hamilton product, rotates v as q v q*
//   axis-angle  [..., 3]   axis * angle (radians)
//   matrix      [..., 3, 3] R, acting on column vectors: v' = R v
//   6D          [..., 6]   kRot6dLayout: the first two COLUMNS of R, [R00 R10 R20 R01 R11 R21]
//                          (HumanML3D / InterGen "cont6d" layout); back via Gram-Schmidt.
#pragma once
#include <ATen/core/Tensor.h>

namespace hitmm {

constexpr const char* kRot6dLayout = "columns: [R00 R10 R20 R01 R11 R21]";

at::Tensor quat_identity(at::IntArrayRef batch, at::TensorOptions opts = {});  // [..., 4]
at::Tensor quat_normalize(const at::Tensor& q);
at::Tensor quat_conjugate(const at::Tensor& q);
at::Tensor quat_multiply(const at::Tensor& a, const at::Tensor& b);            // a * b
at::Tensor quat_rotate(const at::Tensor& q, const at::Tensor& v);              // [...,4],[...,3]
// Shortest-arc rotation taking direction u to direction v (need not be unit) [..., 4].
at::Tensor quat_between(const at::Tensor& u, const at::Tensor& v);
// Spherical interpolation along the shorter arc; t broadcastable to [...] (0 -> a, 1 -> b).
at::Tensor quat_slerp(const at::Tensor& a, const at::Tensor& b, const at::Tensor& t);
// Flips signs along dim so that consecutive quaternions have a non-negative dot product.
at::Tensor quat_continuous(const at::Tensor& q, int64_t dim);

at::Tensor quat_to_matrix(const at::Tensor& q);
at::Tensor matrix_to_quat(const at::Tensor& m);
at::Tensor axis_angle_to_quat(const at::Tensor& aa);
at::Tensor quat_to_axis_angle(const at::Tensor& q);
at::Tensor axis_angle_to_matrix(const at::Tensor& aa);
at::Tensor matrix_to_axis_angle(const at::Tensor& m);
at::Tensor matrix_to_rot6d(const at::Tensor& m);
at::Tensor rot6d_to_matrix(const at::Tensor& r6);
at::Tensor quat_to_rot6d(const at::Tensor& q);
at::Tensor rot6d_to_quat(const at::Tensor& r6);

// Rotation about +Y by angle (radians) [...] -> [..., 4].
at::Tensor quat_from_yaw(const at::Tensor& angle);

}  // namespace hitmm
