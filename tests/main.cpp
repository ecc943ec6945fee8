// SPDX-License-Identifier: BSD-3-Clause
#define CATCH_CONFIG_MAIN
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

TEST_CASE("No test case's name holds a semicolon: CTest would split it and run nothing",
          "[tests]") {
  // catch_discover_tests registers each name as a CMake list item: a ';' cuts it in two,
  // and neither half matches a test case, so `ctest` reports it passed without running it.
  char self[4096] = {};
  REQUIRE(::readlink("/proc/self/exe", self, sizeof self - 1) > 0);
  FILE* p = ::popen(("'" + std::string(self) + "' --list-test-names-only").c_str(), "r");
  REQUIRE(p);
  std::string names;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) names.append(buf, n);
  CHECK(::pclose(p) >= 0);
  CHECK(names.find("No test case's name holds a semicolon") != std::string::npos);
  size_t line = 0;
  for (size_t at = 0; at < names.size(); at = line + 1) {
    line = names.find('\n', at);
    if (line == std::string::npos) line = names.size();
    const std::string name = names.substr(at, line - at);
    INFO(name);
    CHECK(name.find(';') == std::string::npos);
  }
}
