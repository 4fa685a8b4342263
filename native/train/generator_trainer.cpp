#include "hitmm/train/generator_trainer.h"

#include <iostream>
#include <filesystem>
#include <functional>
#include <map>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/model/cfg.h"
#include "hitmm/model/crossover.h"
#include "hitmm/model/masking.h"
#include "hitmm/model/transition_splice.h"
#include "hitmm/model/stage_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/runtime.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"
#include "hitmm/train/training_loop.h"
#include "hitmm/train/token_dataset.h"
#include "hitmm/train/train_data.h"
#include "hitmm/train/training_state.h"

namespace hitmm {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using Losses = std::vector<std::pair<std::string, torch::Tensor>>;  // first = the total

// This rank's rows of a global batch, and its share of a loss averaged over the whole batch.
struct Rows {
  Shard shard;
  int64_t batch = 0;
  std::shared_ptr<ProcessGroup> group;
  bool whole() const { return shard.size() == batch; }
  torch::Tensor operator()(const torch::Tensor& t) const { return whole() ? t : t.slice(0, shard.begin, shard.end); }
  std::vector<std::string> operator()(const std::vector<std::string>& v) const {
    return whole() ? v : std::vector<std::string>(v.begin() + shard.begin, v.begin() + shard.end);
  }
  MaskedInput operator()(const MaskedInput& m) const {
    return whole() ? m
                   : MaskedInput{(*this)(m.input), (*this)(m.selected), (*this)(m.replacement), (*this)(m.tau),
                                 (*this)(m.n_masked)};
  }
  // local_mean * local_count / global_count: summed over the ranks, the whole batch's mean.
  torch::Tensor share(const torch::Tensor& local_mean, const torch::Tensor& local_count,
                      const torch::Tensor& global_count) const {
    if (whole()) return local_mean;
    return local_mean * (local_count.to(torch::kDouble) / global_count.to(torch::kDouble).clamp_min(1)).item<double>();
  }
  torch::Tensor global_sum(torch::Tensor local) const {  // a count summed over the ranks
    if (whole()) return local;
    auto t = local.to(torch::kFloat).reshape({1}).clone();
    group->all_reduce_sum(t);
    return t[0];
  }
};

// What differs between stages: the modules trained, the loss of a batch, the files written.
struct Stage {
  std::shared_ptr<torch::nn::Module> modules = std::make_shared<torch::nn::Module>();
  std::function<Losses(const MotionTokenBatch&, at::Generator&, const Rows&)> loss;
  std::function<void(const std::string& metadata)> save;
  std::function<void(uint64_t)> reseed_dropout;
  std::string config_json;
};

std::string in_dir(const std::string& dir, const std::string& file) { return (fs::path(dir) / file).string(); }

template <typename Config>
Config resolve(const std::string& config) {
  if (config == "paper" || config == "default") return Config::named(config);
  return Config::from_json(read_file(config, file_limits::config), config);
}

// Sentence vectors of a frozen text encoder, computed once per distinct caption.
class CondCache {
 public:
  CondCache(BuiltinTextEncoder& text, const std::vector<std::string>& captions) {
    torch::NoGradGuard no_grad;
    text.network()->eval();
    std::vector<std::string> distinct;
    for (const auto& c : captions) {
      if (index_.emplace(c, static_cast<int64_t>(distinct.size())).second) distinct.push_back(c);
    }
    std::vector<torch::Tensor> parts;
    for (size_t i = 0; i < distinct.size(); i += 256) {
      std::vector<std::string> chunk(distinct.begin() + static_cast<long>(i),
                                     distinct.begin() + static_cast<long>(std::min(distinct.size(), i + 256)));
      parts.push_back(text.encode(chunk));
    }
    table_ = torch::cat(parts);  // [distinct, Dt]
  }
  torch::Tensor operator()(const std::vector<std::string>& captions) const {
    std::vector<int64_t> rows;
    for (const auto& c : captions) rows.push_back(index_.at(c));
    return table_.index_select(0, torch::tensor(rows, torch::kLong));
  }

