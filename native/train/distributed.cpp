#include "hitmm/train/distributed.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <torch/torch.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>

#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

int64_t env_integer(const char* name, int64_t fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long long value = std::strtoll(v, &end, 10);
  if (end == v || *end != '\0') throw InvalidArgument(std::string(name) + " = \"" + v + "\" is not an integer");
  return value;
}

std::chrono::milliseconds to_ms(double seconds) {
  return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000.0));
}

[[noreturn]] void communication_failed(const DistOptions& o, const std::string& what, const std::exception& e) {
  throw CommunicationError("rank " + std::to_string(o.rank) + " of " + std::to_string(o.world_size) + ": " + what +
                           " failed (another rank died, or did not answer within " +
                           std::to_string(static_cast<int64_t>(o.timeout_seconds)) + " s): " + e.what());
}

bool is_loopback(const std::string& addr) { return addr == "localhost" || addr.rfind("127.", 0) == 0; }

}  // namespace

void DistOptions::validate() const {
  if (world_size < 1 || world_size > 4096) {
    throw InvalidArgument("world size = " + std::to_string(world_size) + " is outside the allowed range [1, 4096]");
  }
  if (rank < 0 || rank >= world_size) {
    throw InvalidArgument("rank = " + std::to_string(rank) + " is outside the allowed range [0, " +
                          std::to_string(world_size - 1) + "] (world size " + std::to_string(world_size) + ")");
  }
  if (master_port < 1 || master_port > 65535) {
    throw InvalidArgument("master port = " + std::to_string(master_port) + " is outside the allowed range [1, 65535]");
  }
  if (master_addr.empty()) throw InvalidArgument("master address must not be empty");
  if (!(timeout_seconds > 0)) throw InvalidArgument("the distributed timeout must be > 0 seconds");
}

DistOptions DistOptions::from_environment() {
  DistOptions o;
  o.rank = env_integer("RANK", o.rank);
  o.world_size = env_integer("WORLD_SIZE", o.world_size);
  o.master_port = env_integer("MASTER_PORT", o.master_port);
  o.timeout_seconds = static_cast<double>(env_integer("HITMM_DIST_TIMEOUT", static_cast<int64_t>(o.timeout_seconds)));
  if (const char* addr = std::getenv("MASTER_ADDR"); addr != nullptr && *addr != '\0') o.master_addr = addr;
  return o;
}

Shard batch_shard(int64_t batch, const DistOptions& o) {
  if (batch % o.world_size != 0) {
    throw InvalidArgument("the batch size " + std::to_string(batch) + " must be a multiple of the world size " +
                          std::to_string(o.world_size) + " (every rank takes an equal share of each batch)");
  }
  const int64_t share = batch / o.world_size;
  return {o.rank * share, (o.rank + 1) * share};
}

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

ProcessGroup::ProcessGroup(const DistOptions& options) : options_(options), impl_(std::make_unique<Impl>()) {}
ProcessGroup::~ProcessGroup() = default;

std::shared_ptr<ProcessGroup> ProcessGroup::connect(const DistOptions& options) {
  options.validate();
  std::shared_ptr<ProcessGroup> pg(new ProcessGroup(options));
  if (!options.distributed()) return pg;
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<uint16_t>(options.master_port);
    store_options.isServer = options.rank == 0;
    store_options.numWorkers = static_cast<size_t>(options.world_size);
    store_options.waitWorkers = true;
    store_options.timeout = to_ms(options.timeout_seconds);
    auto store = c10::make_intrusive<c10d::TCPStore>(options.master_addr, store_options);
    auto gloo = c10d::ProcessGroupGloo::Options::create(to_ms(options.timeout_seconds));
    if (const char* iface = std::getenv("GLOO_SOCKET_IFNAME"); iface != nullptr && *iface != '\0') {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(iface));
    } else if (is_loopback(options.master_addr)) {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    } else {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    }
    pg->impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(store, static_cast<int>(options.rank),
                                                                   static_cast<int>(options.world_size), gloo);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    communication_failed(options, "connecting to " + options.master_addr + ":" + std::to_string(options.master_port),
                         e);
  }
  return pg;
}

