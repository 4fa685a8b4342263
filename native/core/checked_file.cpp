#include "hitmm/core/checked_file.h"

#include <cstdint>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

using Json = nlohmann::json;
constexpr size_t max_header_bytes = 4096;

Json read_header(const std::string& bytes, const std::string& path, const std::string& kind,
                 size_t& newline) {
  newline = bytes.find('\n');
  if (newline == std::string::npos || newline > max_header_bytes) {
    throw FormatError(path + ": not a " + kind + " file (no header line)");
  }
  Json header;
  try {
    header = Json::parse(bytes.substr(0, newline));
  } catch (const Json::exception&) {
    throw FormatError(path + ": not a " + kind + " file (the header is not JSON)");
  }
  if (!header.is_object() || !header.contains("kind") || !header["kind"].is_string()) {
    throw FormatError(path + ": not a " + kind + " file (the header names no kind)");
  }
  return header;
}

}  // namespace

std::string fnv1a64_hex(const std::string& bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

void write_checked_file(const std::string& path, const std::string& kind, int version,
                        const std::string& payload) {
  Json header = {{"kind", kind},
                 {"format_version", version},
                 {"payload_bytes", payload.size()},
                 {"payload_fnv1a64", fnv1a64_hex(payload)}};
  write_file_atomic(path, header.dump() + "\n" + payload);
}

std::string read_checked_file(const std::string& path, const std::string& kind, int version) {
  const std::string bytes = read_file(path, file_limits::checkpoint);
  size_t newline = 0;
  const Json header = read_header(bytes, path, kind, newline);
  const std::string found = header["kind"].get<std::string>();
  if (found != kind) {
    throw FormatError(path + ": the file's kind is \"" + found + "\", expected \"" + kind + "\"");
  }
  if (!header.contains("format_version") || !header["format_version"].is_number_integer()) {
    throw FormatError(path + ": the header has no integer format_version");
  }
  const int64_t got = header["format_version"].get<int64_t>();
  if (got != version) {
    throw FormatError(path + ": format version " + std::to_string(got) +
                      " is not supported (this build reads version " + std::to_string(version) + ")");
  }
  if (!header.contains("payload_bytes") || !header["payload_bytes"].is_number_unsigned() ||
      !header.contains("payload_fnv1a64") || !header["payload_fnv1a64"].is_string()) {
    throw FormatError(path + ": the header lacks payload_bytes or payload_fnv1a64");
  }
  const uint64_t expected = header["payload_bytes"].get<uint64_t>();
  std::string payload = bytes.substr(newline + 1);
  if (payload.size() < expected) {
    throw FormatError(path + ": the file is truncated (payload of " + std::to_string(payload.size()) +
                      " bytes, the header says " + std::to_string(expected) + ")");
  }
  if (payload.size() > expected) {
    throw FormatError(path + ": " + std::to_string(payload.size() - expected) +
                      " unexpected bytes after the payload");
  }
  if (fnv1a64_hex(payload) != header["payload_fnv1a64"].get<std::string>()) {
    throw FormatError(path + ": the file is corrupted (the payload checksum does not match the "
                      "header)");
  }
  return payload;
}

}  // namespace hitmm