 private:
  std::map<std::string, int64_t> index_;
  torch::Tensor table_;
};

int64_t max_interleaved(const GeneratorTrainOptions& o, int64_t downsampling) {
  return 2 * ((o.max_frames - 1 + downsampling - 1) / downsampling);
}

// A stage file of the --init folder, checked to fit this run's tokenizer and clip length.
void check_init(const std::string& path, int64_t n_codes, int64_t max_tokens, int64_t file_codes,
                int64_t file_max_tokens) {
  if (file_codes != n_codes) {
    throw InvalidArgument("--init: " + path + " predicts " + std::to_string(file_codes) +
                          " codes but the tokenizer has " + std::to_string(n_codes) +
                          "; start from a model trained on the same tokenizer");
  }
  if (file_max_tokens < max_tokens) {
    throw InvalidArgument("--init: " + path + " holds at most " + std::to_string(file_max_tokens) +
                          " tokens but --max-frames needs " + std::to_string(max_tokens));
  }
}

Stage tmt_stage(const GeneratorTrainOptions& o, const TokenDataset& data, int64_t n_codes, int64_t ds) {
  Stage s;
  std::shared_ptr<BuiltinTextEncoder> text;
  Tmt tmt{nullptr};
  if (o.init_from.empty()) {
    auto vocabulary = Vocabulary::build(data.all_captions());
    TextEncoderConfig text_config;
    if (!o.text_config.empty()) text_config = TextEncoderConfig::from_json(read_file(o.text_config, file_limits::config), o.text_config);
    text_config.vocab_size = vocabulary.size();
    text = std::make_shared<BuiltinTextEncoder>(vocabulary, text_config, o.seed);
    auto fresh = resolve<TmtConfig>(o.config);
    fresh.n_codes = n_codes;
    fresh.cond_dim = text->dim();
    fresh.max_tokens = max_interleaved(o, ds);
    fresh.validate();
    tmt = Tmt(fresh);
  } else {
    text = std::make_shared<BuiltinTextEncoder>(BuiltinTextEncoder::load(in_dir(o.init_from, "text_encoder.pt")));
    const std::string path = in_dir(o.init_from, "tmt.ckpt");
    tmt = load_tmt(path);
    check_init(path, n_codes, max_interleaved(o, ds), tmt->config().n_codes, tmt->config().max_tokens);
  }
  const TmtConfig config = tmt->config();
  std::shared_ptr<CondCache> frozen;  // set: the text encoder is not trained, its vectors are cached
  if (o.freeze_text) {
    frozen = std::make_shared<CondCache>(*text, data.all_captions());
  } else {
    s.modules->register_module("text", text->network().ptr());
  }
  s.modules->register_module("tmt", tmt.ptr());
  s.config_json = Json{{"tmt", Json::parse(config.to_json())}, {"text", Json::parse(text->config().to_json())}}.dump();
  s.reseed_dropout = [tmt](uint64_t seed) mutable { tmt->set_dropout_seed(seed); };
  const bool unroll = o.step_unroll;
  MaskingOptions masking;
  masking.region_prob = o.region_masks;
  masking.reaction_prob = o.reaction_masks;
  const double splice = o.splice_masks, partners = o.partner_swaps;
  s.loss = [text, frozen, tmt, config, unroll, masking, splice, partners](const MotionTokenBatch& b, at::Generator& gen,
                                                                          const Rows& rows) mutable {
    // Drawn for the whole batch: splices first, partner swaps on the rows not spliced.
    auto spliced = splice_transitions(b.tokens.select(2, 0), b.lengths, b.swap, gen, splice);
    auto partnered = swap_partners(spliced.tokens, b.lengths, b.swap, gen, partners);
    auto was_spliced = spliced.region.any(1, /*keepdim=*/true);                  // [B, 1]
    auto all_base = at::where(was_spliced, spliced.tokens, partnered.tokens);    // [B, 2n]
    auto region = at::where(was_spliced, spliced.region, partnered.region);      // [B, 2n]
    auto all_masked = mask_for_training(all_base, b.lengths, config.n_codes, gen, masking, {}, region);
    auto drop = rows(sample_cond_drop(all_base.size(0), config.cond_drop_prob, gen));
    auto masked = rows(all_masked);
    auto base = rows(all_base), lengths = rows(b.lengths), swap = rows(b.swap);  // [B_r, ...]
    auto cond = frozen ? (*frozen)(rows(b.captions)) : text->encode(rows(b.captions));  // [B_r, Dt]
    auto logits = tmt(masked.input, lengths, cond, drop, swap);  // [B_r, 2n, n_codes]
    auto loss = rows.share(masked_cross_entropy(logits, base, masked.selected), masked.selected.sum(),
                           all_masked.selected.sum());
    if (unroll) {
      auto second = step_unroll(masked, logits.detach(), lengths, config.n_codes, 1.0 / 12.0);
      auto logits2 = tmt(second.input, lengths, cond, drop, swap);
      auto count = second.selected.sum();
      loss = 0.5 * (loss + rows.share(masked_cross_entropy(logits2, base, second.selected), count,
                                      rows.global_sum(count)));
    }
    torch::NoGradGuard no_grad;
    auto right = logits.argmax(-1).eq(base) & masked.selected;
    auto accuracy = right.sum().to(torch::kFloat) / masked.selected.sum().clamp_min(1).to(torch::kFloat);
    return Losses{{"ce", loss}, {"accuracy", accuracy}};
  };
  s.save = [text, tmt, dir = o.model_dir](const std::string& metadata) {
    text->save(in_dir(dir, "text_encoder.pt"));
    save_tmt(in_dir(dir, "tmt.ckpt"), tmt, metadata);
  };
  return s;
}

Stage trt_stage(const GeneratorTrainOptions& o, const std::shared_ptr<CondCache>& conds, int64_t dt,
                int64_t n_codes, int64_t n_layers, int64_t ds) {
  Stage s;
  Trt trt{nullptr};
  if (o.init_from.empty()) {
    auto fresh = resolve<TrtConfig>(o.config);
    fresh.n_codes = n_codes;
    fresh.n_quantizers = n_layers;
    fresh.cond_dim = dt;
    fresh.max_tokens = max_interleaved(o, ds);
    fresh.validate();
    trt = Trt(fresh);
  } else {
    const std::string path = in_dir(o.init_from, "trt.ckpt");
    trt = load_trt(path);
    check_init(path, n_codes, max_interleaved(o, ds), trt->config().n_codes, trt->config().max_tokens);
    if (trt->config().n_quantizers != n_layers || trt->config().cond_dim != dt) {
      throw InvalidArgument("--init: " + path + " was trained for another tokenizer depth or text encoder");
    }
  }
  const TrtConfig config = trt->config();
  s.modules->register_module("trt", trt.ptr());
  s.config_json = config.to_json();
  s.reseed_dropout = [trt](uint64_t seed) mutable { trt->set_dropout_seed(seed); };
  s.loss = [conds, trt, config](const MotionTokenBatch& b, at::Generator& gen, const Rows& rows) mutable {
    const int64_t B = b.tokens.size(0);
    auto layer = rows(trt->sample_layers(B, gen));  // drawn for the whole batch
    auto drop = rows(sample_cond_drop(B, config.cond_drop_prob, gen));
    auto tokens = rows(b.tokens), lengths = rows(b.lengths);  // [B_r, 2n, Q], [B_r]
    auto logits = trt(tokens, layer, lengths, (*conds)(rows(b.captions)), drop, rows(b.swap));
    auto targets = residual_targets(tokens, layer, lengths);  // [B_r, 2n]
    auto real = interleaved_real_mask(lengths, tokens.size(1));
    auto loss = rows.share(masked_cross_entropy(logits, targets, real), real.sum(), 2 * b.lengths.sum());
    torch::NoGradGuard no_grad;
    auto right = logits.argmax(-1).eq(targets) & real;
    auto accuracy = right.sum().to(torch::kFloat) / real.sum().clamp_min(1).to(torch::kFloat);
    return Losses{{"ce", loss}, {"accuracy", accuracy}};
  };
  s.save = [trt, dir = o.model_dir](const std::string& metadata) { save_trt(in_dir(dir, "trt.ckpt"), trt, metadata); };
  return s;
}

Stage length_stage(const GeneratorTrainOptions& o, const std::shared_ptr<CondCache>& conds, int64_t dt, int64_t ds) {
  Stage s;
  LengthEstimator length{nullptr};
  PlacementEstimator placement{nullptr};
  if (o.init_from.empty()) {
    LengthEstimatorConfig fresh_length;
    fresh_length.cond_dim = dt;
    fresh_length.max_tokens = max_interleaved(o, ds) / 2;
    fresh_length.validate();
    PlacementConfig fresh_placement;
    fresh_placement.cond_dim = dt;
    fresh_placement.inputs = "path";
    length = LengthEstimator(fresh_length);
    placement = PlacementEstimator(fresh_placement);
  } else {
    length = load_length_estimator(in_dir(o.init_from, "length.ckpt"));
    placement = load_placement_estimator(in_dir(o.init_from, "placement.ckpt"));
    if (length->config().cond_dim != dt || placement->config().cond_dim != dt ||
        length->config().max_tokens < max_interleaved(o, ds) / 2) {
      throw InvalidArgument("--init: " + o.init_from + "'s length and placement estimators were trained for "
                            "another text encoder or a shorter --max-frames");
    }
  }
  const LengthEstimatorConfig lc = length->config();
  const PlacementConfig pc = placement->config();
  s.modules->register_module("length", length.ptr());
  s.modules->register_module("placement", placement.ptr());
  s.config_json = Json{{"length", Json::parse(lc.to_json())}, {"placement", Json::parse(pc.to_json())}}.dump();
  s.reseed_dropout = [length, placement](uint64_t seed) mutable {
    length->set_dropout_seed(seed);
    placement->set_dropout_seed(seed + 1);
  };
  s.loss = [conds, length, placement](const MotionTokenBatch& b, at::Generator&, const Rows& rows) mutable {
    auto cond = (*conds)(rows(b.captions));
    auto length_loss = length->loss(cond, rows(b.lengths));
    auto placement_loss = placement->loss(cond, PlacementInput{rows(b.first), rows(b.path)}, rows(b.offset));
    auto n = torch::tensor(static_cast<double>(rows.shard.size())), all = torch::tensor(static_cast<double>(rows.batch));
    return Losses{{"total", rows.share(length_loss + placement_loss, n, all)}, {"length_ce", length_loss},
                  {"placement_m", placement_loss}};
  };
  s.save = [length, placement, dir = o.model_dir](const std::string& metadata) {
    save_length_estimator(in_dir(dir, "length.ckpt"), length, metadata);
    save_placement_estimator(in_dir(dir, "placement.ckpt"), placement, metadata);
  };
  return s;
}

Json run_identity(const GeneratorTrainOptions& o) {
  Json id = {{"stage", stage_name(o.stage)}, {"config", o.config}, {"data", o.data},
          {"steps", o.steps}, {"batch_size", o.batch_size}, {"lr", o.lr}, {"warmup", o.warmup},
          {"weight_decay", o.weight_decay}, {"seed", o.seed}, {"max_frames", o.max_frames},
          {"crop_tokens", o.crop_tokens}, {"step_unroll", o.step_unroll}};
  if (!o.init_from.empty()) id["init_from"] = o.init_from;
  if (o.freeze_text) id["freeze_text"] = true;
  if (o.region_masks > 0) id["region_masks"] = o.region_masks;
  if (o.reaction_masks > 0) id["reaction_masks"] = o.reaction_masks;
  if (o.splice_masks > 0) id["splice_masks"] = o.splice_masks;
  if (o.partner_swaps > 0) id["partner_swaps"] = o.partner_swaps;
  // Runs from before the policy mirrored every clip; their identity has no field.
  if (o.mirror != MirrorPolicy::all) id["mirror"] = mirror_policy_name(o.mirror);
  return id;
}

uint64_t step_seed(uint64_t seed, int64_t step) {
  return seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(step) * 0xBF58476D1CE4E5B9ull + 1;
}

// The --init folder's recipe of this stage (how the starting weights were trained), or null.
Json init_recipe(const GeneratorTrainOptions& o) {
  if (o.init_from.empty()) return nullptr;
  const std::string path = in_dir(o.init_from, "recipe.json");
  if (!fs::exists(path)) return nullptr;
  Json recipe = Json::parse(read_file(path, file_limits::config), nullptr, false);
  if (!recipe.is_object() || !recipe.contains(stage_name(o.stage))) return nullptr;
  return recipe[stage_name(o.stage)];
}

// Adds this stage's run and the tokenizer's (its checkpoint's metadata and config) to recipe.json
// and writes the manifest when every stage file exists.
void update_manifest(const GeneratorTrainOptions& o, const Json& run, const LoadedTokenizer& tokenizer) {
  const std::string recipe_path = in_dir(o.model_dir, "recipe.json");
  Json recipe = fs::exists(recipe_path) ? Json::parse(read_file(recipe_path, file_limits::config)) : Json::object();
  recipe[stage_name(o.stage)] = run;
  Json tokenizer_run = Json::parse(tokenizer.metadata_json, nullptr, false);
  if (!tokenizer_run.is_object()) tokenizer_run = Json::object();
  tokenizer_run["config"] = Json::parse(tokenizer.config.to_json());
  recipe["tokenizer"] = tokenizer_run;
  if (!o.recipe_note.empty()) recipe["note"] = o.recipe_note;
  write_file_atomic(recipe_path, recipe.dump(2) + "\n");
  for (const char* f : {"tokenizer.ckpt", "text_encoder.pt", "tmt.ckpt", "trt.ckpt", "length.ckpt", "placement.ckpt"}) {
    if (!fs::exists(in_dir(o.model_dir, f))) return;
  }
  write_manifest(o.model_dir, "builtin", recipe.dump());
}

}  // namespace

