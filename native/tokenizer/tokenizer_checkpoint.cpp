#include "hitmm/tokenizer/tokenizer_checkpoint.h"

#include <c10/util/Exception.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "hitmm/motion/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/tensor_checks.h"

namespace hitmm {

namespace {

using Json = nlohmann::json;

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string torch_message(const c10::Error& e) { return first_line(e.what_without_backtrace()); }

std::string read_string(torch::serialize::InputArchive& archive, const std::string& key,
                        const std::string& path) {
  c10::IValue value;
  if (!archive.try_read(key, value) || !value.isString()) {
    throw FormatError(path + ": the tokenizer file has no \"" + key + "\" entry");
  }
  return value.toStringRef();
}

struct TensorSpec {
  std::vector<int64_t> sizes;
  c10::ScalarType dtype;
};

std::map<std::string, TensorSpec> tensor_specs(const torch::nn::Module& module) {
  std::map<std::string, TensorSpec> specs;
  for (const auto& p : module.named_parameters()) {
    specs[p.key()] = {p.value().sizes().vec(), p.value().scalar_type()};
  }
  for (const auto& b : module.named_buffers()) {
    specs[b.key()] = {b.value().sizes().vec(), b.value().scalar_type()};
  }
  return specs;
}

std::string sizes_string(const std::vector<int64_t>& sizes) {
  std::string s = "[";
  for (size_t i = 0; i < sizes.size(); ++i) s += (i ? ", " : "") + std::to_string(sizes[i]);
  return s + "]";
}

}  // namespace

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

  std::string payload;
  try {
    torch::serialize::OutputArchive archive;
    archive.write("config", c10::IValue(model->config().to_json()));
    archive.write("normalizer", c10::IValue(normalizer.to_json()));
    archive.write("metadata", c10::IValue(metadata_json));
    torch::serialize::OutputArchive weights(archive.compilation_unit());
    model->save(weights);
    archive.write("model", weights);
    std::ostringstream stream;
    archive.save_to(stream);
    payload = stream.str();
  } catch (const c10::Error& e) {
    throw IoError(path + ": could not serialise the tokenizer: " + torch_message(e));
  }

  write_checked_file(path, tokenizer_kind, tokenizer_format_version, payload);
}

LoadedTokenizer load_tokenizer(const std::string& path) {
  const std::string payload = read_checked_file(path, tokenizer_kind, tokenizer_format_version);
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(payload.data(), payload.size());
  } catch (const c10::Error& e) {
    throw FormatError(path + ": the payload is not a readable archive (" + torch_message(e) + ")");
  }
  LoadedTokenizer out;
  out.config = TokenizerConfig::from_json(read_string(archive, "config", path), path);
  out.normalizer = Normalizer::from_json(read_string(archive, "normalizer", path), path);
  if (out.normalizer.dims() != n_feature_dims) {
    throw FormatError(path + ": the normaliser has " + std::to_string(out.normalizer.dims()) +
                      " dims, expected " + std::to_string(n_feature_dims));
  }
  out.metadata_json = read_string(archive, "metadata", path);

  out.model = RvqVae(out.config);
  const auto expected = tensor_specs(*out.model);
  try {
    torch::serialize::InputArchive weights;
    if (!archive.try_read("model", weights)) {
      throw FormatError(path + ": the tokenizer file has no \"model\" entry");
    }
    out.model->load(weights);
  } catch (const c10::Error& e) {
    throw FormatError(path + ": the weights do not match the config (" + torch_message(e) + ")");
  }
  const auto loaded = tensor_specs(*out.model);
  for (const auto& [name, spec] : expected) {
    const auto& got = loaded.at(name);
    if (got.sizes != spec.sizes || got.dtype != spec.dtype) {
      throw FormatError(path + ": weight " + name + " has shape " + sizes_string(got.sizes) + " " +
                        c10::toString(got.dtype) + ", the config needs " +
                        sizes_string(spec.sizes) + " " + c10::toString(spec.dtype));
    }
  }
  out.model->eval();
  return out;
}

}  // namespace hitmm
