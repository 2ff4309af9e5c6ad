#pragma once
// Shared by the libFuzzer targets: the contract every loader is fuzzed against. Bad input may only end
// in catlas::InputError (a message naming file, line and element); any other exception, a crash, a
// leak or undefined behaviour is a finding. The sanitizers (ASan + UBSan) catch the latter.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "io/input_error.h"

namespace catlas::fuzz {

inline std::string asText(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs body; InputError is the expected outcome of bad input, anything else aborts (a finding).
template <class Body>
void expectOnlyInputErrors(const char* target, Body&& body) {
  try {
    body();
  } catch (const InputError& e) {
    if (e.message().empty()) {
      std::fprintf(stderr, "[%s] InputError without a message\n", target);
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[%s] escaped exception (not an InputError): %s\n", target, e.what());
    std::abort();
  }
}

}  // namespace catlas::fuzz
