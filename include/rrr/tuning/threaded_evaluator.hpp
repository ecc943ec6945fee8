// Evaluates a batch of candidates on several threads, with a cache of earlier results (genes
// on a grid repeat often). Results depend on the genes only, so any thread count gives the
// same run.
#pragma once

#include <functional>
#include <map>
#include <mutex>

#include "rrr/tuning/ga.hpp"

namespace rrr {

class ThreadedEvaluator final : public ga::Evaluator {
 public:
  using Function = std::function<ga::Evaluation(const ga::Genes&)>;
  /// threads = 0: all cores.
  ThreadedEvaluator(Function f, int threads);
  std::vector<ga::Evaluation> evaluate(const std::vector<ga::Genes>& candidates) override;
  /// Simulations actually run (cache misses).
  long computed() const { return computed_; }
  int threads() const { return threads_; }

 private:
  static constexpr size_t kCacheLimit = 100000;  ///< entries (~15 MB)
  Function f_;
  int threads_;
  std::map<ga::Genes, ga::Evaluation> cache_;
  long computed_ = 0;
};

}  // namespace rrr
