#pragma once
// Runs one prepared edit on a worker thread (std::thread) with progress and cancel, and hands the
// result back for the owner to commit (SegmentEditor::commit). A Qt panel wraps it as:
//   runner.start(editor.prepare(i, effect), onProgress, onFinished)  // both called on the worker:
//                                                                    // post them to the GUI thread
//   cancel button -> runner.cancel()
//   on the posted "finished": auto r = runner.take(); if (r.status == Done) editor.commit(r.edit, r.result)
// One edit at a time; the destructor cancels and joins.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "SegmentEditor.h"

namespace fivrs::editor {

struct RunOutcome {
  enum class Status { Done, Cancelled, Failed };
  Status status = Status::Failed;
  std::string error;  // for Failed
  PreparedEdit edit;
  EffectResult result;  // for Done
};

class EffectRunner {
 public:
  using ProgressCallback = std::function<void(double fraction)>;
  using FinishedCallback = std::function<void()>;

  EffectRunner() = default;
  EffectRunner(const EffectRunner&) = delete;
  EffectRunner& operator=(const EffectRunner&) = delete;
  ~EffectRunner();

  // Starts the edit; false when one is still running or not taken yet. The callbacks are called on
  // the worker thread; `finished` is the last thing the worker does.
  bool start(PreparedEdit edit, ProgressCallback progress = {}, FinishedCallback finished = {});
  // Asks the running edit to stop; it then ends as Cancelled, having changed nothing.
  void cancel() { cancel_.store(true); }
  bool running() const { return running_.load(); }
  // Waits for the edit to end and returns its outcome (the runner is then free again); Failed with
  // an empty error when nothing was started.
  RunOutcome take();

 private:
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  std::mutex mutex_;
  RunOutcome outcome_;
};

}  // namespace fivrs::editor
