# fivrs_module_headers(<target> <folder> [SUBFOLDERS <sub>...])
#
# Gives a module its own include root. Users include a module's headers by their path in the
# repository ("core/Volume.h", "sim/streams/Pose.h"); the root that resolves those paths is a
# folder of the build tree holding links to that module's headers only (and to the listed
# subfolders that belong to it), so a target sees a module's headers exactly when it links the
# module. The repository root itself is no include path: a crossing that CMake does not declare
# fails to compile. scripts/check-dependencies.py checks the same table on the #include lines.
function(fivrs_module_headers target folder)
  cmake_parse_arguments(M "" "" "SUBFOLDERS" ${ARGN})
  set(stage ${CMAKE_BINARY_DIR}/include/${target})
  set(dest ${stage}/${folder})
  file(MAKE_DIRECTORY ${dest})
  # Re-globbed at every build, so a new header is staged without a manual re-configure.
  file(GLOB headers CONFIGURE_DEPENDS ${FIVRS_SOURCE_DIR}/${folder}/*.h)
  set(wanted "")
  foreach(h IN LISTS headers)
    get_filename_component(name ${h} NAME)
    list(APPEND wanted ${name})
    if(NOT EXISTS ${dest}/${name})
      file(CREATE_LINK ${h} ${dest}/${name} SYMBOLIC)
    endif()
  endforeach()
  foreach(sub IN LISTS M_SUBFOLDERS)
    list(APPEND wanted ${sub})
    if(NOT EXISTS ${dest}/${sub})
      file(CREATE_LINK ${FIVRS_SOURCE_DIR}/${folder}/${sub} ${dest}/${sub} SYMBOLIC)
    endif()
  endforeach()
  # Links to headers that were moved or deleted go, so a stale path cannot still resolve.
  file(GLOB staged LIST_DIRECTORIES true RELATIVE ${dest} ${dest}/*)
  foreach(name IN LISTS staged)
    if(NOT name IN_LIST wanted)
      file(REMOVE ${dest}/${name})
    endif()
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${stage})
  else()
    target_include_directories(${target} PUBLIC ${stage})
  endif()
endfunction()
