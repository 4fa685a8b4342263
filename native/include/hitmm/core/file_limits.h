// The largest file each reader accepts, checked before a byte is read (hitmm/core/atomic_file.h's
// read_file). A file over its limit, or one that is not a regular file (/dev/zero, a FIFO, a
// directory), is refused with an error naming it, so no input can exhaust memory.
#pragma once
#include <cstdint>

namespace hitmm::file_limits {

constexpr std::uint64_t mib = std::uint64_t{1} << 20;

constexpr std::uint64_t interaction_json = 256 * mib;  // an interaction (.json)
constexpr std::uint64_t bvh = 256 * mib;               // a BVH file
constexpr std::uint64_t npy = 1024 * mib;              // a .npy array
constexpr std::uint64_t manifest = 16 * mib;           // a model folder's manifest.json
constexpr std::uint64_t config = 16 * mib;             // a JSON config, recipe or normaliser
constexpr std::uint64_t vocabulary = 64 * mib;         // a text vocabulary
constexpr std::uint64_t text_list = 256 * mib;         // captions, split lists, tables, WordNet files, logs
constexpr std::uint64_t checkpoint = 4096 * mib;       // a .ckpt or text_encoder.pt

}  // namespace hitmm::file_limits
