// SPDX-License-Identifier: BSD-3-Clause
// A C file of `fis export --format c` compiled by cc (strict C99, -O2) into a shared object and
// loaded, for the tests that compare its functions with rrr-sim's own numbers.
#pragma once

#include <dlfcn.h>

#include <catch2/catch.hpp>
#include <string>

#include "process.hpp"

namespace rrr::test {

class CompiledC {
 public:
  /// Compiles DIR/NAME.c (with its NAME.h beside it) into DIR/NAME.so and loads it.
  CompiledC(const std::string& dir, const std::string& name) {
    // build-essential's cc is one of the suite's requirements: without it the test fails.
    if (!have("cc")) FAIL("no cc: the C export is not checked (scripts/setup.sh installs it)");
    const std::string so = dir + "/" + name + ".so";
    const Outcome o = sh("cc -std=c99 -Wall -Wextra -pedantic -Werror -O2 -fPIC -shared -o " + so +
                         " " + dir + "/" + name + ".c -lm");
    INFO(o.err);
    REQUIRE(o.status == 0);
    handle_ = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    REQUIRE(handle_);
  }
  ~CompiledC() { ::dlclose(handle_); }
  CompiledC(const CompiledC&) = delete;
  CompiledC& operator=(const CompiledC&) = delete;
  void* symbol(const std::string& s) const { return ::dlsym(handle_, s.c_str()); }

 private:
  void* handle_ = nullptr;
};

}  // namespace rrr::test
