// Where two persons stand, and an interaction moved as a whole to stand elsewhere (the approach of
// sequences and edits, approach.h).
#pragma once
#include <ATen/core/Tensor.h>

#include <array>
#include <cstdint>

#include "hitmm/motion/interaction.h"

namespace hitmm {

// Frame t of joints [2, T, 22, 3], on the floor: the pelvises' midpoint [3] (y = 0), the unit
// direction from person 1 to person 2 [3], their distance, each pelvis [2, 3] (y = 0), and each
// one's facing: the angle from the direction to the other to where its hips face (radians, about
// +Y; 0 facing the other).
struct Stance {
  at::Tensor middle, axis, pelvises;
  double distance = 0.0;
  std::array<double, 2> facing{0.0, 0.0};
};
Stance stance_at(const at::Tensor& joints, int64_t t);

// Where person k's hips face at s (radians about +Y, in the world).
double heading(const Stance& s, int k);

// An angle wrapped into [-pi, pi].
double wrapped(double a);

// The larger change of facing between two stances, of both persons or only of person `only`.
double facing_change(const Stance& from, const Stance& to, int only = -1);

// x turned about +Y and moved so that its frame `anchor` stands at `to`: the pelvises' midpoint
// there, person 1 to person 2 along its axis.
Interaction placed_at(const Interaction& x, const Stance& to, int64_t anchor = 0);

// x placed so that at its frame `anchor` its person `kept`'s pelvis stands on `to`'s person
// `kept`, the other on the line toward `to`'s other person at x's own distance then.
Interaction placed_beside(const Interaction& x, const Stance& to, int kept, int64_t anchor);

// The frame at which x's persons stand closest (pelvis to pelvis, on the floor).
int64_t closest_frame(const Interaction& x);

}  // namespace hitmm
