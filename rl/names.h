// Name tables of the configuration enums: each enum value with the one name files and command
// lines use for it, so that parsing, writing and listing the names read from the same table.
#pragma once

#include <cassert>
#include <string>
#include <vector>

namespace rl {

/// One enum value and its name.
template <class E>
struct Named {
  E value;
  const char* name;
};

/// The name of `value` in `table` (asserted to be there).
template <class E>
const char* nameOf(const std::vector<Named<E>>& table, E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  assert(false && "enum value missing from its name table");
  return "";
}

/// Sets `out` to the value named `name` in `table`; false if there is none.
template <class E>
bool parseNamed(const std::vector<Named<E>>& table, const std::string& name, E& out) {
  for (const Named<E>& n : table)
    if (name == n.name) {
      out = n.value;
      return true;
    }
  return false;
}

/// The names of `table` in order.
template <class E>
std::vector<std::string> namesOf(const std::vector<Named<E>>& table) {
  std::vector<std::string> names;
  for (const Named<E>& n : table) names.push_back(n.name);
  return names;
}

}  // namespace rl
