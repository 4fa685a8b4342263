// A two-person scene under construction: person a (person1, active) initiates, person b
// (person2, passive) reacts. Kind scripts fill it; finish() turns it into joints.
#pragma once
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "synth_body.h"

namespace hitmm::synth {

// Joints of person1 and person2 that are meant to touch on frames [first, last].
struct Contact {
  int joint_a = 0, joint_b = 0;
  int first = 0, last = 0;
};

// What happened in a clip, for the captions: which hand/leg, which variant.
struct ClipFacts {
  std::string kind;
  int hand = -1;        // the active person's hand (kLeft / kRight), -1 when not lateralised
  int other_hand = -1;  // the passive person's hand, when it matters
  int leg = -1;         // the kicking leg
  int variant = 0;      // kind-specific (block / dodge, ...)
  int turn = 0;         // +1 to the left / counterclockwise, -1 to the right / clockwise
  bool approach = false;
  // Modifiers a user may ask for; 0 is "not said". The motion honours each one that is set.
  int speed = 0;       // -1 slowly, +1 quickly (the whole clip is retimed by Scene::tempo)
  int amplitude = 0;   // -1 small / gently, +1 big / hard (kinds draw from Scene::amp)
  int emotion = 0;     // kCalm, kAngry, kHappy, kShy (tempo, amplitude and posture)
  int repeats = 0;     // how many times the repeated motion happens (0: the kind does not count)
  int distance = 0;    // -1 up close from the start, +1 from far away (an approach)
};

constexpr int kCalm = 0, kAngry = 1, kHappy = 2, kShy = 3;

struct Scene {
  explicit Scene(Rng& r);

  Rng& rng;
  Person a, b;
  ClipFacts facts;
  std::vector<Contact> contacts;
  double end = 0;          // last frame of the action; the clip gets a short tail after it
  int first_realised = 1;  // person realised first (the other's world targets may use its joints)
  double tempo = 1.0;      // the realised clip is resampled to tempo times its frames (> 1: slower)

  // A value from [lo, hi]: its lower third for a small / gentle clip, its upper third for a big /
  // hard one, all of it otherwise.
  double amp(double lo, double hi);
  // How many times a repeated motion happens: 1..max, written into facts.repeats.
  int count(int max);

  // a at the origin facing +Z, b `distance` ahead facing a, both with a little random error.
  void face_to_face(double distance, double yaw_error = 0.25);
  // A reaction delay after frame t (0.15-0.45 s).
  double react(double t, double lo = 5, double hi = 14);
  // a walks until its centre is `distance` from b's, facing b; b turns to face a if needed.
  // Returns the frame when both stand.
  double approach(double t0, double distance);
  // A point where hands meet between the two persons' planned final stances, at `height`.
  V3 meeting_point(int side_a, int side_b, double height) const;
  // The root distance at which both hands reach the meeting point at `height` with the
  // shoulder-to-point distance at `frac` of the arm length, but at least 0.4 m (scaled) so
  // the bodies keep apart.
  double contact_distance(int side_a, int side_b, double height, double frac) const;
  double shoulder_height() const;  // mean standing shoulder height of the two
  // A hand height both find comfortable: the mean of each one's shoulder height minus `drop`
  // of that one's arm length.
  double hand_height(double drop) const;
  void add_contact(int joint_a, int joint_b, double first, double last);

  // Plans, realises and places the scene in a random world pose: joints [2, T, 22, 3].
  at::Tensor finish();
};

// The head of a person's standing rest pose, from its root trajectory (world).
V3 head_point(const Person& p, double t);
// Rest-pose joint j of a person standing at `centre` facing `yaw`.
V3 rest_point(const Body& body, V3 centre, double yaw, int j);

}  // namespace hitmm::synth
