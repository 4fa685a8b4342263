#include "hitmm/model/stage_files.h"

#include <nlohmann/json.hpp>

#include "hitmm/core/errors.h"
#include "hitmm/core/module_file.h"

namespace hitmm {

namespace {

void check_metadata(const std::string& metadata_json, const std::string& path) {
  bool ok = false;
  try {
    ok = nlohmann::json::parse(metadata_json).is_object();
  } catch (const std::exception&) {
  }
  if (!ok) throw InvalidArgument(path + ": metadata must be a JSON object, got: " + metadata_json.substr(0, 80));
}

template <typename Holder>
void save_stage(const std::string& path, const char* kind, const Holder& model,
                const std::string& metadata_json) {
  if (!model) throw InvalidArgument(std::string("saving ") + kind + ": the model is empty");
  check_metadata(metadata_json, path);
  write_module_file(path, kind, stage_format_version,
                    {{"config", model->config().to_json()}, {"metadata", metadata_json}}, *model);
}

template <typename Holder, typename Config>
Holder load_stage(const std::string& path, const char* kind) {
  const auto file = ModuleFile::read(path, kind, stage_format_version);
  Holder model(Config::from_json(file.text("config"), path));
  file.load_weights(*model);
  model->eval();
  return model;
}

}  // namespace

void save_tmt(const std::string& path, const Tmt& model, const std::string& metadata_json) {
  save_stage(path, "hitmm.tmt", model, metadata_json);
}
void save_trt(const std::string& path, const Trt& model, const std::string& metadata_json) {
  save_stage(path, "hitmm.trt", model, metadata_json);
}
void save_length_estimator(const std::string& path, const LengthEstimator& model,
                           const std::string& metadata_json) {
  save_stage(path, "hitmm.length", model, metadata_json);
}
void save_placement_estimator(const std::string& path, const PlacementEstimator& model,
                              const std::string& metadata_json) {
  save_stage(path, "hitmm.placement", model, metadata_json);
}

Tmt load_tmt(const std::string& path) { return load_stage<Tmt, TmtConfig>(path, "hitmm.tmt"); }
Trt load_trt(const std::string& path) { return load_stage<Trt, TrtConfig>(path, "hitmm.trt"); }
LengthEstimator load_length_estimator(const std::string& path) {
  return load_stage<LengthEstimator, LengthEstimatorConfig>(path, "hitmm.length");
}
PlacementEstimator load_placement_estimator(const std::string& path) {
  return load_stage<PlacementEstimator, PlacementConfig>(path, "hitmm.placement");
}

}  // namespace hitmm
