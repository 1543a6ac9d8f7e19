# The segment editor's logic: segment masks and the masking rule, the effects (threshold, brush,
# islands, margin, smoothing, logical operators, fill between slices), undo/redo, the worker-thread
# runner and the effects' text spelling. Plain C++ and ITK's filters, no Qt: fivrs-cli edit and
# the (future) editor panel in widgets/ share it.
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKConnectedComponents ITKDistanceMap
  ITKBinaryMathematicalMorphology ITKMathematicalMorphology ITKLabelVoting ITKThresholding)
find_package(Threads REQUIRED)
add_library(fivrs_editor STATIC
  BinaryMask.cpp BinaryMask.h Progress.h Effect.h ItkBridge.cpp ItkBridge.h
  ThresholdEffect.cpp ThresholdEffect.h BrushEffect.cpp BrushEffect.h
  IslandsEffect.cpp IslandsEffect.h MarginEffect.cpp MarginEffect.h
  SmoothingEffect.cpp SmoothingEffect.h LogicalEffect.cpp LogicalEffect.h
  FillBetweenSlicesEffect.cpp FillBetweenSlicesEffect.h
  SegmentMasks.cpp SegmentMasks.h EditHistory.cpp EditHistory.h
  SegmentEditor.cpp SegmentEditor.h EffectRunner.cpp EffectRunner.h
  EffectSpec.cpp EffectSpec.h)
# ITK stays private: only ItkBridge.h and the effects' .cpp files include it.
target_include_directories(fivrs_editor PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(fivrs_editor PUBLIC fivrs_core Threads::Threads PRIVATE ${ITK_LIBRARIES})
fivrs_module_headers(fivrs_editor editor)
# ITK 5.2's neighborhood iterator (itkConstNeighborhoodIterator.hxx:705, instantiated here by the
# contour and morphology filters) adds a negative offset to a null buffer pointer it never
# dereferences; UBSan's pointer-overflow check stops the sanitizer build on it. Only that check,
# only in this library's ITK code (GCC's UBSan has no runtime suppression for it).
if(FIVRS_SANITIZE)
  target_compile_options(fivrs_editor PRIVATE -fno-sanitize=pointer-overflow)
endif()