GeneratorStage parse_generator_stage(const std::string& name) {
  if (name == "tmt") return GeneratorStage::tmt;
  if (name == "trt") return GeneratorStage::trt;
  if (name == "length") return GeneratorStage::length;
  throw InvalidArgument("stage \"" + name + "\": allowed are tmt, trt, length");
}

std::string stage_name(GeneratorStage stage) {
  switch (stage) {
    case GeneratorStage::tmt: return "tmt";
    case GeneratorStage::trt: return "trt";
    case GeneratorStage::length: return "length";
  }
  return "?";
}

void GeneratorTrainOptions::validate() const {
  if (data.empty()) throw InvalidArgument("--data: give at least one InterHuman-format folder");
  if (model_dir.empty()) throw InvalidArgument("--model: the model folder (holding tokenizer.ckpt) is required");
  if (steps < 1) throw InvalidArgument("--steps must be >= 1");
  if (batch_size < 1 || batch_size > 4096) throw InvalidArgument("--batch must be in [1, 4096]");
  if (checkpoint_every < 1) throw InvalidArgument("--checkpoint-every must be >= 1");
  if (max_frames < 9 || max_frames > 2001) throw InvalidArgument("--max-frames must be in [9, 2001]");
  if (crop_tokens < 0) throw InvalidArgument("--crop-tokens must be >= 0 (0 = whole clips)");
  // The TMT's shares of edit-like samples: each in [0, 1], only for the TMT.
  auto tmt_share = [this](double share, const std::string& flag) {
    if (!(share >= 0 && share <= 1)) throw InvalidArgument(flag + " must be in [0, 1]");
    if (share > 0 && stage != GeneratorStage::tmt) throw InvalidArgument(flag + ": only for tmt");
  };
  tmt_share(region_masks, "--region-masks");
  if (!(reaction_masks >= 0 && region_masks + reaction_masks <= 1)) {
    throw InvalidArgument("--reaction-masks must be >= 0 with --region-masks + --reaction-masks <= 1");
  }
  tmt_share(reaction_masks, "--reaction-masks");
  tmt_share(splice_masks, "--splice-masks");
  tmt_share(partner_swaps, "--partner-swaps");
  if (freeze_text && (stage != GeneratorStage::tmt || init_from.empty())) {
    throw InvalidArgument("--freeze-text: only for tmt, with --init (the text encoder to keep)");
  }
  if (!init_from.empty() && !text_config.empty()) {
    throw InvalidArgument("--text-config: the text encoder comes from --init " + init_from + "; give one or the other");
  }
  if (!init_from.empty() && !fs::is_directory(init_from)) {
    throw InvalidArgument("--init " + init_from + ": not a folder; give a model folder holding this stage's files");
  }
  if (!init_from.empty() && fs::exists(model_dir) && fs::equivalent(init_from, model_dir)) {
    throw InvalidArgument("--init " + init_from + ": is the --model folder being written; give another one");
  }
  LrSchedule{lr, warmup, steps}.validate();
  dist.validate();
  batch_shard(batch_size, dist);
}

