// InterHuman's on-disk layout for one clip:
//   <root>/motions_processed/person1/<id>.npy, <root>/motions_processed/person2/<id>.npy,
//   <root>/annots/<id>.txt (one caption per line).
// A person's raw .npy is [T, >= 312] float, Z-up: columns [0:66] joint positions (22 x 3) and
// [186:312] 6D local rotations of joints 1..21 (kRot6dLayout); hitmm writes the other columns as 0.
#pragma once
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/motion/interaction.h"

namespace hitmm {

constexpr int interhuman_raw_min_columns = 312;
constexpr int interhuman_raw_rotation_column = 186;

struct RawPerson {
  at::Tensor positions;  // [T, 22, 3] Y-up, metres, as in the file's world
  at::Tensor rotations;  // [T, 22, 4] local; the root's recovered from hips and spine, or the
                         // identity when recover_root is false (the 262-d features hold none)
};

RawPerson read_interhuman_person(const std::string& path, bool recover_root = true);
void write_interhuman_person(const std::string& path, const at::Tensor& positions,
                             const at::Tensor& rotations);

// Writes both persons and the captions of one clip (directories are created).
void write_interhuman_clip(const std::string& root, const std::string& id,
                           const Interaction& interaction, const std::vector<std::string>& captions);
// Reads one clip back into an Interaction (floor moved to y = 0 over both persons); the text is the
// first caption.
Interaction read_interhuman_clip(const std::string& root, const std::string& id);
// Only the joints of one clip, [2, T, 22, 3], floor moved to y = 0 as read_interhuman_clip does.
at::Tensor read_interhuman_joints(const std::string& root, const std::string& id);
std::vector<std::string> read_captions(const std::string& path);

}  // namespace hitmm
