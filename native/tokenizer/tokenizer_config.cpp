#include "hitmm/tokenizer/tokenizer_config.h"

#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "hitmm/motion/errors.h"

namespace hitmm {

namespace {

void check_int(int64_t value, int64_t lo, int64_t hi, const std::string& field) {
  if (value < lo || value > hi) {
    throw InvalidArgument("tokenizer config: " + field + " = " + std::to_string(value) +
                          " is outside the allowed range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  }
}

// lo_open / hi_open: whether the bound itself is excluded.
void check_real(double value, double lo, double hi, bool lo_open, bool hi_open,
                const std::string& field) {
  bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) &&
            (hi_open ? value < hi : value <= hi);
  if (!ok) {
    std::string range = std::string(lo_open ? "(" : "[") + std::to_string(lo) + ", " +
                        (std::isinf(hi) ? std::string("inf") : std::to_string(hi)) +
                        (hi_open ? ")" : "]");
    throw InvalidArgument("tokenizer config: " + field + " = " + std::to_string(value) +
                          " is outside the allowed range " + range);
  }
}

constexpr double inf = INFINITY;

using Json = nlohmann::json;

// Reads the known fields of one JSON object into their destinations; anything else is an error.
class FieldReader {
 public:
  FieldReader(const Json& object, std::string path, std::string source)
      : object_(object), path_(std::move(path)), source_(std::move(source)) {
    if (!object_.is_object()) fail(path_.empty() ? "the config" : path_, "must be an object");
  }
  void integer(const std::string& key, int64_t& out) {
    known_[key] = true;
    if (!object_.contains(key)) return;
    const Json& v = object_.at(key);
    if (!v.is_number_integer()) fail(name(key), "must be an integer");
    out = v.get<int64_t>();
  }
  void real(const std::string& key, double& out) {
    known_[key] = true;
    if (!object_.contains(key)) return;
    const Json& v = object_.at(key);
    if (!v.is_number()) fail(name(key), "must be a number");
    out = v.get<double>();
  }
  void boolean(const std::string& key, bool& out) {
    known_[key] = true;
    if (!object_.contains(key)) return;
    const Json& v = object_.at(key);
    if (!v.is_boolean()) fail(name(key), "must be true or false");
    out = v.get<bool>();
  }
  void text(const std::string& key, std::string& out) {
    known_[key] = true;
    if (!object_.contains(key)) return;
    const Json& v = object_.at(key);
    if (!v.is_string()) fail(name(key), "must be a string");
    out = v.get<std::string>();
  }
  void object(const std::string& key, const std::function<void(FieldReader&)>& read) {
    known_[key] = true;
    if (!object_.contains(key)) return;
    FieldReader child(object_.at(key), name(key), source_);
    read(child);
    child.finish();
  }
  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (!known_.count(it.key())) fail(name(it.key()), "is not a tokenizer config field");
    }
  }

 private:
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw FormatError(source_ + ": tokenizer config field " + field + " " + what);
  }
  const Json& object_;
  std::string path_;
  std::string source_;
  std::map<std::string, bool> known_;
};

}  // namespace

void ConvConfig::validate() const {
  check_int(width, 1, 4096, "conv.width");
  check_int(down_t, 0, 4, "conv.down_t");
  check_int(depth, 1, 8, "conv.depth");
  check_int(dilation_growth_rate, 1, 9, "conv.dilation_growth_rate");
}

void QuantizerConfig::validate() const {
  check_int(n_layers, 1, 16, "quantizer.n_layers");
  check_int(n_codes, 2, 65536, "quantizer.n_codes");
  check_int(code_dim, 1, 4096, "quantizer.code_dim");
  check_real(ema_decay, 0.0, 1.0, true, true, "quantizer.ema_decay");
  check_real(dead_code_threshold, 0.0, inf, false, true, "quantizer.dead_code_threshold");
  check_real(quantize_dropout_prob, 0.0, 1.0, false, false, "quantizer.quantize_dropout_prob");
  check_real(gumbel_temperature, 0.0, 100.0, true, false, "quantizer.gumbel_temperature");
}

void LossConfig::validate() const {
  check_real(reconstruction, 0.0, 1e6, false, false, "loss.reconstruction");
  check_real(commitment, 0.0, 1e6, false, false, "loss.commitment");
  check_real(velocity, 0.0, 1e6, false, false, "loss.velocity");
  check_real(foot_contact, 0.0, 1e6, false, false, "loss.foot_contact");
  check_real(bone_length, 0.0, 1e6, false, false, "loss.bone_length");
  check_real(trajectory, 0.0, 1e6, false, false, "loss.trajectory");
}

void TokenizerConfig::validate() const {
  if (name.empty()) throw InvalidArgument("tokenizer config: name must not be empty");
  conv.validate();
  quantizer.validate();
  loss.validate();
}

