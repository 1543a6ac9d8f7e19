# fivrs-cli: the commands are libraries (the tests call them in-process, compiled once), the
# executable only parses the command line and dispatches. It links the light commands (info,
# convert, pacs, edit: the readers and writers, DICOM networking, the segment editor); the heavy
# ones (render, drill, replay, metrics: VTK, the engine, HDF5) are in the module
# fivrs-cli-heavy.so beside it, loaded only when one of them runs (HeavyCommands.h), so that the
# light ones start without mapping and relocating a hundred more shared libraries.
add_library(fivrs_cli_light STATIC
  CliFail.h
  DataCommands.cpp DataCommands.h
  PacsCommand.cpp PacsCommand.h
  EditCommand.cpp EditCommand.h
  BatchCommand.cpp BatchCommand.h
  AutosegCommand.cpp AutosegCommand.h)
fivrs_module_headers(fivrs_cli_light app/cli)
target_link_libraries(fivrs_cli_light PUBLIC fivrs_batch fivrs_editor fivrs_autoseg fivrs_io fivrs_io_pacs PRIVATE nlohmann_json::nlohmann_json)

# Every command, for the tests that run them in-process.
add_library(fivrs_cli_commands STATIC
  RenderCommand.cpp RenderCommand.h
  DrillCommand.cpp DrillCommand.h
  ReplayCommand.cpp ReplayCommand.h
  MetricsCommand.cpp MetricsCommand.h
  ReferenceCommand.cpp ReferenceCommand.h
  StudyTable.cpp StudyTable.h StudyCommand.cpp StudyCommand.h
  ReportCommand.cpp ReportCommand.h)
fivrs_module_headers(fivrs_cli_commands app/cli)
target_link_libraries(fivrs_cli_commands PUBLIC fivrs_cli_light fivrs_report fivrs_engine fivrs_io fivrs_sim fivrs_sim_metrics fivrs_io_replay fivrs_vtk
  PRIVATE nlohmann_json::nlohmann_json)

# The static libraries a shared module links must be position-independent: walks the project's
# libraries that TARGET links, directly or not, and sets POSITION_INDEPENDENT_CODE on them.
function(fivrs_position_independent target)
  get_property(done GLOBAL PROPERTY fivrs_pic_done)
  if(target IN_LIST done)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY fivrs_pic_done ${target})
  get_target_property(imported ${target} IMPORTED)
  get_target_property(type ${target} TYPE)
  if(imported OR type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  if(type STREQUAL "STATIC_LIBRARY")
    set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE ON)
  endif()
  get_target_property(deps ${target} LINK_LIBRARIES)
  foreach(dep IN LISTS deps)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
    if(TARGET ${dep})
      fivrs_position_independent(${dep})
    endif()
  endforeach()
endfunction()

add_library(fivrs_cli_heavy MODULE HeavyModule.cpp HeavyCommands.h)
target_link_libraries(fivrs_cli_heavy PRIVATE fivrs_cli_commands)
fivrs_position_independent(fivrs_cli_commands)
# Only the entry is exported: the module's copies of the static libraries stay its own
# (--exclude-libs), and it must resolve everything from its own libraries (-z defs).
set_target_properties(fivrs_cli_heavy PROPERTIES
  PREFIX "" OUTPUT_NAME fivrs-cli-heavy
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(fivrs_cli_heavy PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,defs)

add_executable(fivrs-cli main.cpp HeavyLoader.cpp HeavyCommands.h)
target_link_libraries(fivrs-cli PRIVATE fivrs_cli_light nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Shared libraries nothing in the light commands calls are not even loaded.
target_link_options(fivrs-cli PRIVATE -Wl,--as-needed)
add_dependencies(fivrs-cli fivrs_cli_heavy)
