# Multi-atlas segmentation (issue 17): synthetic atlas intensities from segment names, the axis
# orientation search, ITK registration (v4 rigid and affine, diffeomorphic demons), label transfer
# and fusion.
# Plain C++ on core's types; ITK stays in the .cpp files (and the internal headers they share).
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKRegistrationMethodsv4 ITKMetricsv4 ITKOptimizersv4
  ITKTransform ITKImageGrid ITKSmoothing ITKLabelVoting ITKPDEDeformableRegistration ITKDisplacementField)
add_library(fivrs_autoseg STATIC
  AutosegTypes.h AutoSegmenter.cpp AutoSegmenter.h
  SyntheticIntensity.cpp SyntheticIntensity.h LabelTable.cpp LabelTable.h
  OrientationSearch.cpp OrientationSearch.h AtlasFrame.h
  ItkImages.cpp ItkImages.h Registration.cpp Registration.h
  LabelFusion.cpp LabelFusion.h SideFinder.cpp SideFinder.h)
target_include_directories(fivrs_autoseg PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(fivrs_autoseg PUBLIC fivrs_core PRIVATE ${ITK_LIBRARIES})
fivrs_module_headers(fivrs_autoseg autoseg)
# ITK 5.2's neighborhood iterators offset a null buffer pointer they never dereference (see
# editor/CMakeLists.txt): only UBSan's pointer-overflow check, only here.
if(FIVRS_SANITIZE)
  target_compile_options(fivrs_autoseg PRIVATE -fno-sanitize=pointer-overflow)
endif()
