#include "engine/io/json_file.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/util/user_error.h"

namespace squama {

namespace {

// The library's message without its "[json.exception.parse_error.101] parse
// error at line 2, column 1: " prefix (the line is in file:line already).
std::string plain(const char* what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0) s = s.substr(std::min(s.size(), s.find("] ") + 2));
  if (const std::string lead = "parse error at "; s.rfind(lead, 0) == 0) {
    // "parse error at line 2, column 1: syntax error ..." -> "column 1: syntax error ..."
    const size_t col = s.find("column "), colon = s.find(": ");
    if (col != std::string::npos && colon != std::string::npos) s = s.substr(col, s.find(':', col) - col) + s.substr(colon);
  }
  if (const std::string lead = "number overflow parsing "; s.rfind(lead, 0) == 0) s = s.substr(lead.size());
  return s;
}

}  // namespace

nlohmann::json parse_json_text(const std::string& file, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    size_t end = std::min<size_t>(e.byte, text.size());
    int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + long(end), '\n'));
    throw_user_error(file, line, "", fmt::format("not valid JSON ({})", plain(e.what())));
  } catch (const nlohmann::json::out_of_range& e) {
    throw_user_error(file, 0, "", fmt::format("a number is not finite in double precision ({})", plain(e.what())));
  }
}

}  // namespace squama
