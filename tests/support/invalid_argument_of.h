#pragma once
// What a test of a parameter check compares: the message of the std::invalid_argument a
// validate() throws.

#include <functional>
#include <stdexcept>
#include <string>

namespace satsim::test {

// The message of the std::invalid_argument that `f` throws, or "(no exception)". Any other
// exception is not caught.
inline std::string invalid_argument_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace satsim::test
