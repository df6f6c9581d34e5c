// Memberwise equality for plain structs. C++20 code gets a defaulted
// operator==; the Simbody translation units (engine/sim/, C++17 because
// Simbody 3.7's headers break under C++20 rewritten comparisons) see the same
// struct layout without it and never compare these structs.
#pragma once

#if __cplusplus >= 202002L
#define SQUAMA_DEFAULT_EQUALITY(Type) bool operator==(const Type&) const = default
#else
#define SQUAMA_DEFAULT_EQUALITY(Type) static_assert(true)
#endif