GeneratorTrainResult train_generator_stage(const GeneratorTrainOptions& o) {
  o.validate();
  init_runtime();
  const auto group = ProcessGroup::connect(o.dist);
  const bool main_rank = group->is_main();
  const Rows rows{batch_shard(o.batch_size, o.dist), o.batch_size, group};
  const std::string tokenizer_path = in_dir(o.model_dir, "tokenizer.ckpt");
  auto tokenizer = load_tokenizer(tokenizer_path);
  const int64_t ds = tokenizer.model->downsampling();
  InterHumanDataset train = load_training_data(o.data, "train");
  const TokenDataset tokens = TokenDataset::encode(train, tokenizer.model, tokenizer.normalizer, o.max_frames, o.mirror);

  torch::manual_seed(o.seed);
  Stage stage;
  if (o.stage == GeneratorStage::tmt) {
    stage = tmt_stage(o, tokens, tokenizer.model->n_codes(), ds);
  } else {
    auto text = BuiltinTextEncoder::load(in_dir(o.model_dir, "text_encoder.pt"));
    auto conds = std::make_shared<CondCache>(text, tokens.all_captions());
    if (o.stage == GeneratorStage::trt) {
      stage = trt_stage(o, conds, text.dim(), tokenizer.model->n_codes(), tokenizer.model->n_layers(), ds);
    } else {
      stage = length_stage(o, conds, text.dim(), ds);
    }
  }
  torch::optim::AdamW optimizer(stage.modules->parameters(),
                                torch::optim::AdamWOptions(o.lr).betas({0.9, 0.99}).weight_decay(o.weight_decay));
  GradientReducer reducer(group, stage.modules->parameters());
  at::Generator generator = seeded_generator(o.seed);
  const std::string kind = "hitmm.train." + stage_name(o.stage);
  const std::string state_path = in_dir(o.model_dir, stage_name(o.stage) + ".state");
  const Json identity = run_identity(o);
  int64_t step = 0;
  double seconds_before = 0;  // the wall time of the runs this one resumes
  if (o.resume) {
    for (const auto& orphan : remove_orphaned_temp_files(o.model_dir)) {
      std::cerr << "removed " << orphan << ", a temporary file of an interrupted run\n";
    }
  }
  if (o.resume && fs::exists(state_path)) {
    auto info = load_training_state(state_path, kind, *stage.modules, optimizer, generator);
    if (info.config_json != stage.config_json ||
        Json::parse(info.metadata_json).value("run", Json()) != identity) {
      throw InvalidArgument(state_path + ": was trained with other options or config (" + info.metadata_json +
                            "); resume with the same ones");
    }
    step = info.step;
    seconds_before = info.seconds;
  }
  TrainingLoop loop;
  loop.label = stage_name(o.stage);
  loop.unit = "sequences";
  loop.schedule = LrSchedule{o.lr, o.warmup, o.steps};
  loop.last_step = o.stop_after >= 0 ? std::min(o.stop_after, o.steps) : o.steps;
  loop.batch_size = o.batch_size;
  loop.checkpoint_every = o.checkpoint_every;
  loop.max_minutes = o.max_minutes;
  loop.clip_grad_norm = 1.0;
  loop.show = main_rank && !o.quiet;
  TrainingHooks hooks;
  hooks.step = [&](int64_t at) {
    auto batch = tokens.batch(o.batch_size, o.seed, at, o.stage == GeneratorStage::length ? 0 : o.crop_tokens);
    torch::manual_seed(step_seed(o.seed, at));  // the text encoder's dropout
    stage.reseed_dropout(step_seed(o.seed, at) + 7);
    auto losses = stage.loss(batch, generator, rows);
    StepLoss out{losses.front().second, {}, 1};  // the loss shares summed, the other figures averaged
    for (const auto& [name, value] : losses) out.values.emplace_back(name, value.item<double>());
    return out;
  };
  hooks.save = [&](int64_t steps_done, double seconds) {
    if (!main_rank) return;
    TrainingStateInfo info{kind, stage.config_json, "", Json{{"run", identity}}.dump(), steps_done, seconds};
    save_training_state(state_path, info, *stage.modules, optimizer, generator);
  };
  stage.modules->train();
  const TrainingLoopResult done = run_training_loop(loop, step, seconds_before, *group, optimizer, reducer, hooks);
  GeneratorTrainResult result;
  result.steps_done = done.steps_done;
  result.finished = done.finished;
  result.seconds = done.seconds;
  result.sequences_per_second = done.items_per_second;
  result.last_loss = done.last_loss;
  stage.modules->eval();
  if (!main_rank) return result;
  Json run = {{"run", identity}, {"steps_done", result.steps_done}, {"finished", result.finished},
              {"seconds", result.seconds}, {"last_loss", result.last_loss}};
  const Json init = init_recipe(o);
  if (!init.is_null()) run["init"] = init;
  stage.save(run.dump());
  update_manifest(o, run, tokenizer);
  return result;
}

}  // namespace hitmm
