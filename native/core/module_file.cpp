#include "hitmm/core/module_file.h"

#include <c10/util/Exception.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include <sstream>
#include <vector>

#include "hitmm/core/checked_file.h"
#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

std::string torch_message(const c10::Error& e) {
  const std::string text = e.what_without_backtrace();
  return text.substr(0, text.find('\n'));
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

struct ModuleFile::Archive {
  torch::serialize::InputArchive archive;
};

void write_module_file(const std::string& path, const std::string& kind, int version,
                       const std::map<std::string, std::string>& texts,
                       const torch::nn::Module& module) {
  std::string payload;
  try {
    torch::serialize::OutputArchive archive;
    for (const auto& [key, value] : texts) archive.write(key, c10::IValue(value));
    torch::serialize::OutputArchive weights(archive.compilation_unit());
    module.save(weights);
    archive.write("model", weights);
    std::ostringstream stream;
    archive.save_to(stream);
    payload = stream.str();
  } catch (const c10::Error& e) {
    throw IoError(path + ": could not serialise the " + kind + " module: " + torch_message(e));
  }
  write_checked_file(path, kind, version, payload);
}

ModuleFile ModuleFile::read(const std::string& path, const std::string& kind, int version) {
  const std::string payload = read_checked_file(path, kind, version);
  ModuleFile file;
  file.path_ = path;
  file.archive_ = std::make_shared<Archive>();
  try {
    file.archive_->archive.load_from(payload.data(), payload.size());
  } catch (const c10::Error& e) {
    throw FormatError(path + ": the payload is not a readable archive (" + torch_message(e) + ")");
  }
  return file;
}

std::string ModuleFile::text(const std::string& key) const {
  c10::IValue value;
  if (!archive_->archive.try_read(key, value) || !value.isString()) {
    throw FormatError(path_ + ": the file has no \"" + key + "\" entry");
  }
  return value.toStringRef();
}

void ModuleFile::load_weights(torch::nn::Module& module) const {
  const auto expected = tensor_specs(module);
  try {
    torch::serialize::InputArchive weights;
    if (!archive_->archive.try_read("model", weights)) {
      throw FormatError(path_ + ": the file has no \"model\" entry");
    }
    module.load(weights);
  } catch (const c10::Error& e) {
    throw FormatError(path_ + ": the weights do not match the config (" + torch_message(e) + ")");
  }
  const auto loaded = tensor_specs(module);
  for (const auto& [name, spec] : expected) {
    const auto& got = loaded.at(name);
    if (got.sizes != spec.sizes || got.dtype != spec.dtype) {
      throw FormatError(path_ + ": weight " + name + " has shape " + sizes_string(got.sizes) + " " +
                        c10::toString(got.dtype) + ", the config needs " +
                        sizes_string(spec.sizes) + " " + c10::toString(spec.dtype));
    }
  }
}

}  // namespace hitmm
