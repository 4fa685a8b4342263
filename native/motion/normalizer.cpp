#include "hitmm/motion/normalizer.h"

#include <cmath>

#include <ATen/ATen.h>
#include <nlohmann/json.hpp>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

std::vector<double> to_vector(const at::Tensor& t) {
  auto c = t.to(at::kDouble).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

at::Tensor to_tensor(const std::vector<double>& v) {
  return at::tensor(v, at::kDouble).to(at::kFloat);
}

}  // namespace

Normalizer::Normalizer(at::Tensor mean, at::Tensor std, double min_std) {
  expect_shape(mean, {-1}, "mean");
  expect_shape(std, {mean.size(0)}, "std");
  expect_finite(mean, "mean");
  expect_finite(std, "std");
  if (!(min_std > 0)) throw InvalidArgument("min_std must be > 0");
  mean_ = mean.to(at::kFloat).clone();
  std_ = std.to(at::kFloat).clamp_min(min_std);
}

Normalizer Normalizer::fit(const at::Tensor& features, double min_std) {
  if (!features.defined() || features.dim() < 1 || features.numel() == 0) {
    throw InvalidArgument("Normalizer::fit needs a non-empty [..., D] tensor, got " +
                          shape_string(features));
  }
  expect_finite(features, "features");
  auto rows = features.reshape({-1, features.size(-1)}).to(at::kDouble);
  return Normalizer(rows.mean(0), rows.std(0, /*unbiased=*/false), min_std);
}

int64_t Normalizer::dims() const { return empty() ? 0 : mean_.size(0); }

at::Tensor Normalizer::normalize(const at::Tensor& features) const {
  if (empty()) throw InvalidArgument("the normaliser holds no statistics");
  if (!features.defined() || features.size(-1) != dims()) {
    throw InvalidArgument("features must have shape [..., " + std::to_string(dims()) + "], got " +
                          shape_string(features));
  }
  return (features - mean_.to(features.options())) / std_.to(features.options());
}

at::Tensor Normalizer::denormalize(const at::Tensor& features) const {
  if (empty()) throw InvalidArgument("the normaliser holds no statistics");
  if (!features.defined() || features.size(-1) != dims()) {
    throw InvalidArgument("features must have shape [..., " + std::to_string(dims()) + "], got " +
                          shape_string(features));
  }
  return features * std_.to(features.options()) + mean_.to(features.options());
}

std::string Normalizer::to_json() const {
  nlohmann::json j;
  j["format"] = "hitmm.normalizer";
  j["version"] = 1;
  j["dims"] = dims();
  j["mean"] = empty() ? std::vector<double>{} : to_vector(mean_);
  j["std"] = empty() ? std::vector<double>{} : to_vector(std_);
  return j.dump();
}

Normalizer Normalizer::from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", "") != "hitmm.normalizer") {
    throw FormatError(source + ": not a hitmm normaliser (\"format\" must be \"hitmm.normalizer\")");
  }
  if (j.value("version", 0) != 1) {
    throw FormatError(source + ": normaliser version " + j.value("version", nlohmann::json()).dump() +
                      " is not supported (only 1)");
  }
  try {
    auto mean = j.at("mean").get<std::vector<double>>();
    auto std = j.at("std").get<std::vector<double>>();
    if (mean.empty() || mean.size() != std.size() || j.at("dims").get<size_t>() != mean.size()) {
      throw FormatError(source + ": \"mean\", \"std\" and \"dims\" disagree in size");
    }
    for (double s : std) {
      if (!(s > 0) || !std::isfinite(s)) throw FormatError(source + ": \"std\" must be finite and > 0");
    }
    return Normalizer(to_tensor(mean), to_tensor(std));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(source + ": malformed normaliser (" + e.what() + ")");
  } catch (const InvalidArgument& e) {
    throw FormatError(source + ": " + e.what());
  }
}

void Normalizer::save(const std::string& path) const { write_file_atomic(path, to_json()); }

Normalizer Normalizer::load(const std::string& path) { return from_json(read_file(path, file_limits::config), path); }

}  // namespace hitmm
