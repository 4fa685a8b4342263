// Contact refinement: the Pipeline stage after decoding that closes the last centimetres of the
// contacts the generated motion intends, and cleans the two bodies' physical relation.
//
//   Interaction (joints [2, T, 22, 3], local rotations [2, T, 22, 4], foot flags [2, T, 4])
//     -> detect_contacts: joint pairs between the persons (wrist-wrist, a wrist on the other's
//        shoulder / upper arm / chest or back / neck, chest-chest) whose gap (distance minus the
//        pair's standoff, the surface-to-joint depth) comes within reach_m while their relative
//        speed stays below slow_m_per_frame, after an approach; the window is that run
//     -> root shifts (bounded, smooth): toward each other where the arms cannot reach or the
//        chests should meet; apart where the trunks overlap (closer than trunk_clearance_m)
//     -> foot lock: while a foot joint's flag is set it stays where it was at the flag's first
//        frame, stepping anew where the motion has moved on (leg IK hip-knee-ankle, the ankle
//        turned toward a locked foot), blended out after
//     -> arm IK: the two shoulder-elbow-wrist chains meet at a common point (the midpoint), a wrist
//        on a body reaches its surface (one resting up to 4 cm inside it stays); eased in and out
//        over ease_frames around each window
//     -> Interaction with the moved joints and the local rotations of the moved joints updated
//        (swing only, so twist is kept) so that forward kinematics of the rotations and the bone
//        offsets gives the new joints. Every bone keeps its length on every frame.
//
// Frames outside [first, end) and persons not in `movable` are returned exactly as given.
// Deterministic: no randomness.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "hitmm/motion/interaction.h"

namespace hitmm {

enum class ContactKind { wrist_wrist, wrist_body, chest_chest };

struct ContactWindow {
  ContactKind kind = ContactKind::wrist_wrist;
  int joint_a = 0;       // joint of the person that reaches (for wrist_body), else of person 0
  int joint_b = 0;       // joint of the other person
  int person_a = 0;      // the person owning joint_a (0 or 1); the other owns joint_b
  double standoff = 0;   // the distance at which the pair touches (m)
  int64_t first = 0;     // the run of frames [first, last]
  int64_t last = 0;
  double closest_gap = 0;  // the smallest gap (distance - standoff) inside the run
};

struct RefineOptions {
  double reach_m = 0.30;            // a pair's gap must come within this for a contact
  double chest_reach_m = 0.10;      // the same for chest to chest (chests within 0.46 m): two people
                                    // face to face at talking distance have chests ~0.5 m apart
  double slow_m_per_frame = 0.02;   // and their relative speed stay below this (0.6 m/s at 30 fps)
  double approach_m = 0.05;         // the gap shrank at least this much before the window
  int64_t approach_frames = 30;     // looking back this many frames
  int64_t min_frames = 3;           // shortest contact window
  int64_t ease_frames = 8;          // ease in before / out after each window (smoothstep)
  double max_root_shift_m = 0.10;   // per person, toward the other, for a contact
  double trunk_clearance_m = 0.20;  // trunk joints of the two persons are kept this far apart
  int64_t foot_release_frames = 6;  // a locked foot returns to its motion over these frames
  double max_foot_drift_m = 0.20;   // a locked foot is held until the motion puts it this far
                                    // away, then planted anew there in a short lifted step: the
                                    // lock removes sliding, not a step whose flag stayed on (0: no
                                    // foot lock)
  int64_t first = 0;                // frames that may change: [first, end); end -1 = all
  int64_t end = -1;
  int64_t border_frames = 8;        // inside an interior border of [first, end), changes fade in
  std::array<bool, 2> movable{true, true};  // persons that may change
  std::vector<ContactWindow> intended;  // contacts to close besides those found (frames of the
                                        // interaction refined; one replaces a found one of its wrist
                                        // it overlaps), e.g. those of a text's own generation
  // InvalidArgument naming the field and the allowed range.
  void validate(int64_t n_frames) const;
};

// The contact windows, at most one at a time for each wrist, closest gaps first.
std::vector<ContactWindow> detect_contacts(const Interaction& x, const RefineOptions& o = {});

struct RefineReport {
  std::vector<ContactWindow> contacts;
  int64_t n_frames_locked = 0;   // person-frames on which a foot lock acted
  int64_t n_frames_pushed = 0;   // frames on which the trunks were pushed apart
};

// The refined interaction (the input is not changed); report, when given, says what was done.
Interaction refine_contacts(const Interaction& x, const RefineOptions& o = {}, RefineReport* report = nullptr);

}  // namespace hitmm
