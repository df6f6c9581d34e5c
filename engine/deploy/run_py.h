// The Python runner shipped in every deployment bundle (run.py): drives LX-16A
// servos over the half-duplex bus, or writes the exact bytes with --dry-run.
// Its source is engine/deploy/run.py, embedded at build time
// (run_py_source.cpp.in) so the bundle needs no install step and tests run
// exactly what users get.
#pragma once

#include <string>

namespace squama {

const std::string& run_py_source();

}  // namespace squama
