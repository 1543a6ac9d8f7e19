#pragma once
// Runs a long read (a 20-minute recording, its metrics) on a worker thread while the GUI thread
// keeps handling events: the views repaint, a live drilling session's frames and an immersive
// session's heartbeats go on. User input waits until it is done (a busy dialog says why after
// 400 ms). The work cannot be interrupted, so there is no Cancel button.
#include <QString>

#include <exception>
#include <functional>
#include <optional>

class QWidget;

namespace fivrs {

// Runs `work` on a thread of its own and returns when it is done; what it throws is thrown here.
void runResponsively(QWidget* dialogParent, const QString& label, const std::function<void()>& work);

template <typename T>
T runResponsively(QWidget* dialogParent, const QString& label, const std::function<T()>& work) {
  std::optional<T> result;
  runResponsively(dialogParent, label, [&] { result.emplace(work()); });
  return std::move(*result);
}

}  // namespace fivrs
