// The Pipeline: the one API that the CLI, the Python bindings and the Blender add-on call.
//
//   generate: text -> cond [V, Dt] -> (length estimator when no length is given) -> TMT sampler
//             over the interleaved base layer [V, 2n] -> TRT, one pass per layer [V, 2n, Q]
//             -> split [2V, n, Q] -> RVQ decoder -> root-relative features -> placement of
//             person 2 -> absolute features [2, T-1, 262] -> joints -> Interaction (V of them)
//   edit:     an Interaction's tokens, the region's tokens masked (both persons, or one while the
//             other is kept) and regenerated, decoded; outside the region the input is returned
//             exactly, inside the regenerated motion is aligned to the input at the region's
//             borders and crossfaded (smoothstep) over edit_crossfade_frames frames, so the seams
//             are smooth.
//   refine:   (both, unless switched off) contact_refinement.h after the joints: contacts the
//             motion intends are closed with two-person IK, planted feet locked, overlapping
//             trunks pushed apart; for an edit only inside the region and only the edited persons.
//
// Same seed and inputs -> the same interaction, bit for bit, on the same machine. A loaded
// Pipeline is immutable: concurrent generate / edit calls are safe and give what sequential calls
// give. Errors: InvalidArgument naming the field and the allowed range; Cancelled when the
// progress callback returns false.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hitmm/motion/interaction.h"
#include "hitmm/sample/mask_sampler.h"
#include "hitmm/sample/model_dir.h"

namespace hitmm {

constexpr int64_t edit_crossfade_frames = 8;
constexpr int64_t max_variations = 64;

// (fraction done in [0, 1], stage: "text", "length", "tmt", "trt", "decode" (RVQ decoder and
// placement), "joints" (features -> joints, rotations, contacts), "refine" (contact refinement,
// when on), "done") -> keep going?
using ProgressCallback = std::function<bool(double, const std::string&)>;

struct GenerateOptions {
  std::string text;
  int64_t frames = 0;      // interaction frames; 0 = from seconds, or estimated from the text
  double seconds = 0.0;    // used when frames == 0; 0 = estimated
  uint64_t seed = 0;
  int64_t variations = 1;  // [1, max_variations]
  SamplingOptions sampling;
  bool refine = true;      // contact refinement after decoding (contact_refinement.h)
};

enum class EditPersons { both, first, second };
// "both" | "first" | "second" (InvalidArgument naming "persons" otherwise).
EditPersons parse_edit_persons(const std::string& text);

struct EditOptions {
  std::string text;        // the prompt for the region
  int64_t start = 0;       // first frame of the region
  int64_t end = 0;         // one past its last frame
  EditPersons persons = EditPersons::both;
  uint64_t seed = 0;
  SamplingOptions sampling;
  bool refine = true;      // contact refinement inside the region, of the edited persons
};

struct GenerateResult {
  std::vector<Interaction> interactions;
  std::vector<std::string> warnings;  // e.g. every word of the text is unknown to the model
};

class Pipeline {
 public:
  // dir empty: default_model_dir().
  static Pipeline load(const std::string& dir = "");
  explicit Pipeline(std::shared_ptr<const GeneratorModel> model);

  GenerateResult generate(const GenerateOptions& options, const ProgressCallback& progress = {}) const;
  // The source must have between min_frames() and max_frames() frames.
  GenerateResult edit(const Interaction& source, const EditOptions& options,
                      const ProgressCallback& progress = {}) const;

  int64_t min_frames() const;  // shortest interaction the model makes
  int64_t max_frames() const;  // longest
  double fps() const { return model_->fps; }
  const GeneratorModel& model() const { return *model_; }

 private:
  std::shared_ptr<const GeneratorModel> model_;
};

}  // namespace hitmm
