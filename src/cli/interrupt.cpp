#include "interrupt.hpp"

#include <csignal>

namespace rrr::cli {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) {
  g_stop = true;
}
}  // namespace

const std::atomic<bool>& interrupt_flag() {
  static const bool installed = [] {
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    return true;
  }();
  (void)installed;
  return g_stop;
}

}  // namespace rrr::cli
