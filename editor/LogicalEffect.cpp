#include "LogicalEffect.h"

#include <stdexcept>

namespace fivrs::editor {

LogicalEffect::LogicalEffect(LogicalOperation operation, std::string other)
    : operation_(operation), other_(std::move(other)) {
  if (other_.empty()) throw std::invalid_argument("a logical operation needs the other segment's name");
}

std::string LogicalEffect::describe() const {
  const char* op = operation_ == LogicalOperation::Copy       ? "copy "
                   : operation_ == LogicalOperation::Add      ? "add "
                   : operation_ == LogicalOperation::Subtract ? "subtract "
                                                              : "intersect with ";
  return op + other_;
}

EffectResult LogicalEffect::apply(const EffectInput& input, const Progress& progress) const {
  if (!input.other) throw std::invalid_argument("segment '" + other_ + "' was not given to the logical operation");
  const BinaryMask& a = input.segment;
  const BinaryMask& b = *input.other;
  if (a.size() != b.size()) throw std::invalid_argument("the two segments are on different grids");
  EffectResult out{BinaryMask(a.geometry()), {}};
  for (std::size_t n = 0; n < a.size(); ++n) {
    bool v = false;
    switch (operation_) {
      case LogicalOperation::Copy: v = b.at(n); break;
      case LogicalOperation::Add: v = a.at(n) || b.at(n); break;
      case LogicalOperation::Subtract: v = a.at(n) && !b.at(n); break;
      case LogicalOperation::Intersect: v = a.at(n) && b.at(n); break;
    }
    out.segment.set(n, v);
  }
  progress.set(1);
  return out;
}

}  // namespace fivrs::editor
