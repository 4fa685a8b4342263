// A file that refuses to be misread: one JSON header line, then a payload.
//   {"kind": "<kind>", "format_version": V, "payload_bytes": N, "payload_fnv1a64": "<16 hex>"}\n
//   <N bytes of payload>
// Written atomically; reading checks the kind, the version, the size and the checksum, so a
// corrupted, truncated or mismatched file is always refused with a FormatError naming the file.
#pragma once
#include <string>

namespace hitmm {

void write_checked_file(const std::string& path, const std::string& kind, int version,
                        const std::string& payload);
// The payload; FormatError (naming the file and the problem) or IoError.
std::string read_checked_file(const std::string& path, const std::string& kind, int version);
// The 64-bit FNV-1a hash of bytes, as 16 lowercase hex digits (the payload checksum).
std::string fnv1a64_hex(const std::string& bytes);

}  // namespace hitmm
