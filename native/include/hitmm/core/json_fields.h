// The one way a config is read from JSON: a strict field reader (nested objects; unknown fields
// and wrong types refused) and range checks. Every mistake in a config read from a file is a
// FormatError naming the file and the field, whichever layer the config belongs to:
//
//   TmtConfig TmtConfig::from_json(const std::string& text, const std::string& source) {
//     return read_config<TmtConfig>(text, source, "TMT config", [](FieldReader& r, TmtConfig& c) {
//       r.integer("layers", c.layers);
//       r.object("attention", [&](FieldReader& a) { a.real("dropout", c.dropout); });
//     });
//   }
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "hitmm/core/errors.h"

namespace hitmm {

using Json = nlohmann::json;

// InvalidArgument "<what>: <field> = <value> is outside the allowed range [lo, hi]".
void check_int(const std::string& what, int64_t value, int64_t lo, int64_t hi, const std::string& field);
// [lo, hi], with either bound excluded by lo_open / hi_open; hi may be infinity. NaN is refused.
void check_real(const std::string& what, double value, double lo, double hi, const std::string& field,
                bool lo_open = false, bool hi_open = false);

// Reads the known fields of one JSON object; a field given with the wrong type, or one that no
// reader asked for (finish()), is a FormatError "<source>: <what> field <path> <problem>".
// Missing fields keep their current values.
class FieldReader {
 public:
  // Parses `text`: FormatError when it is not JSON or not an object.
  FieldReader(const std::string& text, std::string source, std::string what);

  void integer(const std::string& key, int64_t& out);
  void real(const std::string& key, double& out);
  void boolean(const std::string& key, bool& out);
  void text(const std::string& key, std::string& out);
  // A nested object, read by `read` and finished (its unknown fields refused).
  void object(const std::string& key, const std::function<void(FieldReader&)>& read);
  // Throws on the first field no reader asked for.
  void finish() const;

 private:
  FieldReader(const Json& object, std::string path, const FieldReader& parent);
  const Json* find(const std::string& key);
  std::string name(const std::string& key) const;
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;

  Json object_;
  std::string path_;  // "conv" for a nested object, "" at the top
  std::string source_;
  std::string what_;
  std::map<std::string, bool> known_;
};

// Parses a config from `text`, reads its fields with read(reader, config) onto the defaults,
// refuses unknown fields and validates it; a value outside its range (Config::validate's
// InvalidArgument) becomes a FormatError naming `source`.
template <class Config, class Read>
Config read_config(const std::string& text, const std::string& source, const std::string& what, Read&& read) {
  Config c;
  FieldReader r(text, source, what);
  read(r, c);
  r.finish();
  try {
    c.validate();
  } catch (const InvalidArgument& e) {
    throw FormatError(source + ": " + e.what());
  }
  return c;
}

}  // namespace hitmm
