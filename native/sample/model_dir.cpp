#include "hitmm/sample/model_dir.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "hitmm/model/stage_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/checked_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/text/torchscript_text_encoder.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"

namespace hitmm {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const char* const stage_names[] = {"tokenizer", "text", "tmt", "trt", "length", "placement"};

// Whether `path` exists; IoError naming it when the question cannot be answered (a symlink loop,
// a name too long, a component that is a file).
bool path_exists(const std::string& path, const std::string& what) {
  std::error_code error;
  const bool exists = fs::exists(path, error);
  if (error) throw IoError("cannot open " + what + " '" + path + "': " + error.message());
  return exists;
}

const Json& field(const Json& manifest_json, const std::string& key, Json::value_t type, const char* type_name,
                  const std::string& manifest) {
  const auto it = manifest_json.find(key);
  if (it == manifest_json.end() || it->type() != type) {
    throw FormatError(manifest + ": \"" + key + "\" must be " + type_name);
  }
  return *it;
}

std::string stage_path(const std::string& dir, const Json& stages, const std::string& name,
                       const std::string& manifest) {
  if (!stages.contains(name) || !stages.at(name).is_string()) {
    throw FormatError(manifest + ": \"stages\" has no \"" + name + "\" file name");
  }
  const auto path = (fs::path(dir) / stages.at(name).get<std::string>()).string();
  if (!path_exists(path, "the " + name + " stage file")) {
    throw IoError(manifest + ": the " + name + " stage file " + path + " does not exist");
  }
  return path;
}

std::string file_checksum(const std::string& path) {
  return fnv1a64_hex(read_file(path, file_limits::checkpoint));
}

// Compares the files of the named stages with the checksums the manifest records for them
// ("checksums": {file: fnv1a64}); a manifest without "checksums" (written before they were
// recorded) is accepted.
void check_stage_checksums(const std::string& dir, const Json& j, const Json& stages, const std::string& manifest,
                           const std::vector<const char*>& names) {
  const auto checksums = j.find("checksums");
  if (checksums == j.end()) return;
  if (!checksums->is_object()) throw FormatError(manifest + ": \"checksums\" must be an object {file: fnv1a64}");
  for (const char* name : names) {
    const std::string file = stages.at(name).get<std::string>();
    const auto expected = checksums->find(file);
    if (expected == checksums->end() || !expected->is_string()) {
      throw FormatError(manifest + ": \"checksums\" has no checksum for the " + std::string(name) + " stage file " + file);
    }
    const std::string path = (fs::path(dir) / file).string();
    if (file_checksum(path) != expected->get<std::string>()) {
      throw FormatError(path + ": the file is corrupted or was replaced (its checksum does not match " + manifest +
                        "; retrain the stage or restore the folder)");
    }
  }
}

void expect_equal(int64_t a, int64_t b, const std::string& what, const std::string& manifest) {
  if (a != b) {
    throw FormatError(manifest + ": the stages do not fit together: " + what + " (" +
                      std::to_string(a) + " vs " + std::to_string(b) + ")");
  }
}

}  // namespace

std::string default_model_dir() {
  if (const char* env = std::getenv("HITMM_MODEL_DIR"); env && *env) return env;
  return HITMM_DEFAULT_MODEL_DIR;
}

