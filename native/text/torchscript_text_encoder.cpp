#include "hitmm/text/torchscript_text_encoder.h"

#include <fstream>
#include <utility>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {


torch::jit::Module load_module(const std::string& path) {
  if (path.empty()) throw InvalidArgument("module_path: must not be empty");
  check_file_to_read(path, file_limits::checkpoint);
  torch::jit::Module module;
  try {
    module = torch::jit::load(path, torch::kCPU);
  } catch (const c10::Error& e) {
    throw FormatError(path + ": not a TorchScript archive (" + e.what_without_backtrace() + ")");
  } catch (const std::exception& e) {
    throw FormatError(path + ": not a TorchScript archive (" + e.what() + ")");
  }
  if (!module.find_method("forward")) {
    throw FormatError(path + ": the TorchScript module has no forward method");
  }
  module.eval();
  return module;
}

}  // namespace

void TorchScriptEncoderOptions::validate() const {
  if (module_path.empty()) throw InvalidArgument("module_path: must not be empty");
  if (max_tokens < 2 || max_tokens > kMaxTokensLimit) {
    throw InvalidArgument("max_tokens = " + std::to_string(max_tokens) +
                          " is outside the allowed range [2, " + std::to_string(kMaxTokensLimit) +
                          "]");
  }
}

std::string default_vocabulary_path(const std::string& module_path) {
  const auto slash = module_path.find_last_of('/');
  const auto dot = module_path.find_last_of('.');
  const bool has_extension =
      dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has_extension ? module_path.substr(0, dot) : module_path) + ".vocab.json";
}

std::unique_ptr<TorchScriptTextEncoder> TorchScriptTextEncoder::load(
    const TorchScriptEncoderOptions& options) {
  options.validate();
  const std::string vocabulary_path = options.vocabulary_path.empty()
                                          ? default_vocabulary_path(options.module_path)
                                          : options.vocabulary_path;
  auto module = load_module(options.module_path);
  return std::unique_ptr<TorchScriptTextEncoder>(
      new TorchScriptTextEncoder(std::move(module), Vocabulary::load(vocabulary_path), options));
}

std::unique_ptr<TorchScriptTextEncoder> TorchScriptTextEncoder::load(
    const TorchScriptEncoderOptions& options, Vocabulary vocabulary) {
  options.validate();
  auto module = load_module(options.module_path);
  return std::unique_ptr<TorchScriptTextEncoder>(
      new TorchScriptTextEncoder(std::move(module), std::move(vocabulary), options));
}

TorchScriptTextEncoder::TorchScriptTextEncoder(torch::jit::Module module, Vocabulary vocabulary,
                                               TorchScriptEncoderOptions options)
    : module_(std::move(module)), vocabulary_(std::move(vocabulary)), options_(std::move(options)) {
  const int64_t L = options_.pad_to_max_tokens ? options_.max_tokens : 2;
  auto probe = torch::full({2, L}, kPadId, torch::kInt64);  // [2, L]: "[CLS]" and "[CLS] [UNK]"
  probe.select(1, 0).fill_(kClsId);
  probe[1][1] = kUnkId;
  dim_ = run(probe, 0).size(1);
}

torch::Tensor TorchScriptTextEncoder::run(const torch::Tensor& ids, int64_t expected_dim) {
  torch::NoGradGuard no_grad;
  c10::IValue output;
  try {
    output = module_.forward({ids});
  } catch (const c10::Error& e) {
    throw FormatError(options_.module_path + ": forward failed on int64 ids " + shape_string(ids) +
                      " (" + e.what_without_backtrace() + ")");
  } catch (const std::exception& e) {
    throw FormatError(options_.module_path + ": forward failed on int64 ids " + shape_string(ids) +
                      " (" + e.what() + ")");
  }
  const std::string required =
      "[" + std::to_string(ids.size(0)) + ", " +
      (expected_dim > 0 ? std::to_string(expected_dim) : std::string("D")) + "]";
  if (!output.isTensor()) {
    throw FormatError(options_.module_path + ": forward returned a " + output.tagKind() +
                      ", not a tensor " + required);
  }
  auto out = output.toTensor();
  const bool shape_ok = out.dim() == 2 && out.size(0) == ids.size(0) && out.size(1) >= 1 &&
                        (expected_dim <= 0 || out.size(1) == expected_dim);
  if (!shape_ok || !out.is_floating_point()) {
    throw FormatError(options_.module_path + ": forward returned " +
                      std::string(c10::toString(out.scalar_type())) + " " + shape_string(out) +
                      " for ids " + shape_string(ids) + "; a floating tensor " + required +
                      " is required");
  }
  return out.to(torch::kFloat32).contiguous();
}

torch::Tensor TorchScriptTextEncoder::encode_tokens(const TokenBatch& batch) {
  return run(batch.ids, dim_);  // [B, D]
}

}  // namespace hitmm
