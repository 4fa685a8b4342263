#include "hitmm/tokenizer/tokenizer_config.h"

#include <cmath>

#include "hitmm/core/json_fields.h"

namespace hitmm {

namespace {

constexpr double inf = INFINITY;
const char* const what = "tokenizer config";

}  // namespace

void ConvConfig::validate() const {
  check_int(what, width, 1, 4096, "conv.width");
  check_int(what, down_t, 0, 4, "conv.down_t");
  check_int(what, depth, 1, 8, "conv.depth");
  check_int(what, dilation_growth_rate, 1, 9, "conv.dilation_growth_rate");
}

void QuantizerConfig::validate() const {
  check_int(what, n_layers, 1, 16, "quantizer.n_layers");
  check_int(what, n_codes, 2, 65536, "quantizer.n_codes");
  check_int(what, code_dim, 1, 4096, "quantizer.code_dim");
  check_real(what, ema_decay, 0.0, 1.0, "quantizer.ema_decay", true, true);
  check_real(what, dead_code_threshold, 0.0, inf, "quantizer.dead_code_threshold", false, true);
  check_real(what, quantize_dropout_prob, 0.0, 1.0, "quantizer.quantize_dropout_prob");
  check_real(what, gumbel_temperature, 0.0, 100.0, "quantizer.gumbel_temperature", true, false);
}

void LossConfig::validate() const {
  check_real(what, reconstruction, 0.0, 1e6, "loss.reconstruction");
  check_real(what, commitment, 0.0, 1e6, "loss.commitment");
  check_real(what, velocity, 0.0, 1e6, "loss.velocity");
  check_real(what, foot_contact, 0.0, 1e6, "loss.foot_contact");
  check_real(what, bone_length, 0.0, 1e6, "loss.bone_length");
  check_real(what, trajectory, 0.0, 1e6, "loss.trajectory");
  check_real(what, hands, 0.0, 1e6, "loss.hands");
}

void TokenizerConfig::validate() const {
  if (name.empty()) throw InvalidArgument(std::string(what) + ": name must not be empty");
  if (space != "root_relative" && space != "anchored") {
    throw InvalidArgument(std::string(what) + ": space = \"" + space + "\" is not allowed: use \"root_relative\" or \"anchored\"");
  }
  conv.validate();
  quantizer.validate();
  loss.validate();
}

std::string TokenizerConfig::to_json() const {
  Json j;
  j["name"] = name;
  j["space"] = space;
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
               {"trajectory", loss.trajectory},
               {"hands", loss.hands}};
  return j.dump();
}

TokenizerConfig TokenizerConfig::from_json(const std::string& text,
                                           const std::string& source_name) {
  return read_config<TokenizerConfig>(text, source_name, what, [](FieldReader& root, TokenizerConfig& c) {
    root.text("name", c.name);
    root.text("space", c.space);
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
      r.real("hands", c.loss.hands);
    });
  });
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
// width 192 ~1.5x slower. The hands term asks for the wrists, which touch, in centimetres; the
// anchored space lost 21 cm of where the bodies stand (bench/results/representation.md).
TokenizerConfig TokenizerConfig::default_config() {
  TokenizerConfig c;
  c.name = "default";
  c.loss.hands = 0.05;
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
