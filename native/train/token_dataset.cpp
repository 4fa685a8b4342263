#include "hitmm/train/token_dataset.h"

#include <ATen/ATen.h>
#include <c10/core/InferenceMode.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "hitmm/data/augment.h"
#include "hitmm/model/crossover.h"
#include "hitmm/model/placement_estimator.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/tokenizer/motion_tokenizer.h"

namespace hitmm {

namespace {

uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ull ^ (b + 0x7F4A7C15ull + (a << 6) + (a >> 2));
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ull;
  return x ^ (x >> 29);
}

TokenClip encode_clip(const at::Tensor& joints, const at::Tensor& rotations, std::vector<std::string> captions,
                      RvqVae& tokenizer, const Normalizer& normalizer) {
  auto pair = encode_pair(joints, rotations);
  auto features = at::stack({pair.person1, pair.person2});  // [2, T-1, 262]
  auto coded = tokenize_motion(tokenizer, normalizer, features);
  TokenClip clip;
  clip.tokens = coded.tokens;                                                       // [2, n, Q]
  // Frame 0 as the decoder gives it back, the form the placement estimator is fed at generation
  // time (the raw frame differs from it by up to 0.6 std in some channels, measured, which the
  // estimator fitted to the raw frames does not survive).
  const auto decoded = tokenizer->decode(coded.tokens).unsqueeze(0);                 // [1, 2, 4n, 262]
  const auto placement = placement_input(normalizer, decoded, at::full({1}, features.size(1), at::kLong));
  clip.first = placement.first[0];                                                    // [2, 262]
  clip.path = placement.path[0];                                                      // [2, K, 68]
  clip.offset = coded.starts[1] - coded.starts[0];                                  // [2]
  clip.captions = std::move(captions);
  return clip;
}

}  // namespace

TokenDataset TokenDataset::encode(const InterHumanDataset& data, RvqVae& tokenizer,
                                  const Normalizer& normalizer, int64_t max_frames, MirrorPolicy mirror) {
  c10::InferenceMode guard;
  TokenDataset out;
  for (const auto& clip : data.clips()) {
    const int64_t T = std::min(clip.n_frames(), max_frames);
    auto joints = clip.joints.narrow(1, 0, T), rotations = clip.rotations.narrow(1, 0, T);
    out.clips_.push_back(encode_clip(joints, rotations, clip.captions, tokenizer, normalizer));
    if (!mirrors_clip(mirror, clip.captions)) continue;
    std::vector<std::string> mirrored;
    for (const auto& c : clip.captions) mirrored.push_back(mirror_caption(c));
    out.clips_.push_back(encode_clip(mirror_joints(joints), mirror_rotations(rotations), mirrored,
                                     tokenizer, normalizer));
  }
  return out;
}

std::vector<std::string> TokenDataset::all_captions() const {
  std::vector<std::string> out;
  for (const auto& c : clips_) out.insert(out.end(), c.captions.begin(), c.captions.end());
  return out;
}

MotionTokenBatch TokenDataset::batch(int64_t batch_size, uint64_t seed, int64_t index, int64_t crop,
                                     double swap_probability) const {
  if (clips_.empty()) throw InvalidArgument("the token dataset is empty");
  if (batch_size < 1) throw InvalidArgument("batch size must be >= 1");
  const int64_t N = static_cast<int64_t>(clips_.size());
  std::vector<at::Tensor> chosen;  // [2, n_i, Q] each
  std::vector<const TokenClip*> clips;
  std::vector<int64_t> lengths;
  std::vector<bool> swaps;
  MotionTokenBatch out;
  for (int64_t i = 0; i < batch_size; ++i) {
    const int64_t position = index * batch_size + i;
    const int64_t epoch = position / N;
    std::vector<int64_t> order(static_cast<size_t>(N));
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 shuffle(mix(seed, static_cast<uint64_t>(epoch)));
    std::shuffle(order.begin(), order.end(), shuffle);
    const auto& clip = clips_[static_cast<size_t>(order[static_cast<size_t>(position % N)])];
    std::mt19937_64 rng(mix(mix(seed, 0x544f4bull), static_cast<uint64_t>(position)));
    const auto pick = std::uniform_int_distribution<size_t>(0, clip.captions.size() - 1)(rng);
    out.captions.push_back(clip.captions[pick]);
    swaps.push_back(std::uniform_real_distribution<double>(0, 1)(rng) < swap_probability);
    at::Tensor t = clip.tokens;
    if (crop > 0 && t.size(1) > crop) {
      const int64_t start = std::uniform_int_distribution<int64_t>(0, t.size(1) - crop)(rng);
      t = t.narrow(1, start, crop);
    }
    chosen.push_back(t);
    clips.push_back(&clip);
    lengths.push_back(t.size(1));
  }
  const int64_t n = *std::max_element(lengths.begin(), lengths.end());
  const int64_t Q = chosen.front().size(2);
  auto a = at::full({batch_size, n, Q}, -1, at::kLong), b = at::full({batch_size, n, Q}, -1, at::kLong);
  out.swap = at::zeros({batch_size}, at::kBool);
  std::vector<at::Tensor> first, path, offset;
  for (int64_t i = 0; i < batch_size; ++i) {
    const auto& t = chosen[static_cast<size_t>(i)];  // [2, n_i, Q]
    a[i].narrow(0, 0, t.size(1)).copy_(t[0]);
    b[i].narrow(0, 0, t.size(1)).copy_(t[1]);
    out.swap[i] = static_cast<bool>(swaps[static_cast<size_t>(i)]);
    first.push_back(clips[static_cast<size_t>(i)]->first);
    path.push_back(clips[static_cast<size_t>(i)]->path);
    offset.push_back(clips[static_cast<size_t>(i)]->offset);
  }
  out.lengths = at::tensor(lengths, at::kLong);
  out.tokens = crossover_merge(a, b, out.lengths, -1, out.swap);  // [B, 2n, Q]
  out.first = at::stack(first);
  out.path = at::stack(path);
  out.offset = at::stack(offset);
  return out;
}

}  // namespace hitmm
