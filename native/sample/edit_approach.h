// Pipeline::edit's approach (approach.h): where an edit's text stands the persons closer than they
// stand at the region's start (or facing otherwise), its own generation is placed where they stand
// and the frames before it become a walk toward the other: both persons walk half the gap each, a
// one-person edit's person walks all of it toward the kept one, who stays as given. Made only when
// the region runs to the interaction's end (the walk cannot be undone before kept frames after
// it) and the walk takes at most half the region; the active person alone over a region starting
// at frame 0 needs no walk (its generation is placed beside the kept person directly).
#pragma once
#include <optional>
#include <string>

#include "hitmm/sample/pipeline.h"

namespace hitmm {

struct ApproachedEdit {
  std::optional<GenerateResult> result;  // the edit, when it was made with an approach
  std::string note;                      // why a walk the text needs was not made (else empty)
  ProgressCallback rest;                 // the progress of the edit when it goes on without one
};

// source validated, its region inside it and no longer than the model's window (Pipeline::edit).
ApproachedEdit approached_edit(const Pipeline& pipeline, const Interaction& source, const EditOptions& o,
                               const ProgressCallback& progress);

}  // namespace hitmm
