fivrs_add_test(test_document SOURCES test_document.cpp LIBS fivrs_core)
fivrs_add_test(test_slice_imager SOURCES test_slice_imager.cpp LIBS fivrs_core)
