#include "rrr/tuning/threaded_evaluator.hpp"

#include <atomic>
#include <thread>

namespace rrr {

ThreadedEvaluator::ThreadedEvaluator(Function f, int threads)
    : f_(std::move(f)),
      threads_(threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()))) {}

std::vector<ga::Evaluation> ThreadedEvaluator::evaluate(const std::vector<ga::Genes>& xs) {
  // The distinct genes not seen before, each computed once.
  std::vector<const ga::Genes*> todo;
  std::map<ga::Genes, size_t> slot;
  for (const ga::Genes& x : xs)
    if (!cache_.count(x) && !slot.count(x)) slot.emplace(x, todo.size()), todo.push_back(&x);
  std::vector<ga::Evaluation> fresh(todo.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k; (k = next++) < todo.size();) fresh[k] = f_(*todo[k]);
  };
  const int n = std::min<int>(threads_, int(todo.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  // Memory stays flat however long the run: a full cache starts again (results do not change,
  // only repeats cost a simulation again).
  if (cache_.size() > kCacheLimit) cache_.clear();
  for (const auto& [x, k] : slot) cache_.emplace(x, fresh[k]);
  computed_ += long(todo.size());

  std::vector<ga::Evaluation> out;
  out.reserve(xs.size());
  for (const ga::Genes& x : xs) out.push_back(cache_.at(x));
  return out;
}

}  // namespace rrr
