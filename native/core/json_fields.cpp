#include "hitmm/core/json_fields.h"

#include <cmath>

namespace hitmm {

namespace {

std::string bound(double v) { return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : std::to_string(v); }

}  // namespace

void check_int(const std::string& what, int64_t value, int64_t lo, int64_t hi, const std::string& field) {
  if (value < lo || value > hi) {
    throw InvalidArgument(what + ": " + field + " = " + std::to_string(value) + " is outside the allowed range [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

void check_real(const std::string& what, double value, double lo, double hi, const std::string& field,
                bool lo_open, bool hi_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
  if (!ok) {
    throw InvalidArgument(what + ": " + field + " = " + std::to_string(value) + " is outside the allowed range " +
                          (lo_open ? "(" : "[") + bound(lo) + ", " + bound(hi) + (hi_open ? ")" : "]"));
  }
}

FieldReader::FieldReader(const std::string& text, std::string source, std::string what)
    : source_(std::move(source)), what_(std::move(what)) {
  try {
    object_ = Json::parse(text);
  } catch (const Json::exception& e) {
    throw FormatError(source_ + ": " + what_ + " is not valid JSON (" + e.what() + ")");
  }
  if (!object_.is_object()) throw FormatError(source_ + ": " + what_ + " must be a JSON object");
}

FieldReader::FieldReader(const Json& object, std::string path, const FieldReader& parent)
    : object_(object), path_(std::move(path)), source_(parent.source_), what_(parent.what_) {
  if (!object_.is_object()) fail(path_, "must be an object");
}

const Json* FieldReader::find(const std::string& key) {
  known_[key] = true;
  return object_.contains(key) ? &object_.at(key) : nullptr;
}

std::string FieldReader::name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void FieldReader::fail(const std::string& field, const std::string& problem) const {
  throw FormatError(source_ + ": " + what_ + " field " + field + " " + problem);
}

void FieldReader::integer(const std::string& key, int64_t& out) {
  if (const Json* v = find(key)) {
    if (!v->is_number_integer() || (v->is_number_unsigned() && v->get<uint64_t>() > INT64_MAX)) {
      fail(name(key), "must be an integer");
    }
    out = v->get<int64_t>();
  }
}

void FieldReader::real(const std::string& key, double& out) {
  if (const Json* v = find(key)) {
    if (!v->is_number()) fail(name(key), "must be a number");
    out = v->get<double>();
  }
}

void FieldReader::boolean(const std::string& key, bool& out) {
  if (const Json* v = find(key)) {
    if (!v->is_boolean()) fail(name(key), "must be true or false");
    out = v->get<bool>();
  }
}

void FieldReader::text(const std::string& key, std::string& out) {
  if (const Json* v = find(key)) {
    if (!v->is_string()) fail(name(key), "must be a string");
    out = v->get<std::string>();
  }
}

void FieldReader::object(const std::string& key, const std::function<void(FieldReader&)>& read) {
  if (const Json* v = find(key)) {
    FieldReader child(*v, name(key), *this);
    read(child);
    child.finish();
  }
}

void FieldReader::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (!known_.count(it.key())) fail(name(it.key()), "is not a " + what_ + " field");
  }
}

}  // namespace hitmm
