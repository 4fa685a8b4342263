// What a kind's defining contact is, read from a data folder rather than written per kind.
//
// `hitmm synth` lists every clip's kind in kinds.tsv (id<TAB>kind) and, in contacts.tsv
// (id<TAB>kind<TAB>joint_a<TAB>joint_b<TAB>first<TAB>last), the contacts its own specification
// makes: person 1's joint_a touches person 2's joint_b on frames [first, last]. A kind is a
// contact kind when its clips have rows in contacts.tsv. From those clips its spec is derived:
//   patterns   the sets of joint pairs that touch in one clip (a handshake: {r_wrist-r_wrist};
//              dancing holding hands: {r_wrist-l_wrist, l_wrist-r_wrist}; a kind done with either
//              hand has one pattern per hand), each with how many clips show it;
//   per pair   the distance under which the pair counts as touching (touch_distance_m: 5 cm,
//              10 cm when both joints are trunk joints; plus the data's median distance of the
//              pair while touching: 0 where hands meet hands, the body's thickness where a hand
//              lies on a chest, a shoulder or an elbow, since touching bodies meet at their
//              surfaces, not at the joint centres inside them), the height range of the contact point
//              (the midpoint of the two joints; the data's 5th-95th percentile over the contact
//              frames, widened by height_margin_m each side) and the frames it must touch for
//              (half the median contact duration of the pair in the data, at least one).
// Nothing here knows a kind by name.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hitmm {

// Trunk joints: pelvis, l_hip, r_hip, spine1, spine2, spine3, neck, l_collar, r_collar,
// l_shoulder, r_shoulder, i.e. the joints inside the torso's volume, whose centres stay apart by
// about the torso's thickness when two torsos touch. Not the head, the arms or the legs.
bool is_trunk_joint(int joint);
constexpr double hand_touch_m = 0.05;   // a pair with at least one non-trunk joint
constexpr double trunk_touch_m = 0.10;  // a pair of two trunk joints
constexpr double max_surface_gap_m = 0.25;  // the most a surface gap can add
// The pair's touching distance: 5 cm (10 cm trunk to trunk) plus data_gap_m, the data's median
// joint distance over its contact frames, clamped to [0, max_surface_gap_m].
double touch_distance_m(int joint_a, int joint_b, double data_gap_m = 0.0);
constexpr double height_margin_m = 0.05;

// One row of contacts.tsv.
struct ContactRow {
  std::string kind;
  int joint_a = 0, joint_b = 0;  // person 1's joint, person 2's joint, [0, 22)
  int64_t first = 0, last = 0;   // frames, first <= last
};

// kinds.tsv and contacts.tsv of one folder; both empty when the files are missing.
struct DataKinds {
  std::map<std::string, std::string> kind_of;                    // clip id -> kind
  std::map<std::string, std::vector<ContactRow>> contacts_of;    // clip id -> its rows
  // The clip's kind, or "unknown" when kinds.tsv does not list it.
  std::string kind(const std::string& id) const;
};
// FormatError naming the file and the line when a row is malformed.
DataKinds read_data_kinds(const std::string& root);

struct PairSpec {
  int joint_a = 0, joint_b = 0;
  double touch_m = hand_touch_m;
  double height_lo_m = 0, height_hi_m = 0;  // contact-point height range (widened)
  int64_t min_frames = 1;                   // frames in touch for the contact to count
  int64_t clips = 0;                        // data clips where the pair touches
};

struct ContactPattern {
  std::vector<int> pairs;  // indices into KindContactSpec::pairs, ascending
  int64_t clips = 0;       // data clips showing exactly this set of pairs
};

struct KindContactSpec {
  std::string kind;
  std::vector<PairSpec> pairs;
  std::vector<ContactPattern> patterns;  // most clips first
  int64_t clips = 0;                     // data clips with contacts
  double onset_fraction = 0;             // median over them of first contact frame / clip frames
  double pelvis_distance_m = 0;          // median over them of the clip's median pelvis distance
};

// Specs of every contact kind found in the roots' contacts.tsv (merged by kind name across
// roots), from the clips' joints as InterHumanDataset reads them (floor at y = 0).
std::map<std::string, KindContactSpec> derive_contact_specs(const std::vector<std::string>& roots);

// "r_wrist-r_wrist 5 cm at 0.92-1.15 m for >= 12 frames" per pair, patterns joined by " | ".
std::string describe_contact_spec(const KindContactSpec& spec);

}  // namespace hitmm
