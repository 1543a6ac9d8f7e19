# Multi-atlas segmentation (autoseg/): registration and orientation search on a synthetic
# temporal bone with known motions, fusion on hand-made votes, bad inputs; fivrs-cli autoseg end
# to end on the shared FIVRS anatomies is the acceptance check (../shared/acceptance/autoseg).
fivrs_add_test(test_autoseg SOURCES AutosegFixtures.h test_autoseg.cpp LIBS fivrs_autoseg)
fivrs_add_test(test_autoseg_fusion SOURCES AutosegFixtures.h test_autoseg_fusion.cpp LIBS fivrs_autoseg)
# The side finder on the demo anatomy (a right ear in LPS) and on the shared FIVRS anatomies.
fivrs_add_test(test_autoseg_side SOURCES test_autoseg_side.cpp LIBS fivrs_autoseg fivrs_io)
