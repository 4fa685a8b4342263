// Pipeline::edit's approach (approach.h): where an edit's text stands the persons closer than they
// stand at the region's start (more than approach_margin_m), or facing otherwise, its own
// generation is placed where they stand and the frames before it become a walk toward the other:
// both persons walk half the gap each; the active person edited alone (person 1 once the roles are
// traded) walks all of it toward the kept one, who stays as given, and acts beside it. Made only
// for a region that runs to the interaction's end (the model makes no walk back to kept frames
// after it) and when the walk takes at most half the region; a region that is the whole take needs
// no walk (the generation is placed directly). Otherwise the edit is made where the persons stand
// and the note says why.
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
