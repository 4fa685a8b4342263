#include "hitmm/eval/metrics.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

void expect_embeddings(const at::Tensor& x, const std::string& name, int64_t min_rows) {
  expect_shape(x, {-1, -1}, name);
  if (x.size(0) < min_rows) {
    throw InvalidArgument(name + ": needs at least " + std::to_string(min_rows) + " embeddings, got " +
                          std::to_string(x.size(0)));
  }
}

int64_t uniform_index(std::mt19937_64& rng, int64_t n) {
  return static_cast<int64_t>(std::uniform_int_distribution<int64_t>(0, n - 1)(rng));
}

// Mean distance of `pairs` random pairs (i != j) of the rows of x [N, E].
double mean_pair_distance(const at::Tensor& x, int64_t pairs, std::mt19937_64& rng) {
  const int64_t n = x.size(0);
  std::vector<int64_t> a(pairs), b(pairs);
  for (int64_t p = 0; p < pairs; ++p) {
    a[p] = uniform_index(rng, n);
    b[p] = (a[p] + 1 + uniform_index(rng, n - 1)) % n;  // any other row
  }
  auto ia = torch::tensor(a), ib = torch::tensor(b);
  return (x.index_select(0, ia) - x.index_select(0, ib)).norm(2, 1).mean().item<double>();
}

}  // namespace

std::array<double, 3> r_precision(const at::Tensor& text, const at::Tensor& motion, int64_t batch_size,
                                  std::mt19937_64& rng) {
  if (batch_size < 3) throw InvalidArgument("batch_size must be >= 3, got " + std::to_string(batch_size));
  expect_embeddings(text, "text", batch_size);
  expect_shape(motion, {text.size(0), text.size(1)}, "motion");
  std::vector<int64_t> order(text.size(0));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::array<double, 3> hits{0, 0, 0};
  const int64_t batches = text.size(0) / batch_size;
  for (int64_t b = 0; b < batches; ++b) {
    auto index = torch::tensor(std::vector<int64_t>(order.begin() + b * batch_size,
                                                    order.begin() + (b + 1) * batch_size));
    auto t = text.index_select(0, index).to(torch::kDouble), m = motion.index_select(0, index).to(torch::kDouble);
    auto d = torch::cdist(t, m);                   // [batch, batch]
    auto own = d.diagonal().unsqueeze(1);          // [batch, 1]
    auto rank = (d < own).sum(1);                  // motions strictly nearer than the text's own
    for (int k = 0; k < 3; ++k) hits[k] += (rank < k + 1).sum().item<double>();
  }
  for (auto& h : hits) h /= static_cast<double>(batches * batch_size);
  return hits;
}

double mm_dist(const at::Tensor& text, const at::Tensor& motion) {
  expect_embeddings(text, "text", 1);
  expect_shape(motion, {text.size(0), text.size(1)}, "motion");
  return (text.to(torch::kDouble) - motion.to(torch::kDouble)).norm(2, 1).mean().item<double>();
}

double fid(const at::Tensor& reference, const at::Tensor& sample) {
  expect_embeddings(reference, "reference", 2);
  expect_embeddings(sample, "sample", 2);
  expect_shape(sample, {-1, reference.size(1)}, "sample");
  auto stats = [](const at::Tensor& x) {
    auto d = x.to(torch::kDouble);
    auto mu = d.mean(0);
    auto centred = d - mu;
    return std::make_pair(mu, centred.t().matmul(centred) / static_cast<double>(d.size(0) - 1));
  };
  auto [mu1, s1] = stats(reference);
  auto [mu2, s2] = stats(sample);
  // tr(sqrt(S1 S2)) = sum of sqrt(eig(sqrt(S1) S2 sqrt(S1))), all symmetric positive semi-definite.
  auto [w1, v1] = torch::linalg_eigh(s1);
  auto root1 = v1.matmul(torch::diag(w1.clamp_min(0).sqrt())).matmul(v1.t());
  auto inner = root1.matmul(s2).matmul(root1);
  auto w = torch::linalg_eigvalsh(0.5 * (inner + inner.t()));
  const double cross = w.clamp_min(0).sqrt().sum().item<double>();
  const double value = (mu1 - mu2).pow(2).sum().item<double>() + s1.trace().item<double>() +
                       s2.trace().item<double>() - 2.0 * cross;
  return std::max(0.0, value);
}

double diversity(const at::Tensor& motion, int64_t pairs, std::mt19937_64& rng) {
  if (pairs < 1) throw InvalidArgument("diversity pairs must be >= 1, got " + std::to_string(pairs));
  expect_embeddings(motion, "motion", 2);
  return mean_pair_distance(motion.to(torch::kDouble), pairs, rng);
}

double mmodality(const at::Tensor& groups, int64_t pairs, std::mt19937_64& rng) {
  if (pairs < 1) throw InvalidArgument("mmodality pairs must be >= 1, got " + std::to_string(pairs));
  expect_shape(groups, {-1, -1, -1}, "groups");
  if (groups.size(0) < 1 || groups.size(1) < 2) {
    throw InvalidArgument("groups: needs at least 1 text with at least 2 generations, got shape [" +
                          std::to_string(groups.size(0)) + ", " + std::to_string(groups.size(1)) + ", E]");
  }
  double total = 0.0;
  for (int64_t k = 0; k < groups.size(0); ++k) total += mean_pair_distance(groups[k].to(torch::kDouble), pairs, rng);
  return total / static_cast<double>(groups.size(0));
}

MeanCi mean_ci(const std::vector<double>& values) {
  if (values.empty()) throw InvalidArgument("mean_ci: no values");
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  return {mean, 1.96 * std::sqrt(ss / n) / std::sqrt(n)};
}

std::string format_mean_ci(const MeanCi& value, int digits) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%.*f±%.*f", digits, value.mean, digits, value.ci95);
  return buffer;
}

}  // namespace hitmm
