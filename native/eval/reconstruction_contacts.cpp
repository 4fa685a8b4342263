#include "hitmm/eval/reconstruction_contacts.h"

#include <torch/torch.h>

#include <algorithm>

#include "hitmm/core/errors.h"
#include "hitmm/data/contact_specs.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/tokenizer/motion_tokenizer.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"

namespace hitmm {

void ReconstructionContactOptions::validate() const {
  if (tokenizer.empty()) throw InvalidArgument("tokenizer: give a tokenizer.ckpt");
  if (data.empty()) throw InvalidArgument("data: give a data folder");
  if (max_clips < 1) throw InvalidArgument("max_clips = " + std::to_string(max_clips) + " is not allowed: >= 1");
  if (layers < 0) throw InvalidArgument("layers = " + std::to_string(layers) + " is not allowed: >= 0 (0: all)");
}

ReconstructionContacts reconstruction_contacts(const ReconstructionContactOptions& o) {
  o.validate();
  auto tok = load_tokenizer(o.tokenizer);
  const int64_t Q = tok.config.quantizer.n_layers;
  if (o.layers > Q) {
    throw InvalidArgument("layers = " + std::to_string(o.layers) + " is not allowed: the tokenizer has " +
                          std::to_string(Q) + " layers");
  }
  DatasetOptions d;
  d.root = o.data;
  d.split = o.split;
  d.max_clips = o.max_clips;
  const auto data = InterHumanDataset::load(d);
  const DataKinds kinds = read_data_kinds(o.data);
  const auto specs = derive_contact_specs({o.data});
  torch::NoGradGuard no_grad;
  ReconstructionContacts out;
  out.layers = o.layers == 0 ? Q : o.layers;
  std::vector<ClipAccuracy> graded;
  double joint_err = 0, local_err = 0, world_err = 0;
  int64_t contact_clips = 0, contact_hits = 0;
  for (const auto& clip : data.clips()) {
    const auto pair = encode_pair(clip.joints, clip.rotations);
    const auto features = torch::stack({pair.person1, pair.person2});  // [2, T-1, 262] person 1's frame
    const auto coded = tokenize_motion(tok.model, tok.normalizer, features);
    const auto back = detokenize_motion(tok.model, tok.normalizer, coded.tokens.narrow(-1, 0, out.layers),
                                        coded.starts)
                          .narrow(1, 0, features.size(1));  // [2, T-1, 262]
    const auto a = decode_features(back[0]).positions, b = decode_features(back[1]).positions;
    const auto ga = decode_features(pair.person1).positions, gb = decode_features(pair.person2).positions;
    const auto made = torch::stack({a, b}), truth = torch::stack({ga, gb});  // [2, T, 22, 3]
    joint_err += (made - truth).norm(2, -1).mean().item<double>();
    const auto wrists = torch::tensor({int64_t{l_wrist}, int64_t{r_wrist}});
    const auto local = [&](const at::Tensor& j) {  // [2, T, 22, 3] -> wrists relative to the pelvis
      return j.index_select(2, wrists) - j.select(2, pelvis).unsqueeze(2);
    };
    local_err += (local(made) - local(truth)).norm(2, -1).mean().item<double>();
    world_err += (made.index_select(2, wrists) - truth.index_select(2, wrists)).norm(2, -1).mean().item<double>();
    const std::string kind = kinds.kind(clip.id);
    const auto spec = specs.find(kind);
    graded.push_back(grade_interaction(made, truth, kind, spec == specs.end() ? nullptr : &spec->second));
    if (graded.back().contact_kind) {
      ++contact_clips;
      contact_hits += graded.back().contact.happened ? 1 : 0;
    }
  }
  out.clips = static_cast<int64_t>(data.clips().size());
  const double n = static_cast<double>(std::max<int64_t>(1, out.clips));
  out.mpjpe_mm = 1000 * joint_err / n;
  out.wrist_local_mm = 1000 * local_err / n;
  out.wrist_world_mm = 1000 * world_err / n;
  out.contact_rate = contact_clips > 0 ? static_cast<double>(contact_hits) / static_cast<double>(contact_clips) : 0;
  out.kinds = summarize_accuracy(graded);
  return out;
}

}  // namespace hitmm
