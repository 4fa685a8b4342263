#include "hitmm/train/training_state.h"

#include <sstream>

#include <ATen/CPUGeneratorImpl.h>
#include <c10/util/Exception.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include "hitmm/core/checked_file.h"
#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

constexpr int training_state_version = 1;

std::string first_line(const char* text) {
  std::string s(text);
  return s.substr(0, s.find('\n'));
}

std::string read_string(torch::serialize::InputArchive& archive, const std::string& key,
                        const std::string& path) {
  c10::IValue value;
  if (!archive.try_read(key, value) || !value.isString()) {
    throw FormatError(path + ": the training state has no \"" + key + "\" entry");
  }
  return value.toStringRef();
}

void open_archive(torch::serialize::InputArchive& archive, const std::string& payload,
                  const std::string& path) {
  try {
    archive.load_from(payload.data(), payload.size());
  } catch (const c10::Error& e) {
    throw FormatError(path + ": not a readable archive (" + first_line(e.what_without_backtrace()) + ")");
  }
}

TrainingStateInfo read_info(torch::serialize::InputArchive& archive, const std::string& path,
                            const std::string& kind) {
  TrainingStateInfo info;
  info.kind = kind;
  info.config_json = read_string(archive, "config", path);
  info.normalizer_json = read_string(archive, "normalizer", path);
  info.metadata_json = read_string(archive, "metadata", path);
  c10::IValue step;
  if (!archive.try_read("step", step) || !step.isInt() || step.toInt() < 0) {
    throw FormatError(path + ": the training state has no valid \"step\" entry");
  }
  info.step = step.toInt();
  c10::IValue seconds;  // absent from states written before it was kept: 0
  if (archive.try_read("seconds", seconds) && seconds.isDouble()) info.seconds = seconds.toDouble();
  return info;
}

}  // namespace

void save_training_state(const std::string& path, const TrainingStateInfo& info,
                         const torch::nn::Module& model, const torch::optim::Optimizer& optimizer,
                         const at::Generator& generator) {
  std::string payload;
  try {
    torch::serialize::OutputArchive archive;
    archive.write("config", c10::IValue(info.config_json));
    archive.write("normalizer", c10::IValue(info.normalizer_json));
    archive.write("metadata", c10::IValue(info.metadata_json));
    archive.write("step", c10::IValue(info.step));
    archive.write("seconds", c10::IValue(info.seconds));
    archive.write("generator", generator.get_state());
    torch::serialize::OutputArchive weights(archive.compilation_unit());
    model.save(weights);
    archive.write("model", weights);
    torch::serialize::OutputArchive optim(archive.compilation_unit());
    optimizer.save(optim);
    archive.write("optimizer", optim);
    std::ostringstream stream;
    archive.save_to(stream);
    payload = stream.str();
  } catch (const c10::Error& e) {
    throw IoError(path + ": could not serialise the training state: " +
                  first_line(e.what_without_backtrace()));
  }
  write_checked_file(path, info.kind, training_state_version, payload);
}

TrainingStateInfo peek_training_state(const std::string& path, const std::string& kind) {
  const std::string payload = read_checked_file(path, kind, training_state_version);
  torch::serialize::InputArchive archive;
  open_archive(archive, payload, path);
  return read_info(archive, path, kind);
}

TrainingStateInfo load_training_state(const std::string& path, const std::string& kind,
                                      torch::nn::Module& model, torch::optim::Optimizer& optimizer,
                                      at::Generator& generator) {
  const std::string payload = read_checked_file(path, kind, training_state_version);
  torch::serialize::InputArchive archive;
  open_archive(archive, payload, path);
  TrainingStateInfo info = read_info(archive, path, kind);
  try {
    torch::serialize::InputArchive weights, optim;
    if (!archive.try_read("model", weights) || !archive.try_read("optimizer", optim)) {
      throw FormatError(path + ": the training state lacks \"model\" or \"optimizer\"");
    }
    model.load(weights);
    optimizer.load(optim);
    at::Tensor state;
    archive.read("generator", state);
    generator.set_state(state);
  } catch (const c10::Error& e) {
    throw FormatError(path + ": the training state does not match this model (" +
                      first_line(e.what_without_backtrace()) + ")");
  }
  return info;
}

}  // namespace hitmm
