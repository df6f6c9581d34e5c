#include "engine/model/enum_names.h"

#include <catch2/catch.hpp>

#include <set>

using namespace squama;

namespace {

// Every value has one spelling and the spelling maps back to it.
template <class E>
void check_bijective(const NameTable<E>& table) {
  std::set<std::string> spellings;
  for (const auto& [value, name] : table) {
    CHECK(spellings.insert(name).second);
    CHECK(value_of(table, name, table.back().first) == value);
    CHECK(std::string(name_of(table, value)) == name);
  }
  CHECK(names(table).size() == table.size());
}

}  // namespace

TEST_CASE("enum names: every table maps each value to one spelling and back") {
  check_bijective(task_type_names());
  check_bijective(wave_names());
  check_bijective(objective_names());
  check_bijective(sim_mode_names());
  check_bijective(target_pattern_names());
}

TEST_CASE("enum names: the file spellings are the documented ones, in order") {
  CHECK(names(task_type_names()) ==
        std::vector<std::string>{"none", "open_loop", "point_navigation", "delivery", "ski"});
  CHECK(names(wave_names()) == std::vector<std::string>{"square", "sine"});
  CHECK(names(target_pattern_names()) == std::vector<std::string>{"random", "line"});
  CHECK(names(objective_names()) ==
        std::vector<std::string>{"forward_distance", "turning", "rotation", "displacement"});
  CHECK(names(sim_mode_names()) == std::vector<std::string>{"planar", "contact"});
  CHECK(std::string(task_type_name(TaskType::point_navigation)) == "point_navigation");
}

TEST_CASE("enum names: an unknown spelling gives the caller's fallback") {
  CHECK(value_of(wave_names(), "triangle", Wave::sine) == Wave::sine);
  CHECK(value_of(sim_mode_names(), "Planar", SimMode::contact) ==
        SimMode::contact);  // case matters
}