void ProcessGroup::all_reduce_sum(torch::Tensor& tensor) {
  if (!options_.distributed()) return;
  try {
    std::vector<torch::Tensor> t{tensor};
    impl_->group->allreduce(t)->wait();
  } catch (const std::exception& e) {
    communication_failed(options_, "all-reduce", e);
  }
}

torch::Tensor ProcessGroup::all_gather_rows(const torch::Tensor& rows) {
  if (!options_.distributed()) return rows;
  try {
    std::vector<std::vector<torch::Tensor>> out(1);
    for (int64_t r = 0; r < options_.world_size; ++r) out[0].push_back(torch::empty_like(rows));
    std::vector<torch::Tensor> in{rows.contiguous()};
    impl_->group->allgather(out, in)->wait();
    return torch::cat(out[0], 0);
  } catch (const std::exception& e) {
    communication_failed(options_, "all-gather", e);
  }
}

void ProcessGroup::barrier() {
  if (!options_.distributed()) return;
  try {
    impl_->group->barrier()->wait();
  } catch (const std::exception& e) {
    communication_failed(options_, "barrier", e);
  }
}

void sum_over_ranks(ProcessGroup& group, std::vector<std::pair<std::string, double>>& values, size_t average_from) {
  if (group.world_size() == 1 || values.empty()) return;
  std::vector<double> v;
  for (const auto& entry : values) v.push_back(entry.second);
  auto t = torch::tensor(v, torch::kDouble).to(torch::kFloat);
  group.all_reduce_sum(t);
  for (size_t i = 0; i < values.size(); ++i) {
    values[i].second = t[static_cast<int64_t>(i)].item<double>();
    if (i >= average_from) values[i].second /= static_cast<double>(group.world_size());
  }
}

bool agreed_stop(ProcessGroup& group, bool stop_here) {
  if (group.world_size() == 1) return stop_here;
  auto flag = torch::full({1}, stop_here ? 1.0f : 0.0f);
  group.all_reduce_sum(flag);
  return flag.item<float>() > 0.0f;
}

struct GradientReducer::State {
  std::shared_ptr<ProcessGroup> group;
  std::vector<torch::Tensor> parameters;
  struct Bucket {
    std::vector<size_t> members;      // indices into parameters
    std::vector<int64_t> offsets;     // element offset of each member in the buffer
    torch::Tensor buffer;             // flat float32
    size_t arrived = 0;
    c10::intrusive_ptr<c10d::Work> work;
  };
  std::vector<Bucket> buckets;
  std::vector<size_t> bucket_of;      // per parameter
  std::vector<size_t> slot_of;        // position within its bucket
  std::vector<bool> seen;             // a gradient arrived this step
  std::vector<int64_t> hooks;
  size_t next_launch = 0;
  bool armed = false;
  std::mutex mutex;
  std::exception_ptr error;

  void launch_ready() {  // in bucket order, as far as the buckets are complete
    while (next_launch < buckets.size() && buckets[next_launch].arrived == buckets[next_launch].members.size()) {
      launch(buckets[next_launch++]);
    }
  }
  void launch(Bucket& b) {
    std::vector<torch::Tensor> t{b.buffer};
    b.work = group->impl().group->allreduce(t);
  }
  void on_gradient(size_t p, const torch::Tensor& grad) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!armed || error) return;
    try {
      Bucket& b = buckets[bucket_of[p]];
      const auto& param = parameters[p];
      auto view = b.buffer.slice(0, b.offsets[slot_of[p]], b.offsets[slot_of[p]] + param.numel());
      if (seen[p]) {
        view.add_(grad.reshape(-1));
        return;
      }
      view.copy_(grad.reshape(-1));
      seen[p] = true;
      ++b.arrived;
      launch_ready();
    } catch (...) {
      error = std::current_exception();
    }
  }
};

