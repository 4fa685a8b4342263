#include "hitmm/tokenizer/tokenizer_checkpoint.h"

#include <nlohmann/json.hpp>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/core/module_file.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

using Json = nlohmann::json;

void save_tokenizer(const std::string& path, const RvqVae& model,
                    const std::string& normalizer_json, const std::string& metadata_json) {
  if (!model) throw InvalidArgument("save_tokenizer: the model is empty");
  Normalizer normalizer;
  try {
    normalizer = Normalizer::from_json(normalizer_json, "the normaliser given to save_tokenizer");
  } catch (const FormatError& e) {
    throw InvalidArgument(e.what());
  }
  if (normalizer.dims() != n_feature_dims) {
    throw InvalidArgument("save_tokenizer: the normaliser has " +
                          std::to_string(normalizer.dims()) + " dims, the tokenizer needs " +
                          std::to_string(n_feature_dims));
  }
  try {
    if (!Json::parse(metadata_json).is_object()) throw InvalidArgument("not an object");
  } catch (const std::exception&) {
    throw InvalidArgument("save_tokenizer: metadata must be a JSON object, got: " +
                          metadata_json.substr(0, 80));
  }

  write_module_file(path, tokenizer_kind, tokenizer_format_version,
                    {{"config", model->config().to_json()},
                     {"normalizer", normalizer.to_json()},
                     {"metadata", metadata_json}},
                    *model);
}

LoadedTokenizer load_tokenizer(const std::string& path) {
  const auto file = ModuleFile::read(path, tokenizer_kind, tokenizer_format_version);
  LoadedTokenizer out;
  out.config = TokenizerConfig::from_json(file.text("config"), path);
  out.normalizer = Normalizer::from_json(file.text("normalizer"), path);
  if (out.normalizer.dims() != n_feature_dims) {
    throw FormatError(path + ": the normaliser has " + std::to_string(out.normalizer.dims()) +
                      " dims, expected " + std::to_string(n_feature_dims));
  }
  out.metadata_json = file.text("metadata");
  out.model = RvqVae(out.config);
  file.load_weights(*out.model);
  out.model->eval();
  return out;
}

}  // namespace hitmm
