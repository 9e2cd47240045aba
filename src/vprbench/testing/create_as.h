#pragma once
// Tests that reach past the Technique interface (encode, match_one, a technique's own steps) build the
// technique from its spec, as a user would, and then need its concrete type.
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "vprbench/technique/registry.h"

namespace vprbench::testing {

// The technique `spec` builds, as a T. Throws std::logic_error naming the spec when it is not a T, which
// fails the test there (rather than a null pointer later).
template <class T>
std::unique_ptr<T> create_as(const std::string& spec) {
  std::unique_ptr<Technique> technique = create_technique(spec);
  T* typed = dynamic_cast<T*>(technique.get());
  if (!typed)
    throw std::logic_error("create_as: the spec '" + spec + "' builds technique '" + technique->name() +
                           "', which is not a " + typeid(T).name());
  technique.release();  // now owned through `typed`
  return std::unique_ptr<T>(typed);
}

}  // namespace vprbench::testing
