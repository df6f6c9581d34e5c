#include "engine/io/json_file.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/util/user_error.h"

namespace squama {

nlohmann::json parse_json_text(const std::string& file, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    size_t end = std::min<size_t>(e.byte, text.size());
    int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + long(end), '\n'));
    throw_user_error(file, line, "", fmt::format("not valid JSON ({})", e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    throw_user_error(file, 0, "", fmt::format("a number is not finite in double precision ({})", e.what()));
  }
}

}  // namespace squama
