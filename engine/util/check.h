// Internal invariant checks. A failed check is a bug in squama, never a user
// error: it throws InternalError (exit code 1 at the CLI), with file:line.
#pragma once

#include <stdexcept>
#include <string>

namespace squama {

struct InternalError : std::logic_error {
  using std::logic_error::logic_error;
};

[[noreturn]] void fail_invariant(const char* expr, const char* file, int line, const std::string& why);

}  // namespace squama

#define SQUAMA_ASSERT(cond, why)                                         \
  do {                                                                   \
    if (!(cond)) ::squama::fail_invariant(#cond, __FILE__, __LINE__, why); \
  } while (0)
