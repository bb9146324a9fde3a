#pragma once
// What a test of bad input compares: the one line a user would see.

#include <functional>
#include <string>

#include "core/input_error.h"

namespace satsim::test {

// What input_error_of returns when `f` throws nothing.
inline constexpr const char* kNoError = "no error";

// The message of the InputError that `f` throws, or kNoError. Any other exception is not
// caught, so a test expecting an input error fails loudly on a crash-like one.
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return kNoError;
}

}  // namespace satsim::test
