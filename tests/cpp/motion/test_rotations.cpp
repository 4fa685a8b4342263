#include <ATen/ATen.h>
#include <gtest/gtest.h>

#include <cmath>

#include "hitmm/core/errors.h"
#include "hitmm/motion/rotations.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

at::Tensor random_quats(at::IntArrayRef batch) {
  std::vector<int64_t> shape(batch.begin(), batch.end());
  shape.push_back(4);
  return hitmm::quat_normalize(at::randn(shape, at::kDouble));
}

at::Tensor unit(const at::Tensor& v) { return v / at::linalg_vector_norm(v, 2, {-1}, true); }

// Angle (radians) of the rotation taking a to b, for quaternions [..., 4] -> [...].
at::Tensor quat_angle(const at::Tensor& a, const at::Tensor& b) {
  at::Tensor r = hitmm::quat_multiply(hitmm::quat_conjugate(a), b);
  return 2 * at::atan2(at::linalg_vector_norm(r.narrow(-1, 1, 3), 2, {-1}), r.select(-1, 0).abs());
}

double max_abs(const at::Tensor& t) { return t.abs().max().item<double>(); }

// Same rotation up to the sign of the quaternion.
double quat_distance(const at::Tensor& a, const at::Tensor& b) {
  return at::minimum((a - b).abs().amax(-1), (a + b).abs().amax(-1)).max().item<double>();
}

}  // namespace

TEST(Rotations, IdentityAndHamiltonProduct) {
  at::Tensor id = hitmm::quat_identity({2, 3}, at::kDouble);
  ASSERT_EQ(id.sizes(), (std::vector<int64_t>{2, 3, 4}));
  EXPECT_EQ(id.scalar_type(), at::kDouble);
  EXPECT_DOUBLE_EQ(id.select(-1, 0).min().item<double>(), 1.0);
  at::Tensor i = at::tensor({0.0, 1.0, 0.0, 0.0});
  at::Tensor j = at::tensor({0.0, 0.0, 1.0, 0.0});
  at::Tensor k = at::tensor({0.0, 0.0, 0.0, 1.0});
  EXPECT_LT(max_abs(hitmm::quat_multiply(i, j) - k), 1e-12);  // i j = k
  EXPECT_LT(max_abs(hitmm::quat_multiply(j, i) + k), 1e-12);  // j i = -k
}

TEST(Rotations, MultiplyComposesRotations) {
  at::manual_seed(1);
  at::Tensor a = random_quats({50}), b = random_quats({50});
  at::Tensor v = at::randn({50, 3}, at::kDouble);
  at::Tensor lhs = hitmm::quat_rotate(hitmm::quat_multiply(a, b), v);
  at::Tensor rhs = hitmm::quat_rotate(a, hitmm::quat_rotate(b, v));
  EXPECT_LT(max_abs(lhs - rhs), 1e-12);
  at::Tensor m = at::matmul(hitmm::quat_to_matrix(a), hitmm::quat_to_matrix(b));
  EXPECT_LT(max_abs(m - hitmm::quat_to_matrix(hitmm::quat_multiply(a, b))), 1e-12);
}

TEST(Rotations, QuatMatrixRoundTrip) {
  at::manual_seed(2);
  at::Tensor q = random_quats({200});
  at::Tensor m = hitmm::quat_to_matrix(q);  // [200, 3, 3]
  at::Tensor eye = at::eye(3, at::kDouble).expand({200, 3, 3});
  EXPECT_LT(max_abs(at::matmul(m, m.transpose(-1, -2)) - eye), 1e-12);
  EXPECT_LT(max_abs(at::linalg_det(m) - 1), 1e-12);
  at::Tensor v = at::randn({200, 3}, at::kDouble);
  at::Tensor mv = at::matmul(m, v.unsqueeze(-1)).squeeze(-1);
  EXPECT_LT(max_abs(mv - hitmm::quat_rotate(q, v)), 1e-12);
  EXPECT_LT(quat_distance(hitmm::matrix_to_quat(m), q), 1e-10);
  EXPECT_GE(hitmm::matrix_to_quat(m).select(-1, 0).min().item<double>(), 0.0);
}

