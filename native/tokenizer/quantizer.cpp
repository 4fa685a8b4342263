#include "hitmm/tokenizer/quantizer.h"

#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

at::Generator seeded_generator(uint64_t seed) {
  return at::make_generator<at::CPUGeneratorImpl>(seed);
}

QuantizerImpl::QuantizerImpl(const QuantizerConfig& config) : config_(config) {
  config_.validate();
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat);
  codebook = register_buffer("codebook", torch::zeros({config_.n_codes, config_.code_dim}, f32));
  code_sum = register_buffer("code_sum", torch::zeros({config_.n_codes, config_.code_dim}, f32));
  code_count = register_buffer("code_count", torch::zeros({config_.n_codes}, f32));
  initialized = register_buffer("initialized", torch::zeros({}, f32));
}

bool QuantizerImpl::is_initialized() const { return initialized.item<float>() > 0.5f; }

torch::Tensor QuantizerImpl::distances(const torch::Tensor& x) const {
  // |x|^2 - 2 x.c + |c|^2: [N, 1] + [N, K] + [1, K] -> [N, K]
  auto x2 = x.pow(2).sum(1, /*keepdim=*/true);
  auto c2 = codebook.pow(2).sum(1).unsqueeze(0);
  return x2 - 2.0 * x.mm(codebook.t()) + c2;
}

torch::Tensor QuantizerImpl::nearest(const torch::Tensor& x) const {
  torch::NoGradGuard no_grad;
  expect_shape(x, {-1, config_.code_dim}, "quantizer input");
  return distances(x.detach()).argmin(1);  // [N]
}

torch::Tensor QuantizerImpl::lookup(const torch::Tensor& indices) const {
  torch::NoGradGuard no_grad;
  auto present = indices.ge(0);                    // [...]
  auto safe = indices.clamp_min(0).reshape({-1});  // [M]
  auto codes = codebook.index_select(0, safe);     // [M, D]
  auto shape = indices.sizes().vec();
  shape.push_back(config_.code_dim);
  return codes.reshape(shape) * present.unsqueeze(-1).to(codes.dtype());  // [..., D]
}

void QuantizerImpl::set_codebook(const torch::Tensor& codes) {
  expect_shape(codes, {config_.n_codes, config_.code_dim}, "codebook");
  torch::NoGradGuard no_grad;
  codebook.copy_(codes);
  code_sum.copy_(codes);
  code_count.fill_(1.0);
  initialized.fill_(1.0);
}

torch::Tensor QuantizerImpl::all_rows(const torch::Tensor& x) const {
  return collectives_ ? collectives_->all_gather_rows(x) : x;
}

void QuantizerImpl::init_codebook(const torch::Tensor& local, const at::Generator& generator) {
  const auto x = all_rows(local);  // [N, D] over every rank
  const int64_t n = x.size(0);
  torch::Tensor rows;
  if (n >= config_.n_codes) {
    rows = at::randperm(n, generator, torch::TensorOptions().dtype(torch::kLong))
               .narrow(0, 0, config_.n_codes);
  } else {
    rows = at::randint(n, {config_.n_codes}, generator, torch::TensorOptions().dtype(torch::kLong));
  }
  set_codebook(x.index_select(0, rows));  // [K, D]
}

void QuantizerImpl::update_codebook(const torch::Tensor& x, const torch::Tensor& indices,
                                    const at::Generator& generator) {
  const double decay = config_.ema_decay;
  auto one_hot = torch::zeros({config_.n_codes, x.size(0)}, x.options());  // [K, N]
  one_hot.scatter_(0, indices.unsqueeze(0), 1.0);
  auto sums = one_hot.mm(x);      // [K, D]
  auto counts = one_hot.sum(1);   // [K]
  if (collectives_) {
    collectives_->all_reduce_sum(sums);
    collectives_->all_reduce_sum(counts);
  }
  code_sum.mul_(decay).add_(sums, 1.0 - decay);
  code_count.mul_(decay).add_(counts, 1.0 - decay);

  auto dead = code_count.lt(config_.dead_code_threshold);  // [K] bool
  const int64_t n_dead = dead.sum().item<int64_t>();
  if (n_dead > 0) {  // the same on every rank: the counts are global
    const auto pool = all_rows(x);
    auto rows =
        at::randint(pool.size(0), {n_dead}, generator, torch::TensorOptions().dtype(torch::kLong));
    code_sum.index_put_({dead}, pool.index_select(0, rows));  // [n_dead, D]
    code_count.masked_fill_(dead, 1.0);
  }
  codebook.copy_(code_sum / code_count.unsqueeze(1));
}

QuantizerStep QuantizerImpl::forward(const torch::Tensor& x, const at::Generator& generator) {
  expect_shape(x, {-1, config_.code_dim}, "quantizer input");
  if (x.size(0) == 0) throw InvalidArgument("quantizer input must hold at least one row");
  QuantizerStep step;
  {
    torch::NoGradGuard no_grad;
    auto rows = x.detach();
    if (is_training() && !is_initialized()) init_codebook(rows, generator);
    if (is_training() && config_.gumbel_sampling) {
      auto u = torch::empty({rows.size(0), config_.n_codes}, rows.options());
      u.uniform_(0.0, 1.0, generator);
      auto gumbel = -torch::log(-torch::log(u.clamp_min(1e-20)).clamp_min(1e-20));  // [N, K]
      step.indices = (-distances(rows) / config_.gumbel_temperature + gumbel).argmax(1);
    } else {
      step.indices = distances(rows).argmin(1);
    }
    step.codes = codebook.index_select(0, step.indices).clone();  // [N, D]
    if (is_training()) update_codebook(rows, step.indices, generator);
  }
  step.commitment = torch::mse_loss(x, step.codes);
  return step;
}

}  // namespace hitmm
