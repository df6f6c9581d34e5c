// Include Simbody through this header. Debian's Simbody is built with
// assertions on and its headers change class layout without them: a
// translation unit compiled with NDEBUG segfaults on the first realize().
#pragma once

#ifdef NDEBUG
#error "Targets including Simbody headers must not define NDEBUG (Debian's Simbody layout differs)"
#endif

#include <Simbody.h>
