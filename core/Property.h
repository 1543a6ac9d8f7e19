#pragma once
// An observable value: views read it and subscribe to changes, so one call binds a widget to it
// (widgets/Bind.h) and a model stays free of widgets. Observers run synchronously on set().
#include <functional>
#include <utility>
#include <vector>

namespace fivrs {

template <typename T> class Property {
 public:
  using Observer = std::function<void(const T&)>;

  explicit Property(T initial = T{}) : value_(std::move(initial)) {}
  Property(const Property&) = delete;
  Property& operator=(const Property&) = delete;

  const T& get() const { return value_; }
  operator const T&() const { return value_; }

  // Returns true when the value changed (observers were told).
  bool set(const T& v) {
    if (value_ == v) return false;
    value_ = v;
    // Copy: an observer may subscribe another while we iterate.
    const auto observers = observers_;
    for (const auto& o : observers)
      if (o.second) o.second(value_);
    return true;
  }

  // Returns a handle for unobserve().
  int observe(Observer o) {
    observers_.emplace_back(++lastHandle_, std::move(o));
    return lastHandle_;
  }
  void unobserve(int handle) {
    for (auto it = observers_.begin(); it != observers_.end(); ++it)
      if (it->first == handle) { observers_.erase(it); return; }
  }

 private:
  T value_;
  std::vector<std::pair<int, Observer>> observers_;
  int lastHandle_ = 0;
};

}  // namespace fivrs
