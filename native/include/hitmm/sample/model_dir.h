// A trained model is a directory: one file per stage plus manifest.json naming them.
//
//   manifest.json  {"format": "hitmm.model", "version": 1, "fps": 30,
//                   "stages": {"tokenizer": "tokenizer.ckpt", "text": "text_encoder.pt",
//                              "tmt": "tmt.ckpt", "trt": "trt.ckpt", "length": "length.ckpt",
//                              "placement": "placement.ckpt"},
//                   "checksums": {"tokenizer.ckpt": "<fnv1a64, 16 hex>", ... every stage file},
//                   "text_encoder": "builtin" | "torchscript",
//                   "recipe": {...how it was trained...}}
// Each stage file checks its own kind and format version when loaded (tokenizer_checkpoint.h,
// stage_files.h, builtin_text_encoder.h); the manifest is checked here, and with it each stage
// file against its checksum (FNV-1a 64 of the whole file, hitmm/core/checked_file.h), so a
// flipped bit in any file, text_encoder.pt included, is refused naming the file. A manifest
// without "checksums" (folders written before they were recorded) loads unchecked;
// scripts/add_model_checksums.py adds them to such a folder.
#pragma once
#include <memory>
#include <string>

#include "hitmm/model/length_estimator.h"
#include "hitmm/model/placement_estimator.h"
#include "hitmm/model/tmt.h"
#include "hitmm/model/trt.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/text/text_encoder.h"
#include "hitmm/tokenizer/rvq_vae.h"

namespace hitmm {

constexpr const char* model_manifest_format = "hitmm.model";
constexpr int model_manifest_version = 1;

struct GeneratorModel {
  std::string dir;
  std::string manifest_json;
  double fps = 30.0;
  RvqVae tokenizer{nullptr};
  Normalizer normalizer;  // the tokenizer's (root-relative form)
  std::unique_ptr<TextEncoder> text;
  Tmt tmt{nullptr};
  Trt trt{nullptr};
  LengthEstimator length{nullptr};
  PlacementEstimator placement{nullptr};
};

// The folder the default model is read from: $HITMM_MODEL_DIR if set, else the bundled model
// (models/default of the source tree or of the installed package).
std::string default_model_dir();

// Loads and cross-checks every stage (codes, layers and condition sizes must agree); IoError /
// FormatError naming the file at fault. Every module is returned in eval mode.
std::shared_ptr<const GeneratorModel> load_model_dir(const std::string& dir);

// Writes manifest.json atomically with the checksum of every stage file (they must already be in dir).
void write_manifest(const std::string& dir, const std::string& text_encoder_kind,
                    const std::string& recipe_json, double fps = 30.0);

}  // namespace hitmm
