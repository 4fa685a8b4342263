// One file per trained tokenizer, written atomically (temporary file, then rename).
//
// Layout:
//   line 1   JSON header: {"kind": "hitmm.tokenizer", "format_version": 1,
//                          "payload_bytes": N, "payload_fnv1a64": "<16 hex digits>"}
//   then     N bytes of payload: a torch::serialize archive holding
//              "config"      string, TokenizerConfig::to_json()
//              "normalizer"  string, Normalizer::to_json() of the features' statistics
//              "metadata"    string, a JSON object chosen by the caller (steps, dataset, ...)
//              "model"       the RvqVae's parameters and buffers under their module names
//                            (encoder.conv_in.weight, quantizer.layers.0.code_count, ...)
// The checksum covers the whole payload, so a corrupted or truncated file is always refused.
#pragma once
#include <string>

#include "hitmm/core/checked_file.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/tokenizer/rvq_vae.h"
#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm {

constexpr const char* tokenizer_kind = "hitmm.tokenizer";
// Version 2: the normaliser and the model are in the root-relative feature form (root_relative.h).
constexpr int tokenizer_format_version = 2;

struct LoadedTokenizer {
  RvqVae model{nullptr};   // in eval mode
  TokenizerConfig config;  // = model->config()
  Normalizer normalizer;
  std::string metadata_json;
};

// The config saved is model->config(). normalizer_json must be a Normalizer JSON of 262 dims and
// metadata_json a JSON object (InvalidArgument otherwise); IoError if the file cannot be written.
void save_tokenizer(const std::string& path, const RvqVae& model,
                    const std::string& normalizer_json, const std::string& metadata_json = "{}");

// FormatError naming the file and the problem (wrong kind or version, truncated, corrupted,
// weights that do not match the config); IoError if it cannot be read.
LoadedTokenizer load_tokenizer(const std::string& path);

}  // namespace hitmm
