#include "hitmm/model/identity_pe.h"

#include <torch/torch.h>

#include <cmath>

#include "hitmm/model/crossover.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

torch::Tensor role_ids(int64_t batch, int64_t n_tokens, const torch::Tensor& swap) {
  expect_swap(swap, batch);
  auto odd = torch::arange(n_tokens, torch::kLong).remainder(2).unsqueeze(0).expand({batch, n_tokens});
  if (!swap.defined()) return odd.clone();                // [B, L]: 0 at even positions
  return odd.logical_xor(swap.unsqueeze(1)).to(torch::kLong);  // [B, L]
}

torch::Tensor sinusoidal_table(int64_t n_positions, int64_t dim) {
  if (dim < 2 || dim % 2 != 0) throw InvalidArgument("PE dim must be even and >= 2, got " + std::to_string(dim));
  auto pos = torch::arange(n_positions, torch::kFloat).unsqueeze(1);                 // [P, 1]
  auto k = torch::arange(0, dim, 2, torch::kFloat);                                  // [D/2]
  auto freq = torch::exp(k * (-std::log(10000.0) / static_cast<double>(dim)));       // [D/2]
  auto angle = pos * freq.unsqueeze(0);                                              // [P, D/2]
  return torch::stack({torch::sin(angle), torch::cos(angle)}, 2).reshape({n_positions, dim});  // [P, D]
}

IdentityPeImpl::IdentityPeImpl(int64_t dim, int64_t max_tokens) : dim_(dim), max_tokens_(max_tokens) {
  if (max_tokens < 2) throw InvalidArgument("max_tokens must be >= 2, got " + std::to_string(max_tokens));
  pe = register_buffer("pe", sinusoidal_table(max_tokens, dim));
  p_active = register_parameter("p_active", torch::randn({dim}) * 0.02);
  p_passive = register_parameter("p_passive", torch::randn({dim}) * 0.02);
}

torch::Tensor IdentityPeImpl::forward(const torch::Tensor& x, const torch::Tensor& swap) const {
  expect_shape(x, {-1, -1, dim_}, "identity PE input");
  const int64_t batch = x.size(0), length = x.size(1);
  if (length > max_tokens_) {
    throw InvalidArgument("identity PE input has " + std::to_string(length) +
                          " tokens, more than max_tokens = " + std::to_string(max_tokens_));
  }
  auto roles = torch::stack({p_active, p_passive});                          // [2, D]
  auto role = roles.index_select(0, role_ids(batch, length, swap).reshape({-1}))
                  .reshape({batch, length, dim_});                           // [B, L, D]
  return x + pe.narrow(0, 0, length).unsqueeze(0) + role;
}

}  // namespace hitmm
