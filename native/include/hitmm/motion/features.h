// The InterHuman 262-d per-person motion representation (InterGen's processing), and its inverse.
//
// Per frame t of T-1 output frames (the last input frame only contributes velocities):
//   [  0: 66)  joint positions p[t]            (22 x 3, metres, in the canonical frame)
//   [ 66:132)  joint velocities p[t+1] - p[t]  (22 x 3, metres per frame)
//   [132:258)  6D local rotations of joints 1..21 (21 x 6, kRot6dLayout)
//   [258:262)  foot contacts of l_ankle, l_foot, r_ankle, r_foot (0 or 1)
// The canonical frame of a person: floor at y = 0 (minimum y over all frames and joints), frame-0
// pelvis at the XZ origin, frame-0 facing +Z (across = r_hip - l_hip, forward = up x across).
// In a pair, person 2 is expressed in person 1's canonical frame, so both share one frame.
#pragma once
#include <ATen/core/Tensor.h>

namespace hitmm {

constexpr int n_feature_dims = 262;
namespace feature_block {
constexpr int positions = 0;
constexpr int velocities = 66;
constexpr int rotations = 132;
constexpr int contacts = 258;
}  // namespace feature_block

// Foot-contact thresholds (InterGen): squared displacement per frame below 0.001 m^2 and height
// below 0.12 m (ankles) or 0.05 m (feet).
constexpr double contact_velocity_threshold = 0.001;
constexpr double contact_height_ankle = 0.12;
constexpr double contact_height_foot = 0.05;

// world -> canonical: p' = R_y(yaw) * (p - (origin_x, floor_y, origin_z)).
struct CanonicalFrame {
  double floor_y = 0.0;
  double origin_x = 0.0;
  double origin_z = 0.0;
  double yaw = 0.0;  // radians about +Y
};

// InterHuman's raw files are Z-up: (x, y, z) -> (x, z, -y), and back. [..., 3] -> [..., 3].
at::Tensor zup_to_yup(const at::Tensor& points);
at::Tensor yup_to_zup(const at::Tensor& points);

// The canonical frame of one person's motion: positions [T, 22, 3] Y-up.
CanonicalFrame canonical_frame(const at::Tensor& positions);
// Applies / inverts a frame: points [..., 3]; quaternions [..., 4] of world-space rotations.
at::Tensor to_canonical(const at::Tensor& points, const CanonicalFrame& frame);
at::Tensor from_canonical(const at::Tensor& points, const CanonicalFrame& frame);
at::Tensor rotate_to_canonical(const at::Tensor& quats, const CanonicalFrame& frame);
at::Tensor rotate_from_canonical(const at::Tensor& quats, const CanonicalFrame& frame);

// Foot contacts, positions [T, 22, 3] -> [T - 1, 4] float32 (0 or 1).
at::Tensor foot_contacts(const at::Tensor& positions);

// One person, already in the frame wanted: positions [T, 22, 3], local rotations [T, 22, 4]
// -> features [T - 1, 262]. T must be >= 2.
at::Tensor encode_features(const at::Tensor& positions, const at::Tensor& rotations);

struct DecodedMotion {
  at::Tensor positions;  // [T, 22, 3]
  at::Tensor rotations;  // [T, 22, 4] local; the root's from the hips and spine (features hold none)
  at::Tensor contacts;   // [T, 4]
};
// features [N, 262] -> N + 1 frames: frame N is p[N-1] + v[N-1]. Contacts are thresholded at 0.5.
DecodedMotion decode_features(const at::Tensor& features);

struct PairFeatures {
  at::Tensor person1;     // [T - 1, 262] in person 1's canonical frame
  at::Tensor person2;     // [T - 1, 262] in person 1's canonical frame
  CanonicalFrame frame;   // person 1's: world -> canonical
};
// joints [2, T, 22, 3] and local rotations [2, T, 22, 4] in one world frame.
PairFeatures encode_pair(const at::Tensor& joints, const at::Tensor& rotations);

// Mirror left/right (negate x, swap left/right joints, mirror rotations, swap contacts):
// features [..., 262] -> [..., 262]. Mirroring twice is the identity.
at::Tensor mirror_features(const at::Tensor& features);

}  // namespace hitmm
