// Long interactions: a sequence of prompts on one timeline ("they shake hands, then walk side by
// side, then wave goodbye"), longer than one generation can be.
//
//   segment 0     generated as Pipeline::generate does (windows of the model's longest length
//                 while it is longer than that)
//   each next     window = the last context_frames (>= 1 s, whole tokens) of what is made so far,
//   window        both persons, followed by the new stretch; the stretch is regenerated as an edit
//                 of the window's suffix (Pipeline::edit: the context's tokens kept, the new
//                 stretch masked and sampled from its own text, aligned to the context at the
//                 border and crossfaded), and appended. A stretch longer than a window holds is
//                 made window by window with the same text, so time and memory grow linearly
//                 with the length.
//   approach      a next segment for both persons is first generated alone (Pipeline::generate);
//                 when the persons stand more than approach_margin_m farther apart than that
//                 generation starts them, or one faces the other more than approach_turn_rad
//                 otherwise, the segment begins with a stretch in which they come closer and turn
//                 (half the gap each, at approach_speed_m_s, at least approach_turn_seconds for a
//                 turn, within the segment's frames, the text keeping its shortest length): the
//                 generation, turned and moved as a whole, is placed halfway between
//                 them on the line joining them, and the stretch between is regenerated from
//                 approach_text as an edit with both sides kept (its roots aligned to both, so the
//                 part of the gap its steps do not cover slides). Otherwise the segment continues
//                 as an edit of the window's suffix, as above. The tokens are root-relative: a
//                 continuation alone would make its motion wherever the persons stand.
//   persons       "both": both follow the segment's text; "first" / "second": that person follows
//                 it while the other goes on as in the segment before (the window is first
//                 continued with the previous text for both, then the acting person regenerated).
// Everything stays in one world frame (edits return the source's frame). The result's segments
// record each prompt's frames [first, end). Segment i is sampled with seed + i: the same options
// give the same interaction.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/sample/approach.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm {

constexpr int64_t max_sequence_segments = 64;

struct SequenceSegment {
  std::string text;
  double seconds = 0.0;                      // 0: estimated from the text
  EditPersons persons = EditPersons::both;   // who follows the text (segment 0: both always)
};

struct SequenceOptions {
  std::vector<SequenceSegment> segments;     // [1, max_sequence_segments]
  uint64_t seed = 0;
  bool wordnet = true;
  SamplingOptions sampling;
  bool refine = true;
  // InvalidArgument naming the segment and the field: an empty text, seconds that are not finite,
  // negative, or shorter than the model's minimum, persons other than both for segment 0, more
  // than max_sequence_segments segments.
  void validate(const Pipeline& pipeline) const;
};

// A timeline file: [{"text": "...", "seconds": 3.5, "persons": "both"}, ...] ("seconds" and
// "persons" optional: estimated, both). FormatError naming the file, the segment and the field
// when it is not that schema; the values are checked by SequenceOptions::validate.
std::vector<SequenceSegment> read_timeline(const std::string& path);

// The context kept before each window: whole tokens covering at least one second.
int64_t sequence_context_frames(const Pipeline& pipeline);

// One Interaction (its segments filled); progress runs over the whole sequence with the stage of
// the window being made.
GenerateResult generate_sequence(const Pipeline& pipeline, const SequenceOptions& options,
                                 const ProgressCallback& progress = {});

}  // namespace hitmm
