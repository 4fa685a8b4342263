// Saving and loading an Interaction: JSON (schema below), BVH (one file per person, both persons in
// one shared world frame) and InterHuman-format .npy (see hitmm/data/interhuman_files.h).
//
// JSON schema "hitmm.interaction" version 1:
// {
//   "format": "hitmm.interaction", "version": 1,
//   "fps": 30.0, "n_frames": T, "text": "...", "seed": 7 (or -1),
//   "units": "metres", "up": "+Y", "floor_y": 0.0,
//   "joint_names": [22 names, SMPL order], "joint_parents": [22 ints, -1 for the root],
//   "persons": [ {"joints": [T][22][3], "rotations": [T][22][4] (w,x,y,z local),
//                 "contacts": [T][4] (l_ankle, l_foot, r_ankle, r_foot)}, {...} ]
// }
// "rotations" and "contacts" may be omitted on load: they are then recovered from the joints.
#pragma once
#include <string>

#include "hitmm/motion/interaction.h"

namespace hitmm {

std::string interaction_to_json(const Interaction& interaction);
Interaction interaction_from_json(const std::string& text, const std::string& source_name);
void save_interaction_json(const Interaction& interaction, const std::string& path);  // atomic
Interaction load_interaction_json(const std::string& path);

// One BVH per person (22 joints, metres, both in the world frame of the Interaction).
void save_interaction_bvh(const Interaction& interaction, int person, const std::string& path);

}  // namespace hitmm
