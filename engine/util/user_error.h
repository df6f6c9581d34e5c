// Errors a user can act on: bad arguments, malformed or inconsistent files.
// The CLI maps them to exit code 2. The message already carries the context
// (file:line, field, what is allowed).
#pragma once

#include <stdexcept>
#include <string>

namespace squama {

struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "file:line: field: message" (line 0 = unknown, omitted).
std::string located(const std::string& file, int line, const std::string& field,
                    const std::string& message);

[[noreturn]] void throw_user_error(const std::string& file, int line, const std::string& field,
                                   const std::string& message);

}  // namespace squama
