fivrs_add_test(test_adf SOURCES test_adf.cpp LIBS fivrs_io_adf)
