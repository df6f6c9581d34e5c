// Reading a sweep file (engine/model/sweep.h) with file:line errors, and the
// project copy a run with `set` overrides uses.
#pragma once

#include <string>

#include "engine/model/sweep.h"

namespace squama {

// Throws UserError naming file:line and the field: unknown keys (with a
// did-you-mean), a missing project file, an unknown co-design method,
// repeated seeds or methods, options that batch sets itself (--out, --seed,
// --method, --resume) or values of the wrong type.
Sweep read_sweep(const std::string& file);
Sweep read_sweep_text(const std::string& text, const std::string& file);

// The copy of the sweep a batch keeps in its folder (OUT/sweep.toml), read
// with the same checks except that project files need not exist: its paths
// are relative to the original sweep file's folder, and only their file
// stems (the runs' folders) matter here.
Sweep read_sweep_record(const std::string& file);

// The project file's text with every `set` applied (tables created as
// needed), as TOML. Throws UserError naming the project file when a key
// names a table, or a value where a table is needed.
std::string project_with_settings(const std::string& project_file, const SweepSettings& set);

// The option as a command-line argument list ("--designs 4"; a true boolean
// is the bare flag, a false one nothing), shell-quoted.
std::string option_arguments(const std::string& name, const SweepValue& value);

}  // namespace squama
