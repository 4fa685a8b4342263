#include "hitmm/sample/pipeline.h"

#include <ATen/ATen.h>
#include <c10/core/InferenceMode.h>

#include <algorithm>
#include <cmath>

#include "hitmm/model/crossover.h"
#include "hitmm/motion/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/root_relative.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/contact_refinement.h"
#include "hitmm/sample/edit_blend.h"
#include "hitmm/sample/residual_sampler.h"
#include "hitmm/text/caption_tokenizer.h"
#include "hitmm/tokenizer/motion_tokenizer.h"
#include "hitmm/tokenizer/quantizer.h"

namespace hitmm {

namespace {

class Reporter {
 public:
  explicit Reporter(const ProgressCallback& callback) : callback_(callback) {}
  void operator()(double fraction, const std::string& stage) const {
    if (callback_ && !callback_(std::clamp(fraction, 0.0, 1.0), stage)) {
      throw Cancelled("cancelled by the progress callback during " + stage);
    }
  }

 private:
  const ProgressCallback& callback_;
};

void check_sampling(const SamplingOptions& s, int64_t n_codes) {
  s.validate();
  if (s.top_k > n_codes) {
    throw InvalidArgument("top_k = " + std::to_string(s.top_k) + " is outside the allowed range [0, " +
                          std::to_string(n_codes) + "] (0 = all codes)");
  }
}

// Interleaved tokens [B, 2n, Q] -> normalised root-relative features [B, 2, 4n, 262].
at::Tensor decode_pairs(RvqVae tokenizer, const at::Tensor& tokens, const at::Tensor& lengths) {
  const int64_t B = tokens.size(0), n = tokens.size(1) / 2, Q = tokens.size(2);
  auto [a, b] = crossover_split(tokens, lengths, -1);        // [B, n, Q] each
  auto both = at::stack({a, b}, 1).reshape({2 * B, n, Q});   // [2B, n, Q]
  auto decoded = tokenizer->decode(both);                    // [2B, 4n, 262]
  return decoded.reshape({B, 2, decoded.size(1), n_feature_dims});
}

// Absolute features [2, F, 262] (person 1's canonical frame) -> joints [2, F + 1, 22, 3] and the
// decoded rotations [2, F + 1, 22, 4] (local; the root's in that frame). The decoded rotations are
// the model's own: rotations solved again from the decoded joints differ from the data's (their
// twists follow small bone-length changes), which the evaluator grades as another motion.
std::pair<at::Tensor, at::Tensor> motion_of(const at::Tensor& features) {
  const auto a = decode_features(features[0]), b = decode_features(features[1]);
  return {at::stack({a.positions, b.positions}), at::stack({a.rotations, b.rotations})};
}

at::Tensor encode_text(const GeneratorModel& m, const std::string& text, int64_t copies,
                       std::vector<std::string>& warnings) {
  check_caption(text);
  auto batch = m.text->tokenize(std::vector<std::string>(static_cast<size_t>(copies), text));
  if (batch.n_unknown[0] == batch.n_words[0]) {
    warnings.push_back("no word of \"" + text + "\" is in the model's vocabulary of " +
                       std::to_string(m.text->vocabulary().size()) +
                       " words; the motion follows no text (unconditioned)");
  }
  return m.text->encode_tokens(batch);  // [copies, Dt]
}

}  // namespace

EditPersons parse_edit_persons(const std::string& text) {
  if (text == "both") return EditPersons::both;
  if (text == "first") return EditPersons::first;
  if (text == "second") return EditPersons::second;
  throw InvalidArgument("persons = \"" + text + "\": allowed are both, first, second");
}

Pipeline Pipeline::load(const std::string& dir) {
  return Pipeline(load_model_dir(dir.empty() ? default_model_dir() : dir));
}

Pipeline::Pipeline(std::shared_ptr<const GeneratorModel> model) : model_(std::move(model)) {
  if (!model_) throw InvalidArgument("Pipeline: no model");
}

int64_t Pipeline::min_frames() const {
  return model_->tokenizer->downsampling() * model_->length->config().min_tokens + 1;
}

int64_t Pipeline::max_frames() const {
  const int64_t n = std::min(model_->tmt->config().max_tokens, model_->trt->config().max_tokens) / 2;
  return model_->tokenizer->downsampling() * n + 1;
}

GenerateResult Pipeline::generate(const GenerateOptions& o, const ProgressCallback& progress) const {
  const GeneratorModel& m = *model_;
  const Reporter report(progress);
  if (o.variations < 1 || o.variations > max_variations) {
    throw InvalidArgument("variations = " + std::to_string(o.variations) + " is outside the allowed range [1, " +
                          std::to_string(max_variations) + "]");
  }
  if (o.frames != 0 && o.seconds != 0.0) throw InvalidArgument("give frames or seconds, not both");
  if (o.frames < 0) throw InvalidArgument("frames must be > 0 (or 0 to estimate the length from the text)");
  if (!std::isfinite(o.seconds) || o.seconds < 0) {
    throw InvalidArgument("seconds must be > 0 (or 0 to estimate the length from the text)");
  }
  const int64_t frames = o.frames ? o.frames : static_cast<int64_t>(std::llround(o.seconds * m.fps));
  if ((o.frames || o.seconds > 0) && (frames < min_frames() || frames > max_frames())) {
    throw InvalidArgument("frames = " + std::to_string(frames) + " is outside the allowed range [" +
                          std::to_string(min_frames()) + ", " + std::to_string(max_frames()) + "] (" +
                          std::to_string(min_frames() / m.fps) + " to " + std::to_string(max_frames() / m.fps) +
                          " s at " + std::to_string(m.fps) + " fps)");
  }
  check_sampling(o.sampling, m.tmt->config().n_codes);

  c10::InferenceMode inference;
  const int64_t V = o.variations, ds = m.tokenizer->downsampling();
  auto generator = seeded_generator(o.seed);
  GenerateResult result;
  report(0.0, "text");
  auto cond = encode_text(m, o.text, V, result.warnings);  // [V, Dt]
  at::Tensor lengths;                                       // [V] per-person token lengths
  if (frames > 0) {
    lengths = at::full({V}, (frames - 1 + ds - 1) / ds, at::kLong);
  } else {
    report(0.02, "length");
    LengthEstimator length = m.length;
    lengths = length->sample_lengths(cond, generator).clamp(1, (max_frames() - 1) / ds);
  }
  const int64_t n = lengths.max().item<int64_t>();
  auto known = at::zeros({V, 2 * n}, at::kLong);
  auto editable = at::ones({V, 2 * n}, at::kBool);
  Tmt tmt = m.tmt;
  auto base = sample_base_layer(tmt, cond, lengths, known, editable, o.sampling, generator,
                                [&](int64_t i, int64_t I) {
                                  report(0.05 + 0.75 * static_cast<double>(i) / static_cast<double>(I), "tmt");
                                  return true;
                                });  // [V, 2n]
  report(0.8, "trt");
  Trt trt = m.trt;
  auto tokens = sample_residual_layers(trt, cond, lengths, base, {}, editable, o.sampling, generator);
  report(0.95, "decode");
  auto local = decode_pairs(m.tokenizer, tokens, lengths);             // [V, 2, 4n, 262] normalised
  PlacementEstimator placement = m.placement;
  auto offset = placement->forward(cond, local.select(2, 0));          // [V, 2]
  auto starts = at::stack({at::zeros_like(offset), offset}, 1);        // [V, 2, 2]
  auto absolute = from_root_relative(m.normalizer.denormalize(local), starts);  // [V, 2, 4n, 262]
  report(0.97, "joints");
  for (int64_t v = 0; v < V; ++v) {
    const int64_t F = frames > 0 ? frames - 1 : ds * lengths[v].item<int64_t>();
    auto [joints, rotations] = motion_of(absolute[v].narrow(1, 0, F));  // [2, F + 1, 22, 3 | 4]
    result.interactions.push_back(
        Interaction::from_motion(joints, rotations, o.text, static_cast<int64_t>(o.seed), m.fps));
  }
  if (o.refine) {
    report(0.99, "refine");
    for (Interaction& x : result.interactions) x = refine_contacts(x);
  }
  report(1.0, "done");
  return result;
}

GenerateResult Pipeline::edit(const Interaction& source, const EditOptions& o,
                              const ProgressCallback& progress) const {
  const GeneratorModel& m = *model_;
  const Reporter report(progress);
  source.validate();
  const int64_t T = source.n_frames();
  if (T < min_frames() || T > max_frames()) {
    throw InvalidArgument("the interaction has " + std::to_string(T) + " frames; this model edits [" +
                          std::to_string(min_frames()) + ", " + std::to_string(max_frames()) + "] frames");
  }
  if (o.start < 0 || o.end > T || o.start >= o.end) {
    throw InvalidArgument("the region [" + std::to_string(o.start) + ", " + std::to_string(o.end) +
                          ") must satisfy 0 <= start < end <= " + std::to_string(T) + " (the frame count)");
  }
  check_sampling(o.sampling, m.tmt->config().n_codes);

  c10::InferenceMode inference;
  auto generator = seeded_generator(o.seed);
  GenerateResult result;
  report(0.0, "text");
  auto cond = encode_text(m, o.text, 1, result.warnings);  // [1, Dt]

  RvqVae tokenizer = m.tokenizer;
  const int64_t ds = tokenizer->downsampling();
  auto pair = encode_pair(source.joints, source.rotations);  // [T-1, 262] each, canonical frame
  auto coded = tokenize_motion(tokenizer, m.normalizer, at::stack({pair.person1, pair.person2}));
  const int64_t n = coded.tokens.size(1);
  auto lengths = at::full({1}, n, at::kLong);
  auto merged = crossover_merge(coded.tokens.narrow(0, 0, 1), coded.tokens.narrow(0, 1, 1), lengths, -1);  // [1, 2n, Q]
  // Tokens whose frames meet the region [start, end) (feature frame f is joint frame f).
  const int64_t t0 = std::min(o.start / ds, n - 1);
  const int64_t t1 = std::max(t0 + 1, std::min((std::min(o.end, T - 1) + ds - 1) / ds, n));
  auto editable = at::zeros({1, 2 * n}, at::kBool);
  for (int64_t t = t0; t < t1; ++t) {
    if (o.persons != EditPersons::second) editable[0][2 * t] = true;
    if (o.persons != EditPersons::first) editable[0][2 * t + 1] = true;
  }
  Tmt tmt = m.tmt;
  auto base = sample_base_layer(tmt, cond, lengths, merged.select(2, 0), editable, o.sampling, generator,
                                [&](int64_t i, int64_t I) {
                                  report(0.05 + 0.75 * static_cast<double>(i) / static_cast<double>(I), "tmt");
                                  return true;
                                });
  report(0.8, "trt");
  Trt trt = m.trt;
  auto tokens = sample_residual_layers(trt, cond, lengths, base, merged, editable, o.sampling, generator);
  report(0.95, "decode");
  auto local = decode_pairs(tokenizer, tokens, lengths);                                    // [1, 2, 4n, 262]
  auto absolute = from_root_relative(m.normalizer.denormalize(local), coded.starts.unsqueeze(0));
  report(0.97, "joints");
  auto [canonical, rotations] = motion_of(absolute[0].narrow(1, 0, T - 1));
  auto decoded = from_canonical(canonical, pair.frame);                                    // [2, T, 22, 3]
  rotations.select(2, pelvis).copy_(rotate_from_canonical(rotations.select(2, pelvis), pair.frame));

  Interaction out;
  out.joints = source.joints.clone();
  out.rotations = source.rotations.clone();
  out.contacts = source.contacts.clone();
  for (int p = 0; p < n_persons; ++p) {
    const bool edited = (p == 0 && o.persons != EditPersons::second) || (p == 1 && o.persons != EditPersons::first);
    if (edited) out.joints[p].copy_(blend_region(source.joints[p], decoded[p], o.start, o.end, edit_crossfade_frames));
  }
  auto rebuilt = Interaction::from_motion(out.joints, out.rotations);  // contacts of the new motion
  for (int p = 0; p < n_persons; ++p) {
    const bool edited = (p == 0 && o.persons != EditPersons::second) || (p == 1 && o.persons != EditPersons::first);
    if (!edited) continue;
    out.rotations[p].copy_(blend_rotations(source.rotations[p], rotations[p], o.start, o.end, edit_crossfade_frames));
    out.contacts[p].slice(0, o.start, o.end).copy_(rebuilt.contacts[p].slice(0, o.start, o.end));
  }
  out.fps = source.fps;
  out.text = o.text;
  out.seed = static_cast<int64_t>(o.seed);
  out.validate();
  if (o.refine) {
    report(0.99, "refine");
    RefineOptions r;
    r.first = o.start;
    r.end = o.end;
    r.border_frames = edit_crossfade_frames;
    r.movable = {o.persons != EditPersons::second, o.persons != EditPersons::first};
    out = refine_contacts(out, r);
  }
  result.interactions.push_back(std::move(out));
  report(1.0, "done");
  return result;
}

}  // namespace hitmm
