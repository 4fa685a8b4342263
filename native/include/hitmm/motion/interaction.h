// hitmm::Interaction, the value type everything downstream consumes: two persons, T frames, in ONE
// world frame: metres, Y-up, floor at y = 0, 30 fps unless fps says otherwise.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

constexpr int n_persons = 2;

// One prompt's stretch of a long interaction made from a sequence of prompts.
struct InteractionSegment {
  std::string text;
  int64_t first = 0, end = 0;     // frames [first, end)
  std::string persons = "both";   // who follows the text: both | first | second
};

struct Interaction {
  at::Tensor joints;     // [2, T, 22, 3] float32 joint positions
  at::Tensor rotations;  // [2, T, 22, 4] float32 local quaternions (w,x,y,z); joint 0 in the world
  at::Tensor contacts;   // [2, T, 4] float32 0/1: l_ankle, l_foot, r_ankle, r_foot
  double fps = 30.0;
  std::string text;      // the sentence that made it (or a description)
  int64_t seed = -1;     // the seed that made it; -1 when it was not generated
  std::string reading;   // how the generator read text when it changed or lacked words, e.g.
                         // "\"two old friends hug warmly\" (embrace -> hug; unknown: old)"; "" otherwise
  std::vector<InteractionSegment> segments;  // a sequence's prompts in order; empty otherwise

  int64_t n_frames() const;
  // Checks shapes, dtypes, finiteness, fps, non-zero rotations and UTF-8 texts; InvalidArgument
  // naming the field otherwise.
  void validate() const;
  // The rest pose of one person with its median bone lengths [22, 3].
  at::Tensor offsets(int person) const;

  // Builds an Interaction from joint positions [2, T, 22, 3] (T >= 2): rotations recovered from
  // the positions, contacts from the feet.
  static Interaction from_joints(const at::Tensor& joints, std::string text = "",
                                 int64_t seed = -1, double fps = 30.0);
  // The same with the rotations given (local, the root's in world space) [2, T, 22, 4].
  static Interaction from_motion(const at::Tensor& joints, const at::Tensor& rotations,
                                 std::string text = "", int64_t seed = -1, double fps = 30.0);
};

}  // namespace hitmm
