// SPDX-License-Identifier: BSD-3-Clause
// The allocator of a run's samples: large blocks in huge pages, small ones from the heap.
#include <sys/resource.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "rrr/sim/huge_page_allocator.hpp"
#include "rrr/sim/sample.hpp"
#include "support.hpp"

using namespace rrr;

namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

/// The kernel's transparent huge page mode: "always", "madvise" or "never".
std::string huge_page_mode() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(f, line);
  const size_t open = line.find('['), close = line.find(']');
  return open == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

}  // namespace

TEST_CASE("Large blocks are 2 MiB-aligned, zeroed, writable, small ones come from the heap",
          "[memory]") {
  HugePageAllocator<double> a;
  const size_t n = kHugePageThreshold / sizeof(double) + 1000;
  double* p = a.allocate(n);
  CHECK(reinterpret_cast<std::uintptr_t>(p) % (size_t(2) << 20) == 0);
  bool zero = true;
  for (size_t i = 0; i < n; ++i) zero = zero && p[i] == 0.0;
  CHECK(zero);
  for (size_t i = 0; i < n; ++i) p[i] = double(i);
  CHECK(p[n - 1] == double(n - 1));
  a.deallocate(p, n);
  // Below the threshold std::allocator's block: not a mapping of its own.
  double* q = a.allocate(16);
  q[15] = 1.0;
  a.deallocate(q, 16);
}

TEST_CASE("A sample vector grows, copies and compares across the threshold", "[memory]") {
  std::vector<Sample, HugePageAllocator<Sample>> v;
  const size_t n = 3 * kHugePageThreshold / sizeof(Sample);
  for (size_t i = 0; i < n; ++i) {
    Sample s;
    s.t = double(i);
    v.push_back(s);
  }
  const auto copy = v;
  REQUIRE(copy.size() == n);
  CHECK(copy.front().t == 0.0);
  CHECK(copy.back().t == double(n - 1));
}

TEST_CASE("Filling a large block takes a few page faults where huge pages are offered",
          "[memory]") {
#if defined(__SANITIZE_ADDRESS__)
  WARN("AddressSanitizer: its shadow memory takes faults of its own; not counted");
  return;
#endif
  // A kernel setting, not a package this project installs: where huge pages are off, the
  // blocks have ordinary pages (the allocator's advice is ignored) and there is nothing to count.
  const std::string mode = huge_page_mode();
  if (mode != "always" && mode != "madvise") {
    WARN("transparent huge pages are '" << mode << "' here: not counted");
    return;
  }
  // 1 MiB: 256 ordinary 4 KiB pages, each a fault when first written (about 11 us apiece on
  // the virtual machines measured in docs/performance.md); one huge page is one fault.
  constexpr size_t kBytes = size_t(1) << 20;
  HugePageAllocator<char> a;
  char* p = a.allocate(kBytes);
  const long before = minor_faults();
  for (size_t i = 0; i < kBytes; i += 4096) p[i] = 1;
  const long faults = minor_faults() - before;
  a.deallocate(p, kBytes);
  INFO(faults << " faults for 256 pages");
  CHECK(faults < 16);  // the kernel may fall back to small pages for a few (fragmentation)
}