TEST(Rotations, MatrixToQuatAt180Degrees) {
  at::manual_seed(3);
  at::Tensor axes = unit(at::cat({at::eye(3, at::kDouble), at::randn({20, 3}, at::kDouble)}));
  at::Tensor q = at::cat({at::zeros({23, 1}, at::kDouble), axes}, -1);  // angle pi
  at::Tensor back = hitmm::matrix_to_quat(hitmm::quat_to_matrix(q));
  EXPECT_LT(quat_distance(back, q), 1e-10);
  // Just short of 180 degrees.
  at::Tensor near = hitmm::axis_angle_to_quat(axes * (kPi - 1e-6));
  EXPECT_LT(quat_distance(hitmm::matrix_to_quat(hitmm::quat_to_matrix(near)), near), 1e-9);
}

TEST(Rotations, QuatAxisAngleRoundTrip) {
  at::manual_seed(4);
  at::Tensor axes = unit(at::randn({100, 3}, at::kDouble));
  at::Tensor angles = at::rand({100, 1}, at::kDouble) * (kPi - 0.01);
  at::Tensor aa = axes * angles;
  at::Tensor q = hitmm::axis_angle_to_quat(aa);
  EXPECT_LT(max_abs(at::linalg_vector_norm(q, 2, {-1}) - 1), 1e-12);
  EXPECT_LT(max_abs(hitmm::quat_to_axis_angle(q) - aa), 1e-10);
  EXPECT_LT(max_abs(hitmm::quat_to_axis_angle(-q) - aa), 1e-10);  // sign does not matter
  // Rotating about the axis leaves the axis fixed, and by the right angle.
  EXPECT_LT(max_abs(hitmm::quat_rotate(q, axes) - axes), 1e-12);
  at::Tensor m = hitmm::axis_angle_to_matrix(aa);
  at::Tensor trace = m.diagonal(0, -2, -1).sum(-1);
  EXPECT_LT(max_abs(trace - (1 + 2 * at::cos(angles.squeeze(-1)))), 1e-12);
  EXPECT_LT(max_abs(hitmm::matrix_to_axis_angle(m) - aa), 1e-9);
}

TEST(Rotations, AxisAngleSmallAngles) {
  at::Tensor aa =
      at::tensor({0.0, 0.0, 0.0, 1e-9, 0.0, 0.0, 0.0, 1e-5, 2e-5, 3e-4, -2e-4, 1e-4}, at::kDouble)
          .reshape({4, 3});
  at::Tensor q = hitmm::axis_angle_to_quat(aa);
  ASSERT_FALSE(at::isnan(q).any().item<bool>());
  EXPECT_LT(max_abs(q.narrow(-1, 1, 3) - aa / 2), 1e-12);
  EXPECT_LT(max_abs(hitmm::quat_to_axis_angle(q) - aa), 1e-14);
  at::Tensor qf = hitmm::axis_angle_to_quat(aa.to(at::kFloat));
  EXPECT_EQ(qf.scalar_type(), at::kFloat);
  EXPECT_FALSE(at::isnan(hitmm::quat_to_axis_angle(qf)).any().item<bool>());
}

TEST(Rotations, Rot6dLayoutHoldsFirstTwoColumns) {
  EXPECT_STREQ(hitmm::kRot6dLayout, "columns: [R00 R10 R20 R01 R11 R21]");
  at::Tensor m = at::arange(9, at::kDouble).reshape({3, 3});  // m[i][j] = 3 i + j
  at::Tensor r6 = hitmm::matrix_to_rot6d(m);
  at::Tensor expected = at::tensor({0.0, 3.0, 6.0, 1.0, 4.0, 7.0}, at::kDouble);
  EXPECT_LT(max_abs(r6 - expected), 1e-15);
  // A rotation about Z by 90 degrees: columns (0, 1, 0) and (-1, 0, 0).
  at::Tensor qz = hitmm::axis_angle_to_quat(at::tensor({0.0, 0.0, kPi / 2}, at::kDouble));
  at::Tensor rz = hitmm::quat_to_rot6d(qz);
  EXPECT_LT(max_abs(rz - at::tensor({0.0, 1.0, 0.0, -1.0, 0.0, 0.0}, at::kDouble)), 1e-12);
}

