// Reading JSON input files with errors a user can act on: file:line for syntax
// errors, and numbers too large for a double (1e999) reported as non-finite.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace squama {

// Parses `text`, read from `file` (named in messages). Throws UserError.
nlohmann::json parse_json_text(const std::string& file, const std::string& text);

}  // namespace squama
