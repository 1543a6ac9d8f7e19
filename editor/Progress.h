#pragma once
// How a running effect reports how far it is and learns that it should stop. The effect runs on
// a worker thread; `report` is called there, so whoever listens (a Qt panel) must hand the value
// over to its own thread. A cancelled effect throws EditCancelled before anything is committed,
// which is what makes "cancel changes nothing" true.
#include <atomic>
#include <functional>
#include <stdexcept>

namespace fivrs::editor {

struct EditCancelled : std::runtime_error {
  EditCancelled() : std::runtime_error("the edit was cancelled") {}
};

class Progress {
 public:
  Progress() = default;
  Progress(std::function<void(double)> report, const std::atomic<bool>* cancel)
      : report_(std::move(report)), cancel_(cancel) {}

  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  // Throws EditCancelled when cancelled; call between steps.
  void check() const {
    if (cancelled()) throw EditCancelled();
  }
  // Reports the fraction done (0..1) without checking (for callbacks that must not throw).
  void report(double fraction) const {
    if (report_) report_(fraction < 0 ? 0 : fraction > 1 ? 1 : fraction);
  }
  // Reports the fraction done and checks for cancel.
  void set(double fraction) const {
    report(fraction);
    check();
  }
  // A view on the sub-range [from, to] of this progress, for one step of a longer effect.
  Progress part(double from, double to) const {
    if (!report_) return Progress(nullptr, cancel_);
    auto outer = report_;
    return Progress([outer, from, to](double f) { outer(from + (to - from) * f); }, cancel_);
  }

 private:
  std::function<void(double)> report_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace fivrs::editor