TEST(Rotations, Rot6dRoundTrips) {
  at::manual_seed(5);
  at::Tensor m = hitmm::quat_to_matrix(random_quats({100}));
  at::Tensor r6 = hitmm::matrix_to_rot6d(m);
  ASSERT_EQ(r6.sizes(), (std::vector<int64_t>{100, 6}));
  EXPECT_LT(max_abs(hitmm::rot6d_to_matrix(r6) - m), 1e-12);
  EXPECT_LT(max_abs(hitmm::matrix_to_rot6d(hitmm::rot6d_to_matrix(r6)) - r6), 1e-12);
  at::Tensor q = random_quats({100});
  EXPECT_LT(quat_distance(hitmm::rot6d_to_quat(hitmm::quat_to_rot6d(q)), q), 1e-10);
}

TEST(Rotations, Rot6dGramSchmidtOnArbitraryInput) {
  at::manual_seed(6);
  at::Tensor r6 = at::randn({100, 6}, at::kDouble) * 3;
  at::Tensor m = hitmm::rot6d_to_matrix(r6);
  at::Tensor eye = at::eye(3, at::kDouble).expand({100, 3, 3});
  EXPECT_LT(max_abs(at::matmul(m.transpose(-1, -2), m) - eye), 1e-12);
  EXPECT_LT(max_abs(at::linalg_det(m) - 1), 1e-12);
  // Column 0 is the normalised first vector; column 1 lies in the plane of the two vectors,
  // on the side of the second.
  at::Tensor a = r6.narrow(-1, 0, 3), b = r6.narrow(-1, 3, 3);
  EXPECT_LT(max_abs(m.select(-1, 0) - unit(a)), 1e-12);
  at::Tensor c1 = m.select(-1, 1);
  at::Tensor n = at::linalg_cross(a, b);
  EXPECT_LT(max_abs((c1 * n).sum(-1)), 1e-9);
  EXPECT_GT((c1 * b).sum(-1).min().item<double>(), 0.0);
}

TEST(Rotations, QuatBetweenRandomVectors) {
  at::manual_seed(7);
  at::Tensor u = at::randn({500, 3}, at::kDouble) * 2;
  at::Tensor v = at::randn({500, 3}, at::kDouble) * 0.5;
  at::Tensor q = hitmm::quat_between(u, v);
  EXPECT_LT(max_abs(at::linalg_vector_norm(q, 2, {-1}) - 1), 1e-12);
  EXPECT_LT(max_abs(hitmm::quat_rotate(q, unit(u)) - unit(v)), 1e-10);
  // Shortest arc: the angle is the angle between the vectors.
  at::Tensor angle = quat_angle(hitmm::quat_identity({500}, at::kDouble), q);
  at::Tensor between = at::acos((unit(u) * unit(v)).sum(-1).clamp(-1, 1));
  EXPECT_LT(max_abs(angle - between), 1e-7);
  // Float input gives float output, still accurate.
  at::Tensor qf = hitmm::quat_between(u.to(at::kFloat), v.to(at::kFloat));
  EXPECT_EQ(qf.scalar_type(), at::kFloat);
  EXPECT_LT(max_abs(hitmm::quat_rotate(qf.to(at::kDouble), unit(u)) - unit(v)), 1e-5);
}

TEST(Rotations, QuatBetweenParallelAndAntiparallel) {
  at::manual_seed(8);
  at::Tensor u = unit(at::cat(
      {at::eye(3, at::kDouble), -at::eye(3, at::kDouble), at::randn({30, 3}, at::kDouble)}));
  at::Tensor same = hitmm::quat_between(u, u * 3);
  EXPECT_LT(quat_distance(same, hitmm::quat_identity({36}, at::kDouble)), 1e-12);
  at::Tensor flip = hitmm::quat_between(u, -u);
  ASSERT_FALSE(at::isnan(flip).any().item<bool>());
  EXPECT_LT(max_abs(at::linalg_vector_norm(flip, 2, {-1}) - 1), 1e-12);
  EXPECT_LT(max_abs(hitmm::quat_rotate(flip, u) + u), 1e-12);
  // Nearly antiparallel, in float.
  at::Tensor uf = u.to(at::kFloat);
  at::Tensor vf = -uf + 1e-4f * at::randn({36, 3}, at::kFloat);
  at::Tensor qf = hitmm::quat_between(uf, vf);
  EXPECT_LT(max_abs(hitmm::quat_rotate(qf, uf) - unit(vf)), 1e-5);
  // Zero vectors give the identity rather than NaN.
  at::Tensor z = hitmm::quat_between(at::zeros({3}), at::ones({3}));
  EXPECT_LT(max_abs(z - hitmm::quat_identity({})), 1e-7);
}