std::shared_ptr<const GeneratorModel> load_model_dir(const std::string& dir) {
  const std::string manifest = (fs::path(dir) / "manifest.json").string();
  if (!path_exists(manifest, "the model manifest")) {
    throw IoError(dir + ": not a hitmm model folder (no manifest.json); train one with "
                  "scripts/train_default_model.sh or name another folder");
  }
  Json j;
  try {
    j = Json::parse(read_file(manifest, file_limits::manifest));
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number too large
    throw FormatError(manifest + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw FormatError(manifest + ": not a JSON object");
  if (j.value("format", Json()) != model_manifest_format) {
    throw FormatError(manifest + ": \"format\" must be \"" + model_manifest_format + "\"");
  }
  if (j.value("version", Json()) != model_manifest_version) {
    throw FormatError(manifest + ": version " + j.value("version", Json()).dump() +
                      " is not supported (this build reads version " +
                      std::to_string(model_manifest_version) + ")");
  }
  const Json stages = j.contains("stages") ? field(j, "stages", Json::value_t::object, "an object", manifest)
                                           : Json::object();
  for (const char* name : stage_names) stage_path(dir, stages, name, manifest);
  auto model = std::make_shared<GeneratorModel>();
  model->dir = dir;
  model->manifest_json = j.dump(2, ' ', false, Json::error_handler_t::replace);
  if (j.contains("fps")) {
    const Json& fps = j["fps"];
    if (!fps.is_number() || !(fps.get<double>() > 0.0) || fps.get<double>() > 1000.0) {
      throw FormatError(manifest + ": \"fps\" = " + fps.dump() + " must be a number in (0, 1000]");
    }
    model->fps = fps.get<double>();
  }
  std::string text_encoder = "builtin";
  if (j.contains("text_encoder")) {
    text_encoder = field(j, "text_encoder", Json::value_t::string, "\"builtin\" or \"torchscript\"", manifest)
                       .get<std::string>();
  }
  // text_encoder.pt has no checksum of its own: checked before torch reads it. The .ckpt files check
  // their own checksums; the manifest's, after the cross-checks below, catch one replaced by a
  // file of another model.
  check_stage_checksums(dir, j, stages, manifest, {"text"});
  auto tok = load_tokenizer(stage_path(dir, stages, "tokenizer", manifest));
  model->tokenizer = tok.model;
  model->normalizer = tok.normalizer;
  const std::string text_path = stage_path(dir, stages, "text", manifest);
  if (text_encoder == "torchscript") {
    TorchScriptEncoderOptions o;
    o.module_path = text_path;
    model->text = TorchScriptTextEncoder::load(o);
  } else {
    auto text = std::make_unique<BuiltinTextEncoder>(BuiltinTextEncoder::load(text_path));
    text->network()->eval();
    model->text = std::move(text);
  }
  model->tmt = load_tmt(stage_path(dir, stages, "tmt", manifest));
  model->trt = load_trt(stage_path(dir, stages, "trt", manifest));
  model->length = load_length_estimator(stage_path(dir, stages, "length", manifest));
  model->placement = load_placement_estimator(stage_path(dir, stages, "placement", manifest));

  const auto& q = tok.config.quantizer;
  expect_equal(model->tmt->config().n_codes, q.n_codes, "TMT codes vs tokenizer codes", manifest);
  expect_equal(model->trt->config().n_codes, q.n_codes, "TRT codes vs tokenizer codes", manifest);
  expect_equal(model->trt->config().n_quantizers, q.n_layers, "TRT layers vs tokenizer layers", manifest);
  const int64_t dt = model->text->dim();
  expect_equal(model->tmt->config().cond_dim, dt, "TMT cond_dim vs text width", manifest);
  expect_equal(model->trt->config().cond_dim, dt, "TRT cond_dim vs text width", manifest);
  expect_equal(model->length->config().cond_dim, dt, "length cond_dim vs text width", manifest);
  expect_equal(model->placement->config().cond_dim, dt, "placement cond_dim vs text width", manifest);
  check_stage_checksums(dir, j, stages, manifest, {"tokenizer", "tmt", "trt", "length", "placement"});
  return model;
}

void write_manifest(const std::string& dir, const std::string& text_encoder_kind,
                    const std::string& recipe_json, double fps) {
  Json stages = Json::object();
  Json checksums = Json::object();
  const char* const files[] = {"tokenizer.ckpt", "text_encoder.pt", "tmt.ckpt",
                               "trt.ckpt",       "length.ckpt",     "placement.ckpt"};
  for (size_t i = 0; i < 6; ++i) {
    stages[stage_names[i]] = files[i];
    checksums[files[i]] = file_checksum((fs::path(dir) / files[i]).string());
  }
  Json j = {{"format", model_manifest_format}, {"version", model_manifest_version}, {"fps", fps},
            {"stages", stages}, {"checksums", checksums}, {"text_encoder", text_encoder_kind},
            {"recipe", Json::parse(recipe_json)}};
  write_file_atomic((fs::path(dir) / "manifest.json").string(), j.dump(2) + "\n");
}

}  // namespace hitmm
