// Per-dimension mean / std normalisation of feature vectors, saved beside the weights it goes with.
#pragma once
#include <string>

#include <ATen/core/Tensor.h>

namespace hitmm {

class Normalizer {
 public:
  Normalizer() = default;
  // mean and std [D]; std entries below min_std are raised to min_std (constant dimensions).
  Normalizer(at::Tensor mean, at::Tensor std, double min_std = 1e-3);
  // Statistics over all rows of features [..., D].
  static Normalizer fit(const at::Tensor& features, double min_std = 1e-3);

  at::Tensor normalize(const at::Tensor& features) const;    // [..., D] -> [..., D]
  at::Tensor denormalize(const at::Tensor& features) const;  // [..., D] -> [..., D]

  bool empty() const { return !mean_.defined(); }
  int64_t dims() const;
  const at::Tensor& mean() const { return mean_; }
  const at::Tensor& std() const { return std_; }

  // JSON: {"format": "hitmm.normalizer", "version": 1, "dims": D, "mean": [...], "std": [...]}
  std::string to_json() const;
  static Normalizer from_json(const std::string& text, const std::string& source_name);
  void save(const std::string& path) const;  // atomic
  static Normalizer load(const std::string& path);

 private:
  at::Tensor mean_;  // [D] float32
  at::Tensor std_;   // [D] float32
};

}  // namespace hitmm
