#include "hitmm/sample/model_dir.h"

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "hitmm/model/stage_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/text/torchscript_text_encoder.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"

namespace hitmm {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const char* const stage_names[] = {"tokenizer", "text", "tmt", "trt", "length", "placement"};

std::string stage_path(const std::string& dir, const Json& stages, const std::string& name,
                       const std::string& manifest) {
  if (!stages.contains(name) || !stages.at(name).is_string()) {
    throw FormatError(manifest + ": \"stages\" has no \"" + name + "\" file name");
  }
  const auto path = (fs::path(dir) / stages.at(name).get<std::string>()).string();
  if (!fs::exists(path)) throw IoError(manifest + ": the " + name + " stage file " + path + " does not exist");
  return path;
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
  if (!fs::exists(manifest)) {
    throw IoError(dir + ": not a hitmm model folder (no manifest.json); train one with "
                  "scripts/train_default_model.sh or name another folder");
  }
  Json j;
  try {
    j = Json::parse(read_file(manifest));
  } catch (const Json::parse_error& e) {
    throw FormatError(manifest + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != model_manifest_format) {
    throw FormatError(manifest + ": \"format\" must be \"" + model_manifest_format + "\"");
  }
  if (j.value("version", -1) != model_manifest_version) {
    throw FormatError(manifest + ": version " + j.value("version", Json(-1)).dump() +
                      " is not supported (this build reads version " +
                      std::to_string(model_manifest_version) + ")");
  }
  const Json stages = j.value("stages", Json::object());
  auto model = std::make_shared<GeneratorModel>();
  model->dir = dir;
  model->manifest_json = j.dump(2);
  model->fps = j.value("fps", 30.0);
  auto tok = load_tokenizer(stage_path(dir, stages, "tokenizer", manifest));
  model->tokenizer = tok.model;
  model->normalizer = tok.normalizer;
  const std::string text_path = stage_path(dir, stages, "text", manifest);
  if (j.value("text_encoder", "builtin") == "torchscript") {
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
  return model;
}

void write_manifest(const std::string& dir, const std::string& text_encoder_kind,
                    const std::string& recipe_json, double fps) {
  Json stages = Json::object();
  const char* const files[] = {"tokenizer.ckpt", "text_encoder.pt", "tmt.ckpt",
                               "trt.ckpt",       "length.ckpt",     "placement.ckpt"};
  for (size_t i = 0; i < 6; ++i) stages[stage_names[i]] = files[i];
  Json j = {{"format", model_manifest_format}, {"version", model_manifest_version}, {"fps", fps},
            {"stages", stages}, {"text_encoder", text_encoder_kind},
            {"recipe", Json::parse(recipe_json)}};
  write_file_atomic((fs::path(dir) / "manifest.json").string(), j.dump(2) + "\n");
}

}  // namespace hitmm
