fivrs_add_test(test_drill_sound SOURCES test_drill_sound.cpp LIBS fivrs_sim)
fivrs_add_test(test_drill_simulation SOURCES test_drill_simulation.cpp LIBS fivrs_sim)
fivrs_add_test(test_stroke_history SOURCES test_stroke_history.cpp LIBS fivrs_sim)
# Allocation counting replaces operator new: not under the sanitizers, which own the allocator.
if(NOT FIVRS_SANITIZE)
  fivrs_add_test(test_tick_allocations SOURCES test_tick_allocations.cpp LIBS fivrs_sim)
endif()
fivrs_add_test(test_scenario SOURCES test_scenario.cpp LIBS fivrs_sim)
add_subdirectory(metrics)
