# fivrs_add_test(NAME SOURCES ... LIBS ... [GUI])
# GUI tests run under their own Xvfb (tests/run-with-xvfb.sh, xcb, llvmpipe); the others run
# headless on Qt's offscreen platform.
function(fivrs_add_test name)
  cmake_parse_arguments(T "GUI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # Qt Gui for the image helpers (ImageCompare.h) every render test uses.
  target_link_libraries(${name} PRIVATE Qt6::Test Qt6::Gui ${T_LIBS})
  target_include_directories(${name} PRIVATE ${FIVRS_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FIVRS_SHARED_DATA_DIR="${FIVRS_SHARED_DATA_DIR}"
    FIVRS_BASELINE_DIR="${FIVRS_SOURCE_DIR}/tests/baselines")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(T_GUI)
    add_test(NAME ${name} COMMAND ${FIVRS_SOURCE_DIR}/tests/run-with-xvfb.sh $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES LABELS gui)
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(editor)
add_subdirectory(autoseg)
add_subdirectory(render)
add_subdirectory(io)
add_subdirectory(devices)
add_subdirectory(plugins)
add_subdirectory(sim)
add_subdirectory(engine)
add_subdirectory(batch)
add_subdirectory(vtk_ext)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(fuzz)
fivrs_add_test(test_image_compare SOURCES support/test_image_compare.cpp)

# The layers: every #include against ARCHITECTURE.md's dependency table, and the checker itself on
# small trees with known crossings.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_check_dependencies
  COMMAND Python3::Interpreter ${FIVRS_SOURCE_DIR}/tests/arch/test_check_dependencies.py)
