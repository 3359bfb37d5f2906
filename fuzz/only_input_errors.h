// What both fuzzers check: a parser either succeeds or throws InputError.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "dynav/input_error.h"

// Runs parse(), which must return normally or throw dynav::InputError (the
// expected outcome for bad input). Any other exception is a finding: abort,
// so that libFuzzer keeps the input.
template <typename Parse>
void ExpectOnlyInputErrors(const char* parser, Parse parse) {
  try {
    parse();
  } catch (const dynav::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s threw a non-InputError exception: %s\n", parser, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s threw a non-standard exception\n", parser);
    std::abort();
  }
}
