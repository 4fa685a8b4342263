#include "hitmm/motion/interaction.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"
#include "hitmm/core/utf8.h"

namespace hitmm {

int64_t Interaction::n_frames() const { return joints.defined() && joints.dim() > 1 ? joints.size(1) : 0; }

namespace {

constexpr double min_quaternion_norm = 1e-6;

void check_utf8(const std::string& text, const std::string& field) {
  const std::size_t bad = first_invalid_utf8(text);
  if (bad != std::string::npos) {
    throw InvalidArgument(field + ": invalid UTF-8 at byte " + std::to_string(bad) + "; UTF-8 is required");
  }
}

}  // namespace

void Interaction::validate() const {
  expect_shape(joints, {n_persons, -1, n_joints, 3}, "joints");
  const int64_t T = joints.size(1);
  if (T < 1) throw InvalidArgument("joints must hold at least one frame");
  expect_shape(rotations, {n_persons, T, n_joints, 4}, "rotations");
  expect_shape(contacts, {n_persons, T, 4}, "contacts");
  for (auto* t : {&joints, &rotations, &contacts}) {
    if (t->scalar_type() != at::kFloat) throw InvalidArgument("Interaction tensors must be float32");
  }
  expect_finite(joints, "joints");
  expect_finite(rotations, "rotations");
  expect_finite(contacts, "contacts");
  if (!(fps > 0 && fps <= 1000)) {
    throw InvalidArgument("fps=" + std::to_string(fps) + " is not allowed: it must be in (0, 1000]");
  }
  const at::Tensor zero = rotations.norm(2, -1) < min_quaternion_norm;  // [P, T, 22]
  if (zero.any().item<bool>()) {
    const at::Tensor at = zero.nonzero()[0];
    throw InvalidArgument("rotations: person " + std::to_string(at[0].item<int64_t>()) + ", frame " +
                          std::to_string(at[1].item<int64_t>()) + ", joint " + std::to_string(at[2].item<int64_t>()) +
                          " is a zero quaternion; every rotation must have a length of at least 1e-6");
  }
  if (seed < -1) {
    throw InvalidArgument("seed = " + std::to_string(seed) + " is not allowed: -1 (not generated) or [0, 2^63-1]");
  }
  check_utf8(text, "text");
  check_utf8(reading, "reading");
  for (size_t i = 0; i < segments.size(); ++i) check_utf8(segments[i].text, "segments[" + std::to_string(i) + "].text");
}

at::Tensor Interaction::offsets(int person) const {
  if (person < 0 || person >= n_persons) {
    throw InvalidArgument("person=" + std::to_string(person) + " is not allowed: use 0 or 1");
  }
  return offsets_from_positions(joints[person]);
}

Interaction Interaction::from_joints(const at::Tensor& joints, std::string text, int64_t seed,
                                     double fps) {
  expect_shape(joints, {n_persons, -1, n_joints, 3}, "joints");
  if (joints.size(1) < 2) throw InvalidArgument("joints must hold at least 2 frames");
  expect_finite(joints, "joints");
  std::vector<at::Tensor> rotations;
  for (int p = 0; p < n_persons; ++p) {
    auto positions = joints[p].to(at::kFloat);                          // [T, 22, 3]
    rotations.push_back(rotations_from_positions(positions, offsets_from_positions(positions)));
  }
  return from_motion(joints, at::stack(rotations), std::move(text), seed, fps);
}

Interaction Interaction::from_motion(const at::Tensor& joints, const at::Tensor& rotations, std::string text,
                                     int64_t seed, double fps) {
  expect_shape(joints, {n_persons, -1, n_joints, 3}, "joints");
  if (joints.size(1) < 2) throw InvalidArgument("joints must hold at least 2 frames");
  expect_shape(rotations, {n_persons, joints.size(1), n_joints, 4}, "rotations");
  expect_finite(joints, "joints");
  Interaction out;
  out.joints = joints.to(at::kFloat).contiguous();
  out.rotations = rotations.to(at::kFloat).contiguous();               // [2, T, 22, 4]
  std::vector<at::Tensor> contacts;
  for (int p = 0; p < n_persons; ++p) {
    auto c = foot_contacts(out.joints[p]);                              // [T-1, 4]
    contacts.push_back(at::cat({c, c.slice(0, -1)}, 0));                // [T, 4]
  }
  out.contacts = at::stack(contacts).contiguous();                    // [2, T, 4]
  out.fps = fps;
  out.text = std::move(text);
  out.seed = seed;
  out.validate();
  return out;
}

}  // namespace hitmm