std::string TokenizerConfig::to_json() const {
  Json j;
  j["name"] = name;
  j["conv"] = {{"width", conv.width},
               {"down_t", conv.down_t},
               {"depth", conv.depth},
               {"dilation_growth_rate", conv.dilation_growth_rate}};
  j["quantizer"] = {{"n_layers", quantizer.n_layers},
                    {"n_codes", quantizer.n_codes},
                    {"code_dim", quantizer.code_dim},
                    {"ema_decay", quantizer.ema_decay},
                    {"dead_code_threshold", quantizer.dead_code_threshold},
                    {"quantize_dropout_prob", quantizer.quantize_dropout_prob},
                    {"gumbel_sampling", quantizer.gumbel_sampling},
                    {"gumbel_temperature", quantizer.gumbel_temperature}};
  j["loss"] = {{"reconstruction", loss.reconstruction},
               {"commitment", loss.commitment},
               {"velocity", loss.velocity},
               {"foot_contact", loss.foot_contact},
               {"bone_length", loss.bone_length},
               {"trajectory", loss.trajectory}};
  return j.dump();
}

TokenizerConfig TokenizerConfig::from_json(const std::string& text,
                                           const std::string& source_name) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw FormatError(source_name + ": the tokenizer config is not valid JSON (" + e.what() + ")");
  }
  TokenizerConfig c;
  FieldReader root(j, "", source_name);
  root.text("name", c.name);
  root.object("conv", [&](FieldReader& r) {
    r.integer("width", c.conv.width);
    r.integer("down_t", c.conv.down_t);
    r.integer("depth", c.conv.depth);
    r.integer("dilation_growth_rate", c.conv.dilation_growth_rate);
  });
  root.object("quantizer", [&](FieldReader& r) {
    r.integer("n_layers", c.quantizer.n_layers);
    r.integer("n_codes", c.quantizer.n_codes);
    r.integer("code_dim", c.quantizer.code_dim);
    r.real("ema_decay", c.quantizer.ema_decay);
    r.real("dead_code_threshold", c.quantizer.dead_code_threshold);
    r.real("quantize_dropout_prob", c.quantizer.quantize_dropout_prob);
    r.boolean("gumbel_sampling", c.quantizer.gumbel_sampling);
    r.real("gumbel_temperature", c.quantizer.gumbel_temperature);
  });
  root.object("loss", [&](FieldReader& r) {
    r.real("reconstruction", c.loss.reconstruction);
    r.real("commitment", c.loss.commitment);
    r.real("velocity", c.loss.velocity);
    r.real("foot_contact", c.loss.foot_contact);
    r.real("bone_length", c.loss.bone_length);
    r.real("trajectory", c.loss.trajectory);
  });
  root.finish();
  try {
    c.validate();
  } catch (const InvalidArgument& e) {
    throw FormatError(source_name + ": " + e.what());
  }
  return c;
}

TokenizerConfig TokenizerConfig::paper() {
  TokenizerConfig c;
  c.name = "paper";
  c.conv.width = 512;
  c.conv.down_t = 2;
  c.conv.depth = 3;
  c.conv.dilation_growth_rate = 3;
  c.quantizer.n_layers = 6;
  c.quantizer.n_codes = 512;
  c.quantizer.code_dim = 512;
  return c;
}

// Sized for CPU training: forward + backward + AdamW step on batches of 64 windows of 64 frames
// (TokenizerBenchmark.DISABLED_TrainingWindowsPerSecond), measured on a shared 2-core machine
// (load average ~5 from other builds): 154 windows/s with 1 thread, 171 windows/s with 2 threads
// and OMP_WAIT_POLICY=PASSIVE (40 windows/s with 2 spinning OpenMP threads under that load);
// the paper config ran at 15-17 windows/s. At ~170 windows/s, 60 minutes is ~610k windows, i.e.
// ~9.5k steps of batch 64 (an idle machine should do better). Width 96 / depth 2 is ~1.4x faster,
// width 192 ~1.5x slower.
TokenizerConfig TokenizerConfig::default_config() {
  TokenizerConfig c;
  c.name = "default";
  c.conv.width = 128;
  c.conv.down_t = 2;
  c.conv.depth = 3;
  c.conv.dilation_growth_rate = 3;
  c.quantizer.n_layers = 6;
  c.quantizer.n_codes = 512;
  c.quantizer.code_dim = 128;
  return c;
}

TokenizerConfig TokenizerConfig::named(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "default") return default_config();
  throw InvalidArgument("unknown tokenizer config \"" + name + "\" (allowed: default, paper)");
}

bool operator==(const TokenizerConfig& a, const TokenizerConfig& b) {
  return a.to_json() == b.to_json();
}

}  // namespace hitmm
