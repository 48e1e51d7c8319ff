// Batches sized by time, so a cancel lands within a second whatever an item costs (knn with
// k = 5000 costs a thousand times what k = 5 does): the caller runs each batch in parallel and
// reports progress (and so checks cancel) between batches, on the calling thread.
#pragma once
#include <Eigen/Core>

#include <algorithm>
#include <chrono>

namespace rq::detail {

class TimedBatches {
 public:
  // Items [0, n); each batch aims at `seconds` (the first holds `first` items: few, as one item
  // may cost milliseconds; batches then grow by at most 8x each).
  explicit TimedBatches(Eigen::Index n, double seconds = 0.1, Eigen::Index first = 8)
      : n_(n), seconds_(seconds), size_(std::max<Eigen::Index>(1, first)) {}

  // The end of the batch that starts at `start` (the previous batch's end, or 0).
  Eigen::Index next(Eigen::Index start) {
    const auto now = std::chrono::steady_clock::now();
    if (start > 0 && last_items_ > 0) {
      const double took = std::chrono::duration<double>(now - last_).count();
      const double rate = double(last_items_) / std::max(took, 1e-6);  // items per second
      const double want = std::clamp(rate * seconds_, 1.0, 8.0 * double(last_items_));  // grow at most 8x
      size_ = Eigen::Index(want);
    }
    last_ = now;
    const Eigen::Index end = std::min(n_, start + size_);
    last_items_ = end - start;
    return end;
  }

 private:
  Eigen::Index n_;
  double seconds_;
  Eigen::Index size_;
  Eigen::Index last_items_ = 0;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace rq::detail