TEST(Rotations, SlerpEndpointsMidpointAndShorterArc) {
  at::manual_seed(9);
  at::Tensor a = random_quats({100}), b = random_quats({100});
  auto t = [](double x) { return at::full({100}, x, at::kDouble); };
  EXPECT_LT(quat_distance(hitmm::quat_slerp(a, b, t(0.0)), a), 1e-10);
  EXPECT_LT(quat_distance(hitmm::quat_slerp(a, b, t(1.0)), b), 1e-10);
  at::Tensor mid = hitmm::quat_slerp(a, b, t(0.5));
  at::Tensor total = quat_angle(a, b);  // shorter arc angle, in [0, pi]
  EXPECT_LT(max_abs(quat_angle(a, mid) - total / 2), 1e-9);
  EXPECT_LT(max_abs(quat_angle(mid, b) - total / 2), 1e-9);
  // The antipodal representation of b gives the same path.
  EXPECT_LT(quat_distance(hitmm::quat_slerp(a, -b, t(0.3)), hitmm::quat_slerp(a, b, t(0.3))),
            1e-10);
  // t broadcasts as a scalar; nearly identical endpoints do not give NaN.
  at::Tensor b_close = hitmm::quat_normalize(a + 1e-9);
  at::Tensor m2 = hitmm::quat_slerp(a, b_close, at::scalar_tensor(0.5, at::kDouble));
  ASSERT_EQ(m2.sizes(), a.sizes());
  EXPECT_FALSE(at::isnan(m2).any().item<bool>());
  EXPECT_LT(quat_distance(m2, a), 1e-8);
}

TEST(Rotations, SlerpFollowsConstantAngularSpeed) {
  at::Tensor a = hitmm::quat_identity({}, at::kDouble);
  at::Tensor b = hitmm::axis_angle_to_quat(at::tensor({0.0, 2.0, 0.0}, at::kDouble));
  at::Tensor ts = at::linspace(0, 1, 11, at::kDouble);
  at::Tensor path = hitmm::quat_slerp(a.expand({11, 4}), b.expand({11, 4}), ts);
  at::Tensor aa = hitmm::quat_to_axis_angle(path);
  EXPECT_LT(max_abs(aa.select(-1, 1) - 2 * ts), 1e-12);
}

TEST(Rotations, QuatContinuousRemovesSignFlips) {
  at::manual_seed(10);
  // A smooth path [3, 40, 4] with random sign flips along dim 1.
  at::Tensor angles = at::linspace(0, 6, 40, at::kDouble).unsqueeze(-1);
  at::Tensor axes = unit(at::randn({3, 1, 3}, at::kDouble));
  at::Tensor smooth = hitmm::axis_angle_to_quat(axes * angles);                 // [3, 40, 4]
  smooth = at::where(smooth.select(-1, 0).unsqueeze(-1) < 0, -smooth, smooth);  // w >= 0
  at::Tensor signs = (at::rand({3, 40, 1}, at::kDouble) < 0.5).to(at::kDouble) * 2 - 1;
  at::Tensor noisy = smooth * signs;
  at::Tensor fixed = hitmm::quat_continuous(noisy, 1);
  ASSERT_EQ(fixed.sizes(), noisy.sizes());
  at::Tensor dots = (fixed.narrow(1, 1, 39) * fixed.narrow(1, 0, 39)).sum(-1);
  EXPECT_GE(dots.min().item<double>(), 0.0);
  EXPECT_LT(quat_distance(fixed, noisy), 1e-15);                       // only signs change
  EXPECT_LT(max_abs(fixed.select(1, 0) - noisy.select(1, 0)), 1e-15);  // the first is kept
  EXPECT_LT(max_abs(hitmm::quat_continuous(noisy, -2) - fixed), 1e-15);
  EXPECT_THROW(hitmm::quat_continuous(noisy, 2), hitmm::InvalidArgument);
}

