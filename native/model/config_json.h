// Range checks and a strict JSON field reader shared by the model layer's configs.
#pragma once
#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "hitmm/motion/errors.h"

namespace hitmm {
namespace model_config {

using Json = nlohmann::json;

// InvalidArgument "<what>: <field> = <value> is outside the allowed range [lo, hi]".
inline void check_int(const std::string& what, int64_t value, int64_t lo, int64_t hi, const std::string& field) {
  if (value < lo || value > hi) {
    throw InvalidArgument(what + ": " + field + " = " + std::to_string(value) + " is outside the allowed range [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

// Closed range [lo, hi] unless hi_open (then [lo, hi)).
inline void check_real(const std::string& what, double value, double lo, double hi, bool hi_open,
                       const std::string& field) {
  bool ok = std::isfinite(value) && value >= lo && (hi_open ? value < hi : value <= hi);
  if (!ok) {
    throw InvalidArgument(what + ": " + field + " = " + std::to_string(value) + " is outside the allowed range [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + (hi_open ? ")" : "]"));
  }
}

// Reads the known fields of one JSON object; unknown fields and wrong types are a FormatError
// naming the source and the field. Missing fields keep their current values.
class FieldReader {
 public:
  FieldReader(const std::string& text, std::string source, std::string what)
      : source_(std::move(source)), what_(std::move(what)) {
    try {
      object_ = Json::parse(text);
    } catch (const Json::parse_error& e) {
      throw FormatError(source_ + ": " + what_ + " is not valid JSON: " + e.what());
    }
    if (!object_.is_object()) throw FormatError(source_ + ": " + what_ + " must be a JSON object");
  }
  void integer(const std::string& key, int64_t& out) {
    if (const Json* v = find(key)) {
      if (!v->is_number_integer()) fail(key, "must be an integer");
      out = v->get<int64_t>();
    }
  }
  void real(const std::string& key, double& out) {
    if (const Json* v = find(key)) {
      if (!v->is_number()) fail(key, "must be a number");
      out = v->get<double>();
    }
  }
  void text(const std::string& key, std::string& out) {
    if (const Json* v = find(key)) {
      if (!v->is_string()) fail(key, "must be a string");
      out = v->get<std::string>();
    }
  }
  // Throws on any field no reader asked for.
  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (!known_.count(it.key())) fail(it.key(), "is not a field of this config");
    }
  }

 private:
  const Json* find(const std::string& key) {
    known_[key] = true;
    return object_.contains(key) ? &object_.at(key) : nullptr;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw FormatError(source_ + ": " + what_ + " field " + key + " " + problem);
  }
  Json object_;
  std::string source_;
  std::string what_;
  std::map<std::string, bool> known_;
};

}  // namespace model_config
}  // namespace hitmm
