# Expert references (io/replay/ExpertReference): fractions, refusals, the NRRD, the final product.
fivrs_add_test(test_expert_reference SOURCES test_expert_reference.cpp LIBS fivrs_io_replay)
