// Plain values to and from a byte string, in order (the messages ranks
// exchange; same machine type on every rank, so native byte order).
#pragma once

#include <cstring>
#include <string>
#include <type_traits>

#include "engine/util/check.h"

namespace squama {

class BytePacker {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put(const double* v, size_t n) {
    bytes_.append(reinterpret_cast<const char*>(v), n * sizeof(double));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ByteUnpacker {
 public:
  explicit ByteUnpacker(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    take(&v, sizeof(T));
    return v;
  }
  void get(double* v, size_t n) { take(v, n * sizeof(double)); }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void take(void* out, size_t n) {
    SQUAMA_ASSERT(at_ + n <= bytes_.size(), "message shorter than its contents");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  size_t at_ = 0;
};

}  // namespace squama
