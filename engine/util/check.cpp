#include "engine/util/check.h"

#include <fmt/format.h>

namespace squama {

void fail_invariant(const char* expr, const char* file, int line, const std::string& why) {
  throw InternalError(fmt::format("internal error at {}:{}: {} ({})", file, line, why, expr));
}

}  // namespace squama
