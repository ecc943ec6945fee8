#include "rrr/tuning/threaded_evaluator.hpp"

#include <atomic>
#include <thread>

namespace rrr {

ThreadedEvaluator::ThreadedEvaluator(Function f, int threads)
    : f_(std::move(f)),
      threads_(threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()))) {}

std::vector<ga::Evaluation> ThreadedEvaluator::evaluate(const std::vector<ga::Genes>& xs) {
  std::vector<ga::Evaluation> out(xs.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k; (k = next++) < xs.size();) out[k] = f_(xs[k]);
  };
  const int n = std::min<int>(threads_, int(xs.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace rrr
