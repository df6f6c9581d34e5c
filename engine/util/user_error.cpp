#include "engine/util/user_error.h"

#include <fmt/format.h>

namespace squama {

std::string located(const std::string& file, int line, const std::string& field,
                    const std::string& message) {
  std::string where = line > 0 ? fmt::format("{}:{}", file, line) : file;
  if (field.empty()) return fmt::format("{}: {}", where, message);
  return fmt::format("{}: {}: {}", where, field, message);
}

void throw_user_error(const std::string& file, int line, const std::string& field,
                      const std::string& message) {
  throw UserError(located(file, line, field, message));
}

}  // namespace squama
