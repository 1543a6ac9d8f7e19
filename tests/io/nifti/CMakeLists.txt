fivrs_add_test(test_nifti SOURCES test_nifti.cpp LIBS fivrs_io_nifti)
