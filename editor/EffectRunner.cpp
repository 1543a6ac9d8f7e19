#include "EffectRunner.h"

#include <exception>
#include <new>

namespace fivrs::editor {

EffectRunner::~EffectRunner() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

bool EffectRunner::start(PreparedEdit edit, ProgressCallback progress, FinishedCallback finished) {
  if (worker_.joinable()) return false;
  cancel_.store(false);
  running_.store(true);
  worker_ = std::thread([this, e = std::move(edit), progress = std::move(progress),
                         finished = std::move(finished)]() mutable {
    RunOutcome out;
    try {
      out.result = e.run(Progress(progress, &cancel_));
      // A cancel that arrives after the last check still wins: the user asked for nothing.
      out.status = cancel_.load() ? RunOutcome::Status::Cancelled : RunOutcome::Status::Done;
    } catch (const EditCancelled&) {
      out.status = RunOutcome::Status::Cancelled;
    } catch (const std::bad_alloc&) {
      out.status = RunOutcome::Status::Failed;
      out.error = "out of memory while running " + e.label;
    } catch (const std::exception& ex) {
      out.status = RunOutcome::Status::Failed;
      out.error = e.label + " failed: " + ex.what();
    }
    if (out.status != RunOutcome::Status::Done) out.result = EffectResult{};
    out.edit = std::move(e);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outcome_ = std::move(out);
    }
    running_.store(false);
    if (finished) finished();
  });
  return true;
}

RunOutcome EffectRunner::take() {
  if (worker_.joinable()) worker_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  RunOutcome out = std::move(outcome_);
  outcome_ = RunOutcome{};
  return out;
}

}  // namespace fivrs::editor
