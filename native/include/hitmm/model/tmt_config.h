// Hyperparameters of the Temporal Masked Transformer (TMT) and the Temporal Residual Transformer
// (TRT), one flat struct each, with validate() and JSON round trips.
//
// Vocabulary of both: codes 0..n_codes-1 of the tokenizer; the TMT adds [MASK] = n_codes and
// [PAD] = n_codes + 1. max_tokens bounds the INTERLEAVED length 2n (300 frames at x4 -> 150).
// cond_dim is the text layer's sentence-vector size Dt and must match it.
//
// Named configs: "paper" (HiTMM's sizes: TMT 6 layers / 6 heads / 384, TRT 8 / 8 / 384) and
// "default" (sized for a 2-core CPU: TMT 2 / 4 / 128, TRT 2 / 4 / 128, the TRT filling residual
// layers 1-2 only). Where the paper is silent MoMask's choice is used: ff = 4 x latent, dropout
// 0.1, cond dropout 10% (TMT) and 20% (TRT).
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>

namespace hitmm {

struct TmtConfig {
  std::string name = "default";
  int64_t latent = 128;          // model width D
  int64_t layers = 2;            // blocks, each temporal AdaLN attention + interactive attention
  int64_t heads = 4;             // attention heads (latent must be a multiple)
  int64_t ff = 512;              // FFN hidden width
  double dropout = 0.1;          // attention-weight, FFN and residual dropout
  int64_t n_codes = 512;         // codes of the tokenizer's base layer
  int64_t cond_dim = 128;        // text condition Dt (the built-in text encoder's width)
  int64_t max_tokens = 150;      // longest interleaved sequence 2n
  double cond_drop_prob = 0.1;   // training: probability of the null condition (CFG)

  int64_t mask_id() const { return n_codes; }
  int64_t pad_id() const { return n_codes + 1; }
  int64_t vocab_size() const { return n_codes + 2; }

  void validate() const;  // InvalidArgument naming the field and its allowed range
  std::string to_json() const;  // every field, always
  // Missing fields keep their defaults; unknown fields or wrong types are a FormatError naming
  // source_name and the field; out-of-range values an InvalidArgument.
  static TmtConfig from_json(const std::string& text, const std::string& source_name);
  static TmtConfig paper();
  static TmtConfig default_config();
  static TmtConfig named(const std::string& name);  // "paper" or "default"
};

struct TrtConfig {
  std::string name = "default";
  int64_t latent = 128;
  int64_t layers = 2;
  int64_t heads = 4;
  int64_t ff = 512;
  double dropout = 0.1;
  int64_t n_codes = 512;         // codes per quantizer layer
  int64_t n_quantizers = 6;      // Q = V + 1 layers of the tokenizer; the TRT predicts 1..V
  int64_t cond_dim = 128;
  int64_t max_tokens = 150;      // longest interleaved sequence 2n (the 2 prefix tokens excluded)
  double cond_drop_prob = 0.2;
  // The residual layers the TRT learns and fills: 1..filled_layers (0 = all V, the paper's; the
  // default config's: 2). Layers above stay absent (-1), which the tokenizer's decoder reads as its
  // quantizer dropout taught it (bench/results/trt_layers.md). Missing from older configs: 0.
  int64_t filled_layers = 0;

  int64_t top_layer() const {  // the highest layer filled, in [1, V]
    return filled_layers == 0 ? n_quantizers - 1 : std::min(filled_layers, n_quantizers - 1);
  }

  void validate() const;
  std::string to_json() const;
  static TrtConfig from_json(const std::string& text, const std::string& source_name);
  static TrtConfig paper();
  static TrtConfig default_config();
  static TrtConfig named(const std::string& name);
};

bool operator==(const TmtConfig& a, const TmtConfig& b);
bool operator==(const TrtConfig& a, const TrtConfig& b);

}  // namespace hitmm
