#include "hitmm/model/tmt_config.h"

#include "hitmm/core/json_fields.h"

namespace hitmm {


namespace {

// The fields both transformers share, checked with the config's name in the message.
template <typename Config>
void validate_common(const Config& c, const std::string& what) {
  if (c.name.empty()) throw InvalidArgument(what + ": name must not be empty");
  check_int(what, c.latent, 8, 4096, "latent");
  check_int(what, c.layers, 1, 64, "layers");
  check_int(what, c.heads, 1, 64, "heads");
  if (c.latent % c.heads != 0 || (c.latent / c.heads) % 2 != 0) {
    throw InvalidArgument(what + ": latent = " + std::to_string(c.latent) +
                          " must be an even multiple of heads = " + std::to_string(c.heads));
  }
  check_int(what, c.ff, 1, 65536, "ff");
  check_real(what, c.dropout, 0.0, 1.0, "dropout", false, true);
  check_int(what, c.n_codes, 2, 65536, "n_codes");
  check_int(what, c.cond_dim, 1, 65536, "cond_dim");
  check_int(what, c.max_tokens, 2, 65536, "max_tokens");
  if (c.max_tokens % 2 != 0) {
    throw InvalidArgument(what + ": max_tokens = " + std::to_string(c.max_tokens) + " must be even");
  }
  check_real(what, c.cond_drop_prob, 0.0, 1.0, "cond_drop_prob", false, true);
}

template <typename Config>
Json common_json(const Config& c) {
  return Json{{"name", c.name},       {"latent", c.latent},         {"layers", c.layers},
              {"heads", c.heads},     {"ff", c.ff},                 {"dropout", c.dropout},
              {"n_codes", c.n_codes}, {"cond_dim", c.cond_dim},     {"max_tokens", c.max_tokens},
              {"cond_drop_prob", c.cond_drop_prob}};
}

template <typename Config>
void read_common(FieldReader& r, Config& c) {
  r.text("name", c.name);
  r.integer("latent", c.latent);
  r.integer("layers", c.layers);
  r.integer("heads", c.heads);
  r.integer("ff", c.ff);
  r.real("dropout", c.dropout);
  r.integer("n_codes", c.n_codes);
  r.integer("cond_dim", c.cond_dim);
  r.integer("max_tokens", c.max_tokens);
  r.real("cond_drop_prob", c.cond_drop_prob);
}

template <typename Config>
Config sized(const std::string& name, int64_t latent, int64_t layers, int64_t heads) {
  Config c;
  c.name = name;
  c.latent = latent;
  c.layers = layers;
  c.heads = heads;
  c.ff = 4 * latent;
  return c;
}

}  // namespace

void TmtConfig::validate() const { validate_common(*this, "TMT config"); }

std::string TmtConfig::to_json() const { return common_json(*this).dump(2); }

TmtConfig TmtConfig::from_json(const std::string& text, const std::string& source_name) {
  return read_config<TmtConfig>(text, source_name, "TMT config", [](FieldReader& r, TmtConfig& c) { read_common(r, c); });
}

TmtConfig TmtConfig::paper() {
  auto c = sized<TmtConfig>("paper", 384, 6, 6);
  c.cond_dim = 512;  // a CLIP-sized sentence vector
  return c;
}
// CPU-sized: the TMT trains at about 1 s per 64 sequences on 2 cores (README, bench).
TmtConfig TmtConfig::default_config() { return sized<TmtConfig>("default", 128, 2, 4); }

TmtConfig TmtConfig::named(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "default") return default_config();
  throw InvalidArgument("unknown TMT config \"" + name + "\" (allowed: default, paper)");
}

void TrtConfig::validate() const {
  validate_common(*this, "TRT config");
  check_int("TRT config", n_quantizers, 2, 16, "n_quantizers");
  check_int("TRT config", filled_layers, 0, 15, "filled_layers");
}

std::string TrtConfig::to_json() const {
  auto j = common_json(*this);
  j["n_quantizers"] = n_quantizers;
  j["filled_layers"] = filled_layers;
  return j.dump(2);
}

TrtConfig TrtConfig::from_json(const std::string& text, const std::string& source_name) {
  return read_config<TrtConfig>(text, source_name, "TRT config", [](FieldReader& r, TrtConfig& c) {
    read_common(r, c);
    r.integer("n_quantizers", c.n_quantizers);
    r.integer("filled_layers", c.filled_layers);
  });
}

TrtConfig TrtConfig::paper() {
  auto c = sized<TrtConfig>("paper", 384, 8, 8);
  c.cond_dim = 512;
  return c;
}
// Layers 1-2 only: the tokens of layers 3-5 change the evaluator's grade of a reconstruction by
// 0.003 MM Dist (2.834 with 3 layers, 2.831 with 6), so a small TRT spends its steps on the two
// that matter.
TrtConfig TrtConfig::default_config() {
  auto c = sized<TrtConfig>("default", 128, 2, 4);
  c.filled_layers = 2;
  return c;
}

TrtConfig TrtConfig::named(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "default") return default_config();
  throw InvalidArgument("unknown TRT config \"" + name + "\" (allowed: default, paper)");
}

bool operator==(const TmtConfig& a, const TmtConfig& b) { return a.to_json() == b.to_json(); }
bool operator==(const TrtConfig& a, const TrtConfig& b) { return a.to_json() == b.to_json(); }

}  // namespace hitmm
