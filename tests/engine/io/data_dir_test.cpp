#include "engine/io/data_dir.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "test_paths.h"

using namespace squama;

namespace {

// Sets an environment variable for one scope and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_)
      ::setenv(name_, old_.c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

}  // namespace

TEST_CASE("data dir: without overrides the shipped data is the source tree's, scales under it") {
  ScopedEnv data("SQUAMA_DATA_DIR", nullptr), scales("SQUAMA_SCALES_DIR", nullptr);
  CHECK(std::filesystem::equivalent(data_dir(), test::source_dir()));
  CHECK(default_scales_dir() == data_dir() / "scales");
  CHECK(std::filesystem::exists(default_scales_dir() / "rearward.toml"));
}

TEST_CASE("data dir: SQUAMA_DATA_DIR and SQUAMA_SCALES_DIR override, an empty value does not") {
  {
    ScopedEnv data("SQUAMA_DATA_DIR", "/opt/squama"), scales("SQUAMA_SCALES_DIR", nullptr);
    CHECK(data_dir() == "/opt/squama");
    CHECK(default_scales_dir() == "/opt/squama/scales");
  }
  {
    ScopedEnv data("SQUAMA_DATA_DIR", ""), scales("SQUAMA_SCALES_DIR", "/my/scales");
    CHECK(std::filesystem::equivalent(data_dir(), test::source_dir()));
    CHECK(default_scales_dir() == "/my/scales");
    CHECK(scales_dir_or_default("") == "/my/scales");
    CHECK(scales_dir_or_default("lab/scales") == "lab/scales");
  }
}
