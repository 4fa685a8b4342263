#include "hitmm/data/interhuman_files.h"

#include <filesystem>
#include <sstream>

#include <ATen/ATen.h>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/npy.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace fs = std::filesystem;

namespace {

std::string person_path(const std::string& root, int person, const std::string& id) {
  return (fs::path(root) / "motions_processed" / ("person" + std::to_string(person + 1)) /
          (id + ".npy")).string();
}

std::string annots_path(const std::string& root, const std::string& id) {
  return (fs::path(root) / "annots" / (id + ".txt")).string();
}

void make_parent_dirs(const std::string& path) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) throw IoError(path + ": cannot create its directory (" + ec.message() + ")");
}

}  // namespace

RawPerson read_interhuman_person(const std::string& path, bool recover_root) {
  auto raw = read_npy(path);
  if (raw.dim() != 2 || raw.size(1) < interhuman_raw_min_columns || raw.size(0) < 2) {
    throw FormatError(path + ": an InterHuman person file must be [T >= 2, >= 312], found " +
                      shape_string(raw));
  }
  expect_finite(raw, path);
  const int64_t T = raw.size(0);
  RawPerson out;
  out.positions = zup_to_yup(raw.slice(1, 0, 66).reshape({T, n_joints, 3})).contiguous();
  auto r6 = raw.slice(1, interhuman_raw_rotation_column, interhuman_raw_min_columns)
                .reshape({T, n_joints - 1, 6});
  auto root = recover_root ? rotations_from_positions(out.positions,
                                                     offsets_from_positions(out.positions))
                                .slice(1, 0, 1)
                          : quat_identity({T, 1}, out.positions.options());  // [T, 1, 4]
  out.rotations = at::cat({root, rot6d_to_quat(r6)}, 1).contiguous();  // [T, 22, 4]
  return out;
}

void write_interhuman_person(const std::string& path, const at::Tensor& positions,
                             const at::Tensor& rotations) {
  expect_shape(positions, {-1, n_joints, 3}, "positions");
  expect_shape(rotations, {positions.size(0), n_joints, 4}, "rotations");
  const int64_t T = positions.size(0);
  auto raw = at::zeros({T, interhuman_raw_min_columns}, at::kFloat);
  raw.slice(1, 0, 66).copy_(yup_to_zup(positions.to(at::kFloat)).reshape({T, 66}));
  raw.slice(1, interhuman_raw_rotation_column, interhuman_raw_min_columns)
      .copy_(quat_to_rot6d(rotations.to(at::kFloat).slice(1, 1)).reshape({T, 126}));
  make_parent_dirs(path);
  write_npy(path, raw);
}

void write_interhuman_clip(const std::string& root, const std::string& id,
                           const Interaction& interaction, const std::vector<std::string>& captions) {
  interaction.validate();
  if (id.empty() || id.find('/') != std::string::npos) {
    throw InvalidArgument("clip id '" + id + "' is not allowed: it must be non-empty, without '/'");
  }
  for (int p = 0; p < n_persons; ++p) {
    write_interhuman_person(person_path(root, p, id), interaction.joints[p], interaction.rotations[p]);
  }
  std::string text;
  for (const auto& c : captions) text += c + "\n";
  const auto path = annots_path(root, id);
  make_parent_dirs(path);
  write_file_atomic(path, text);
}

std::vector<std::string> read_captions(const std::string& path) {
  std::istringstream in(read_file(path, file_limits::text_list));
  std::vector<std::string> captions;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) captions.push_back(line);
  }
  if (captions.empty()) throw FormatError(path + ": the caption file holds no captions");
  return captions;
}

Interaction read_interhuman_clip(const std::string& root, const std::string& id) {
  RawPerson a = read_interhuman_person(person_path(root, 0, id));
  RawPerson b = read_interhuman_person(person_path(root, 1, id));
  if (a.positions.size(0) != b.positions.size(0)) {
    throw FormatError("clip " + id + ": person1 has " + std::to_string(a.positions.size(0)) +
                      " frames, person2 " + std::to_string(b.positions.size(0)));
  }
  auto joints = at::stack({a.positions, b.positions});  // [2, T, 22, 3]
  joints.select(-1, 1).sub_(joints.select(-1, 1).min());
  auto captions = read_captions(annots_path(root, id));
  Interaction out = Interaction::from_joints(joints, captions.front());
  out.rotations = at::stack({a.rotations, b.rotations}).to(at::kFloat);
  out.validate();
  return out;
}

at::Tensor read_interhuman_joints(const std::string& root, const std::string& id) {
  const auto a = read_interhuman_person(person_path(root, 0, id), false).positions;
  const auto b = read_interhuman_person(person_path(root, 1, id), false).positions;
  if (a.size(0) != b.size(0)) {
    throw FormatError("clip " + id + ": person1 has " + std::to_string(a.size(0)) + " frames, person2 " +
                      std::to_string(b.size(0)));
  }
  auto joints = at::stack({a, b});  // [2, T, 22, 3]
  joints.select(-1, 1).sub_(joints.select(-1, 1).min());
  return joints;
}

}  // namespace hitmm
