// The Pipeline: the one API that the CLI, the Python bindings and the Blender add-on call.
//
//   generate: text -> cond [V, Dt] -> (length estimator when no length is given) -> TMT sampler
//             over the interleaved base layer [V, 2n] -> TRT, one pass per layer [V, 2n, Q]
//             -> split [2V, n, Q] -> RVQ decoder -> features in the tokenizer's form ->
//             absolute features [2, T-1, 262] in one frame (root-relative tokenizers: person 2
//             placed by the placement estimator; anchored ones: both paths from the tokens)
//             -> joints -> Interaction (V of them)
//   edit:     an Interaction's tokens, the region's tokens masked (both persons, or one while the
//             other is kept) and regenerated, decoded; outside the region the input is returned
//             exactly, inside the regenerated motion is aligned to the input at the region's
//             borders and crossfaded (smoothstep) over edit_crossfade_frames frames, so the seams
//             are smooth. When the text makes person 2 the one who acts ("the second person
//             pushes the first"), person 2 takes the active role for the edit (edit_roles.h); a
//             text naming no one keeps person 1 the active one.
//             Where the text's own generation starts the persons closer than they stand at the
//             region's start (a push about 0.5 m apart, they stand 3 m apart), or facing
//             otherwise, and the region runs to the end, that generation is placed where they
//             stand and the frames before it are regenerated as a walk toward the other
//             (edit_approach.h); when the walk does not fit, a warning says so.
//   refine:   (both, unless switched off) contact_refinement.h after the joints: contacts the
//             motion intends are closed with two-person IK, planted feet locked, overlapping
//             trunks pushed apart; for an edit only inside the region and only the edited persons.
//
// The text is read first (lexical_front_end.h): a word the model's vocabulary lacks is read as the
// closest vocabulary word in WordNet ("embrace" -> hug) or left unknown; the reading is returned
// (GenerateResult::reading) and kept on each Interaction (Interaction::reading). The WordNet
// database (default_wordnet_dir()) is loaded at the first call that needs it; when it is missing
// or corrupt, every result carries a warning naming the file and the words are read as written.
//
// Same seed and inputs -> the same interaction, bit for bit, on the same machine with the same
// thread count (--threads / set_num_threads): another thread count changes the order of float
// sums in the matrix products, and positions by up to about 1e-7 m. A loaded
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
#include "hitmm/sample/sampling_options.h"
#include "hitmm/text/prompt_reading.h"

namespace hitmm {

struct GeneratorModel;  // a loaded model folder (sample/model_dir.h)

constexpr int64_t edit_crossfade_frames = 8;
constexpr int64_t max_variations = 64;
constexpr uint64_t max_seed = 9223372036854775807ull;  // 2^63 - 1: a seed is kept as int64 in an Interaction

// InvalidArgument "seed = N is outside the allowed range [0, 2^63-1]" when seed > max_seed.
void check_seed(uint64_t seed);

// (fraction done in [0, 1], stage: "text", "length", "tmt", "trt", "decode" (RVQ decoder and
// placement), "joints" (features -> joints, rotations, contacts), "refine" (contact refinement,
// when on), "done") -> keep going?
using ProgressCallback = std::function<bool(double, const std::string&)>;

struct GenerateOptions {
  std::string text;
  int64_t frames = 0;      // interaction frames; 0 = from seconds, or estimated from the text
  double seconds = 0.0;    // used when frames == 0; 0 = estimated
  uint64_t seed = 0;       // [0, max_seed]
  int64_t variations = 1;  // [1, max_variations]
  bool wordnet = true;     // read unknown words through WordNet; false: word for word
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
  uint64_t seed = 0;       // [0, max_seed]
  bool wordnet = true;     // as GenerateOptions::wordnet
  SamplingOptions sampling;
  bool refine = true;      // contact refinement inside the region, of the edited persons
  bool approach = true;    // walk up first where the text stands the persons closer (approach.h)
};

struct GenerateResult {
  std::vector<Interaction> interactions;
  std::vector<std::string> warnings;  // e.g. every word of the text is unknown to the model
  PromptReading reading;              // how the text was read: the words used, mapped, unknown
};

struct FrontEndSlot;  // the WordNet front end, loaded at first use (pipeline.cpp)

class Pipeline {
 public:
  // dir empty: the bundled model, or $HITMM_MODEL_DIR (default_model_dir() in sample/model_dir.h).
  static Pipeline load(const std::string& dir = "");
  explicit Pipeline(std::shared_ptr<const GeneratorModel> model);

  GenerateResult generate(const GenerateOptions& options, const ProgressCallback& progress = {}) const;
  // The source must have at least min_frames() frames; a longer one than max_frames() (a sequence's
  // take) is edited through the window of max_frames() frames around the region, which must fit it.
  GenerateResult edit(const Interaction& source, const EditOptions& options,
                      const ProgressCallback& progress = {}) const;

  // How the model reads a text (as generate does): InvalidArgument for a caption the tokenizer
  // refuses; a warning appended to `warnings` when the WordNet database cannot be used.
  PromptReading read(const std::string& text, bool wordnet, std::vector<std::string>& warnings) const;

  // The length the model's length estimator gives the text (sampled with the seed), in frames.
  int64_t estimate_frames(const std::string& text, bool wordnet, uint64_t seed) const;

  int64_t frames_per_token() const;  // the tokenizer's downsampling
  int64_t min_frames() const;  // shortest interaction the model makes
  int64_t max_frames() const;  // longest
  double fps() const;
  const GeneratorModel& model() const { return *model_; }

 private:
  GenerateResult edit_window(const Interaction& source, const EditOptions& options,
                             const ProgressCallback& progress) const;
  std::shared_ptr<const GeneratorModel> model_;
  std::shared_ptr<FrontEndSlot> front_end_;
};

}  // namespace hitmm
