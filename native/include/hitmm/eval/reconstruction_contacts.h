// What a tokenizer's tokens keep of the interaction: test clips of a data folder through the
// tokenizer and back (both persons, the first `layers` quantizer layers), graded against the data
// by interaction accuracy (data/interaction_accuracy.h): per kind, the defining contact, the
// pelvis distance and facing over time; and the wrist position error (relative to each pelvis,
// and in the shared world frame), the joints that touch. `hitmm bench reconstruction` prints it;
// the representation study (bench/results/representation.md) compares tokenizers with it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/data/interaction_accuracy.h"

namespace hitmm {

struct ReconstructionContactOptions {
  std::string tokenizer;          // a tokenizer.ckpt
  std::string data;               // a data folder with kinds.tsv / contacts.tsv
  std::string split = "test";
  int64_t max_clips = 400;        // at most this many clips of the split
  int64_t layers = 0;             // quantizer layers decoded (0: all)
  void validate() const;          // InvalidArgument naming the field
};

struct ReconstructionContacts {
  std::vector<KindAccuracy> kinds;   // one row per kind
  int64_t clips = 0;
  int64_t layers = 0;                // decoded
  double mpjpe_mm = 0;               // mean joint error, world frame
  double wrist_local_mm = 0;         // wrists relative to the pelvis
  double wrist_world_mm = 0;         // wrists in the shared frame
  double contact_rate = 0;           // over every clip of a contact kind
};
ReconstructionContacts reconstruction_contacts(const ReconstructionContactOptions& o);

}  // namespace hitmm