TEST(Rotations, QuatFromYaw) {
  at::Tensor q = hitmm::quat_from_yaw(at::tensor({kPi / 2, 0.0}, at::kDouble));
  ASSERT_EQ(q.sizes(), (std::vector<int64_t>{2, 4}));
  at::Tensor z = at::tensor({0.0, 0.0, 1.0}, at::kDouble);
  EXPECT_LT(
      max_abs(hitmm::quat_rotate(q.select(0, 0), z) - at::tensor({1.0, 0.0, 0.0}, at::kDouble)),
      1e-12);
  EXPECT_LT(max_abs(q.select(0, 1) - hitmm::quat_identity({}, at::kDouble)), 1e-15);
}

TEST(Rotations, BatchedShapesMatchFlatComputation) {
  at::manual_seed(11);
  at::Tensor q = random_quats({2, 5, 22}).to(at::kFloat);  // [2, 5, 22, 4]
  at::Tensor flat = q.reshape({-1, 4});
  std::vector<int64_t> b{2, 5, 22};
  auto with = [&](std::vector<int64_t> tail) {
    std::vector<int64_t> s = b;
    s.insert(s.end(), tail.begin(), tail.end());
    return s;
  };
  at::Tensor m = hitmm::quat_to_matrix(q);
  ASSERT_EQ(m.sizes(), with({3, 3}));
  EXPECT_EQ(m.scalar_type(), at::kFloat);
  EXPECT_LT(max_abs(m.reshape({-1, 3, 3}) - hitmm::quat_to_matrix(flat)), 1e-7);
  ASSERT_EQ(hitmm::matrix_to_quat(m).sizes(), with({4}));
  ASSERT_EQ(hitmm::quat_to_axis_angle(q).sizes(), with({3}));
  ASSERT_EQ(hitmm::axis_angle_to_matrix(hitmm::quat_to_axis_angle(q)).sizes(), with({3, 3}));
  ASSERT_EQ(hitmm::matrix_to_axis_angle(m).sizes(), with({3}));
  ASSERT_EQ(hitmm::quat_to_rot6d(q).sizes(), with({6}));
  ASSERT_EQ(hitmm::rot6d_to_quat(hitmm::quat_to_rot6d(q)).sizes(), with({4}));
  EXPECT_LT(quat_distance(hitmm::rot6d_to_quat(hitmm::quat_to_rot6d(q)), q), 1e-5);
  ASSERT_EQ(hitmm::quat_multiply(q, q).sizes(), with({4}));
  ASSERT_EQ(hitmm::quat_rotate(q, at::ones({3})).sizes(), with({3}));
  ASSERT_EQ(hitmm::quat_between(at::ones({22, 3}), at::randn(with({3}))).sizes(), with({4}));
  ASSERT_EQ(hitmm::quat_slerp(q, q.flip(0), at::rand({2, 5, 22})).sizes(), with({4}));
  ASSERT_EQ(hitmm::quat_continuous(q, 1).sizes(), with({4}));
  EXPECT_LT(max_abs(hitmm::matrix_to_quat(m).reshape({-1, 4}) -
                    hitmm::matrix_to_quat(m.reshape({-1, 3, 3}))),
            1e-7);
}

TEST(Rotations, WrongShapesThrowInvalidArgument) {
  EXPECT_THROW(hitmm::quat_to_matrix(at::zeros({5, 3})), hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::matrix_to_quat(at::zeros({5, 3, 4})), hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::rot6d_to_matrix(at::zeros({5, 4})), hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::quat_between(at::zeros({5, 2}), at::zeros({5, 3})), hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::axis_angle_to_quat(at::zeros({4})), hitmm::InvalidArgument);
  try {
    hitmm::quat_rotate(at::zeros({2, 4}), at::zeros({2, 2}));
    FAIL() << "expected InvalidArgument";
  } catch (const hitmm::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("[2, 2]"), std::string::npos) << e.what();
  }
}
