fivrs_add_test(test_drill_sound SOURCES test_drill_sound.cpp LIBS fivrs_sim)
fivrs_add_test(test_drill_simulation SOURCES test_drill_simulation.cpp LIBS fivrs_sim)
fivrs_add_test(test_scenario SOURCES test_scenario.cpp LIBS fivrs_sim)
