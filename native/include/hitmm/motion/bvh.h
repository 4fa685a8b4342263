// BVH motion files: a reader for any hierarchy and any channel order, and a writer.
// Reading never crashes: malformed input raises FormatError naming the file (and line) and what
// is wrong; an unreadable file raises IoError.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;                      // index into BvhData::joints; -1 for a root
  std::array<double, 3> offset{};       // in file units
  std::vector<BvhChannel> channels;     // in file order
  int channel_start = 0;                // first column of this joint in a motion row
  bool has_end_site = false;
  std::array<double, 3> end_site{};     // offset of the End Site, if any
};

struct BvhData {
  std::vector<BvhJoint> joints;         // in file order (a parent precedes its children)
  int n_channels = 0;
  int n_frames = 0;
  double frame_time = 0.0;              // seconds per frame
  std::vector<double> motion;           // [n_frames * n_channels], row-major

  int find_joint(const std::string& name) const;  // -1 when absent
  // Global joint positions in file units: [n_frames, joints.size(), 3] float64. Euler angles are
  // applied in the order the channels are listed (intrinsic), as BVH specifies.
  at::Tensor global_positions() const;
};

BvhData read_bvh(const std::string& path);
BvhData parse_bvh(const std::string& text, const std::string& source_name);

// Writes one person of a 22-joint motion: offsets [22, 3] metres, rotations [T, 22, 4] local
// quaternions, root_pos [T, 3] metres, in one world frame shared by every person written.
// Channels: root Xposition Yposition Zposition Zrotation Yrotation Xrotation, others ZYX.
// Written atomically (temp file + rename).
void write_bvh(const std::string& path, const at::Tensor& offsets, const at::Tensor& rotations,
               const at::Tensor& root_pos, double fps);

}  // namespace hitmm
