// One file per trained generator stage (module_file.h layout: checked header, then a torch
// archive with "config", "metadata" and the weights). Kinds: hitmm.tmt, hitmm.trt, hitmm.length,
// hitmm.placement; format version 1. Loading rebuilds the module from the saved config, checks
// every weight's shape and returns it in eval mode; a file of another kind, version, a corrupted
// or truncated file is a FormatError naming the file.
#pragma once
#include <string>

#include "hitmm/model/length_estimator.h"
#include "hitmm/model/placement_estimator.h"
#include "hitmm/model/tmt.h"
#include "hitmm/model/trt.h"

namespace hitmm {

constexpr int stage_format_version = 1;

// metadata_json: a JSON object (training recipe, steps ...), kept as given.
void save_tmt(const std::string& path, const Tmt& model, const std::string& metadata_json = "{}");
void save_trt(const std::string& path, const Trt& model, const std::string& metadata_json = "{}");
void save_length_estimator(const std::string& path, const LengthEstimator& model,
                           const std::string& metadata_json = "{}");
void save_placement_estimator(const std::string& path, const PlacementEstimator& model,
                              const std::string& metadata_json = "{}");

Tmt load_tmt(const std::string& path);
Trt load_trt(const std::string& path);
LengthEstimator load_length_estimator(const std::string& path);
PlacementEstimator load_placement_estimator(const std::string& path);

}  // namespace hitmm
