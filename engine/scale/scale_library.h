// The scale library: every scales/*.toml in a directory, by id.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/scale/scale_type.h"

namespace squama {

class ScaleLibrary {
 public:
  // Reads every *.toml in `dir`. Throws UserError (file:line, field) on a bad file.
  static ScaleLibrary load(const std::filesystem::path& dir);

  void add(ScaleType scale);
  const ScaleType* find(const std::string& id) const;
  const ScaleType& at(const std::string& id) const;  // throws UserError with did-you-mean
  std::vector<std::string> ids() const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::map<std::string, ScaleType> scales_;
};

// Reads one scale file. Throws UserError naming file:line and field.
ScaleType read_scale_file(const std::filesystem::path& file);
// The same for `text` that would be `file` (checked before it is written).
ScaleType read_scale_text(const std::string& text, const std::filesystem::path& file);

}  // namespace squama
