fivrs_add_test(test_document SOURCES test_document.cpp LIBS fivrs_model)
