#pragma once
// An observable value: views read it and subscribe to changes, so one call binds a widget to it
// (widgets/Bind.h) and a model stays free of widgets. Observers run synchronously on set().
//
// observe() returns a Subscription that unsubscribes when it is destroyed: an observer lives
// exactly as long as whoever holds its subscription, so a view that goes away stops being called
// without having to remember to. Either side may go first: a subscription that outlives its
// property does nothing when it is destroyed.
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace fivrs {

namespace detail {
// The observers of one property, shared with its subscriptions so they can tell it is gone.
struct ObserverList {
  virtual ~ObserverList() = default;
  virtual void remove(int id) = 0;
};
}  // namespace detail

// Move-only; destroying it (or reset()) removes the observer it was returned for.
class [[nodiscard]] Subscription {
 public:
  Subscription() = default;
  Subscription(std::weak_ptr<detail::ObserverList> list, int id) : list_(std::move(list)), id_(id) {}
  Subscription(Subscription&& o) noexcept : list_(std::move(o.list_)), id_(std::exchange(o.id_, 0)) {}
  Subscription& operator=(Subscription&& o) noexcept {
    if (this != &o) {
      reset();
      list_ = std::move(o.list_);
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  ~Subscription() { reset(); }

  void reset() {
    if (auto list = list_.lock()) list->remove(id_);
    list_.reset();
    id_ = 0;
  }
  bool active() const { return id_ != 0 && !list_.expired(); }

 private:
  std::weak_ptr<detail::ObserverList> list_;
  int id_ = 0;
};

template <typename T> class Property {
 public:
  using Observer = std::function<void(const T&)>;

  explicit Property(T initial = T{}) : value_(std::move(initial)), observers_(std::make_shared<Observers>()) {}
  Property(const Property&) = delete;
  Property& operator=(const Property&) = delete;

  const T& get() const { return value_; }
  operator const T&() const { return value_; }

  // Returns true when the value changed (observers were told).
  bool set(const T& v) {
    if (value_ == v) return false;
    value_ = v;
    // Copy: an observer may subscribe or unsubscribe another while we iterate; one removed
    // meanwhile is not called.
    const auto entries = observers_->entries;
    for (const auto& e : entries)
      if (observers_->contains(e.first)) e.second(value_);
    return true;
  }

  Subscription observe(Observer o) {
    const int id = ++observers_->lastId;
    observers_->entries.emplace_back(id, std::move(o));
    return Subscription(observers_, id);
  }

  std::size_t observerCount() const { return observers_->entries.size(); }

 private:
  struct Observers final : detail::ObserverList {
    std::vector<std::pair<int, Observer>> entries;
    int lastId = 0;
    void remove(int id) override {
      for (auto it = entries.begin(); it != entries.end(); ++it)
        if (it->first == id) {
          entries.erase(it);
          return;
        }
    }
    bool contains(int id) const {
      for (const auto& e : entries)
        if (e.first == id) return true;
      return false;
    }
  };

  T value_;
  std::shared_ptr<Observers> observers_;
};

}  // namespace fivrs
