#pragma once
// Islands: the segment's face-connected components (6-connectivity, as Slicer's Islands effect
// uses: two voxels touching only at an edge or corner are separate islands), through ITK's
// ConnectedComponentImageFilter and RelabelComponentImageFilter (largest first).
//   keep-largest        only the largest island stays (ties: the one ITK numbers first)
//   remove-smaller      islands with a volume below minMm3 go
//   split               the largest stays, each other island of at least minMm3 becomes a new
//                       segment (largest first), smaller ones go
#include "Effect.h"

namespace fivrs::editor {

enum class IslandsMode { KeepLargest, RemoveSmaller, Split };

class IslandsEffect : public Effect {
 public:
  // std::invalid_argument for a negative or non-finite minMm3.
  explicit IslandsEffect(IslandsMode mode, double minMm3 = 0);
  std::string describe() const override;
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  IslandsMode mode_;
  double minMm3_;
};

}  // namespace fivrs::editor
