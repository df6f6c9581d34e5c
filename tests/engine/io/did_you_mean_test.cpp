#include "engine/io/did_you_mean.h"

#include <catch2/catch.hpp>

using namespace squama;

TEST_CASE("did you mean: edit distance counts an adjacent transposition as one edit") {
  CHECK(edit_distance("length", "length") == 0);
  CHECK(edit_distance("lenght", "length") == 1);  // transposition
  CHECK(edit_distance("lenth", "length") == 1);   // deletion
  CHECK(edit_distance("mass", "mast") == 1);      // substitution
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
}

TEST_CASE(
    "did you mean: the closest key within a third of the word is suggested, far ones are not") {
  const std::vector<std::string> keys = {"length", "width", "height", "mass", "scale"};
  CHECK(closest_match("lenght", keys) == "length");
  CHECK(closest_match("widht", keys) == "width");
  CHECK(closest_match("colour", keys) == "");
  CHECK(did_you_mean("scael", keys) == " (did you mean 'scale'?)");
  CHECK(did_you_mean("zzzz", keys) == "");
}

TEST_CASE("did you mean: lists quote every item and join the last with or") {
  CHECK(quoted_list({}) == "");
  CHECK(quoted_list({"a"}) == "'a'");
  CHECK(quoted_list({"a", "b"}) == "'a' or 'b'");
  CHECK(quoted_list({"nav", "spin", "turn"}) == "'nav', 'spin' or 'turn'");
}
