// One trained module per file: named text entries (config, normaliser, metadata ...) and the
// module's parameters and buffers, inside a checked file (checked_file.h: JSON header with kind,
// version, size and FNV-1a checksum), written atomically.
//
//   write_module_file(path, "hitmm.tmt", 1, {{"config", json}, {"metadata", "{}"}}, *tmt);
//   auto file = ModuleFile::read(path, "hitmm.tmt", 1);   // refuses corrupted / mismatched files
//   Tmt tmt(TmtConfig::from_json(file.text("config"), path));
//   file.load_weights(*tmt);                              // checks every shape and dtype
#pragma once
#include <map>
#include <memory>
#include <string>

#include <torch/nn/module.h>

namespace hitmm {

void write_module_file(const std::string& path, const std::string& kind, int version,
                       const std::map<std::string, std::string>& texts,
                       const torch::nn::Module& module);

class ModuleFile {
 public:
  // FormatError naming the file (wrong kind or version, truncated, corrupted, unreadable archive);
  // IoError when it cannot be read.
  static ModuleFile read(const std::string& path, const std::string& kind, int version);

  // A text entry; FormatError naming the file when it is missing.
  std::string text(const std::string& key) const;
  // Loads the weights into a module built from the file's config; FormatError naming the weight
  // whose shape or dtype does not match.
  void load_weights(torch::nn::Module& module) const;
  const std::string& path() const { return path_; }

 private:
  struct Archive;
  std::string path_;
  std::shared_ptr<Archive> archive_;
};

}  // namespace hitmm
