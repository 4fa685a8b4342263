// Identity-aware positional encoding of an interleaved two-person sequence.
//
//   x [B, L, D] -> x + pe[0..L-1] + role(b, i)          (L = 2n <= max_tokens)
//
// pe is the sinusoidal table over the interleaved positions 0..L-1 (a registered buffer "pe",
// [max_tokens, D]: pe[i, 2k] = sin(i / 10000^(2k/D)), pe[i, 2k+1] = cos(same)).
// role(b, i) is the learned p_active or p_passive [D]. Index convention: positions are 0-based in
// code; the paper's 1-based odd positions (a_1 at position 1) are the 0-based EVEN positions.
// Person A ("active") is the one whose tokens sit at the even positions when swap[b] is false;
// with swap[b] = true crossover_merge put person B first, and the role follows the person, so
// the active embedding moves to the odd positions. role_ids() exposes that rule.
#pragma once
#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include <cstdint>

namespace hitmm {

// [B, L] int64 role of each position: 0 = active (person A), 1 = passive (person B).
// swap: [B] bool or undefined (= no swap).
torch::Tensor role_ids(int64_t batch, int64_t n_tokens, const torch::Tensor& swap);

// Sinusoidal table [n_positions, dim] (dim even).
torch::Tensor sinusoidal_table(int64_t n_positions, int64_t dim);

class IdentityPeImpl : public torch::nn::Module {
 public:
  IdentityPeImpl(int64_t dim, int64_t max_tokens);

  // x [B, L, D], swap [B] bool or undefined -> [B, L, D].
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& swap = torch::Tensor()) const;

  int64_t max_tokens() const { return max_tokens_; }

  torch::Tensor pe;         // buffer [max_tokens, D]
  torch::Tensor p_active;   // parameter [D]
  torch::Tensor p_passive;  // parameter [D]

 private:
  int64_t dim_;
  int64_t max_tokens_;
};
TORCH_MODULE(IdentityPe);

}  // namespace hitmm