GradientReducer::GradientReducer(std::shared_ptr<ProcessGroup> group, std::vector<torch::Tensor> parameters,
                                 double bucket_megabytes)
    : state_(std::make_shared<State>()) {
  auto& s = *state_;
  s.group = std::move(group);
  for (auto& p : parameters)
    if (p.requires_grad()) s.parameters.push_back(p);
  if (s.group->world_size() == 1) return;
  const int64_t bucket_elements = std::max<int64_t>(1, static_cast<int64_t>(bucket_megabytes * 1024 * 1024 / 4));
  s.bucket_of.assign(s.parameters.size(), 0);
  s.slot_of.assign(s.parameters.size(), 0);
  s.seen.assign(s.parameters.size(), false);
  int64_t filled = bucket_elements;  // start a bucket on the first parameter
  for (size_t k = s.parameters.size(); k-- > 0;) {  // gradients arrive roughly in reverse order
    if (s.parameters[k].scalar_type() != torch::kFloat) {
      throw InvalidArgument("distributed training needs float32 parameters");
    }
    if (filled >= bucket_elements) {
      s.buckets.emplace_back();
      filled = 0;
    }
    auto& b = s.buckets.back();
    s.bucket_of[k] = s.buckets.size() - 1;
    s.slot_of[k] = b.members.size();
    b.offsets.push_back(filled);
    b.members.push_back(k);
    filled += s.parameters[k].numel();
  }
  for (auto& b : s.buckets) b.buffer = torch::zeros({b.offsets.back() + s.parameters[b.members.back()].numel()});
  std::weak_ptr<State> weak = state_;
  for (size_t k = 0; k < s.parameters.size(); ++k) {
    s.hooks.push_back(s.parameters[k].register_hook([weak, k](torch::Tensor grad) {
      if (auto st = weak.lock()) st->on_gradient(k, grad);
    }));
  }
}

GradientReducer::~GradientReducer() {
  auto& s = *state_;
  for (size_t k = 0; k < s.hooks.size(); ++k) s.parameters[k].remove_hook(static_cast<unsigned>(s.hooks[k]));
}

int64_t GradientReducer::buckets() const { return static_cast<int64_t>(state_->buckets.size()); }

void GradientReducer::arm() {
  auto& s = *state_;
  if (s.group->world_size() == 1) return;
  std::lock_guard<std::mutex> lock(s.mutex);
  for (auto& b : s.buckets) {
    b.buffer.zero_();
    b.arrived = 0;
    b.work.reset();
  }
  std::fill(s.seen.begin(), s.seen.end(), false);
  s.next_launch = 0;
  s.error = nullptr;
  s.armed = true;
}

void GradientReducer::finish() {
  auto& s = *state_;
  if (s.group->world_size() == 1) return;
  std::lock_guard<std::mutex> lock(s.mutex);
  s.armed = false;
  const DistOptions& o = s.group->options();
  try {
    if (s.error) std::rethrow_exception(s.error);
    for (auto& b : s.buckets) b.arrived = b.members.size();  // parameters without a gradient: zeros
    s.launch_ready();
    for (auto& b : s.buckets) b.work->wait();
  } catch (const std::exception& e) {
    communication_failed(o, "the gradient all-reduce", e);
  }
  for (auto& b : s.buckets) {
    for (size_t m = 0; m < b.members.size(); ++m) {
      auto& param = s.parameters[b.members[m]];
      auto sum = b.buffer.slice(0, b.offsets[m], b.offsets[m] + param.numel()).view(param.sizes());
      if (param.mutable_grad().defined()) {
        param.mutable_grad().copy_(sum);
      } else {
        param.mutable_grad() = sum.clone();
      }
    }
  }
}

namespace {

struct GroupCollectives : CodebookCollectives {
  explicit GroupCollectives(std::shared_ptr<ProcessGroup> g) : group(std::move(g)) {}
  void all_reduce_sum(torch::Tensor& tensor) override { group->all_reduce_sum(tensor); }
  torch::Tensor all_gather_rows(const torch::Tensor& rows) override { return group->all_gather_rows(rows); }
  std::shared_ptr<ProcessGroup> group;
};

}  // namespace

std::shared_ptr<CodebookCollectives> codebook_collectives(std::shared_ptr<ProcessGroup> group) {
  return std::make_shared<GroupCollectives>(std::move(group));
}

}  // namespace hitmm
