# NIfTI through ITK's ImageIO (no image pipeline: it reads straight into our buffer).
find_package(ZLIB REQUIRED)
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONIFTI)
add_library(fivrs_io_nifti STATIC NiftiStorage.cpp)
target_include_directories(fivrs_io_nifti PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(fivrs_io_nifti PUBLIC fivrs_core fivrs_io_common PRIVATE ${ITK_LIBRARIES} ZLIB::ZLIB)
fivrs_module_headers(fivrs_io_nifti io/nifti)
