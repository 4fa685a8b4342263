#include "hitmm/text/builtin_text_encoder.h"

#include <torch/serialize.h>

#include <cstdio>
#include <fstream>
#include <utility>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/file_limits.h"

namespace hitmm {

namespace {

// The vocabulary, once the config is valid and sized for it.
Vocabulary checked(Vocabulary vocabulary, const TextEncoderConfig& config) {
  config.validate();
  if (config.vocab_size != vocabulary.size()) {
    throw InvalidArgument("text encoder config: vocab_size = " + std::to_string(config.vocab_size) +
                          " must equal the vocabulary's size " + std::to_string(vocabulary.size()));
  }
  return vocabulary;
}

std::string read_string(torch::serialize::InputArchive& archive, const std::string& key,
                        const std::string& path) {
  c10::IValue value;
  if (!archive.try_read(key, value) || !value.isString()) {
    throw FormatError(path + ": not a builtin text encoder archive: entry '" + key +
                      "' is missing or not a string");
  }
  return value.toStringRef();
}

}  // namespace

BuiltinTextEncoder::BuiltinTextEncoder(Vocabulary vocabulary, const TextEncoderConfig& config,
                                       uint64_t seed)
    : vocabulary_(checked(std::move(vocabulary), config)), network_(config, seed) {}

torch::Tensor BuiltinTextEncoder::encode_tokens(const TokenBatch& batch) {
  return network_->forward(batch.ids).sentence;  // [B, Dt]
}

TextFeatures BuiltinTextEncoder::features(const std::vector<std::string>& texts) {
  return network_->forward(tokenize(texts).ids);
}

void BuiltinTextEncoder::save(const std::string& path) const {
  torch::serialize::OutputArchive archive;
  archive.write("format", c10::IValue(std::string(kFormat)));
  archive.write("version", c10::IValue(static_cast<int64_t>(kVersion)));
  archive.write("config", c10::IValue(config().to_json()));
  archive.write("vocabulary", c10::IValue(vocabulary_.to_json()));
  torch::serialize::OutputArchive weights;
  network_->save(weights);
  archive.write("weights", weights);
  const std::string temp = path + ".tmp";
  try {
    archive.save_to(temp);
  } catch (const c10::Error& e) {
    std::remove(temp.c_str());
    throw IoError("cannot write '" + path + "': " + e.what_without_backtrace());
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw IoError("cannot write '" + path + "': renaming the temporary file failed");
  }
}

BuiltinTextEncoder BuiltinTextEncoder::load(const std::string& path) {
  check_file_to_read(path, file_limits::checkpoint);
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw FormatError(path + ": not a builtin text encoder archive (" + e.what_without_backtrace() +
                      ")");
  }
  if (read_string(archive, "format", path) != kFormat) {
    throw FormatError(path + ": not a builtin text encoder archive: format is not " +
                      std::string(kFormat));
  }
  c10::IValue version;
  if (!archive.try_read("version", version) || !version.isInt() || version.toInt() != kVersion) {
    throw FormatError(path + ": builtin text encoder version is missing or not " +
                      std::to_string(kVersion));
  }
  auto config = TextEncoderConfig::from_json(read_string(archive, "config", path), path);
  auto vocabulary = Vocabulary::from_json(read_string(archive, "vocabulary", path), path);
  if (config.vocab_size != vocabulary.size()) {
    throw FormatError(path + ": config vocab_size " + std::to_string(config.vocab_size) +
                      " does not match the vocabulary's " + std::to_string(vocabulary.size()) +
                      " entries");
  }
  BuiltinTextEncoder encoder(std::move(vocabulary), config, 0);
  torch::serialize::InputArchive weights;
  if (!archive.try_read("weights", weights)) {
    throw FormatError(path + ": not a builtin text encoder archive: no weights");
  }
  std::vector<std::vector<int64_t>> shapes;
  for (const auto& p : encoder.network_->parameters()) shapes.push_back(p.sizes().vec());
  try {
    encoder.network_->load(weights);
  } catch (const c10::Error& e) {
    throw FormatError(path + ": the weights do not match the config (" +
                      e.what_without_backtrace() + ")");
  }
  auto loaded = encoder.network_->named_parameters();
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    if (loaded[i].value().sizes().vec() != shapes[i]) {
      throw FormatError(path + ": weight " + loaded[i].key() +
                        " has a shape that does not match the config");
    }
  }
  return encoder;
}

}  // namespace hitmm
