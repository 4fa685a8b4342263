# The installed library works for an outside CMake project: installs this build into a fresh
# prefix, builds examples/cpp against it with find_package(hitmm), and runs the example on the
# bundled model. Run by ctest as
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P install_example.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_example.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(header core/errors.h motion/interaction.h motion/interaction_io.h sample/pipeline.h sample/sampling_options.h text/prompt_reading.h)
  if(NOT EXISTS ${prefix}/include/hitmm/${header})
    message(FATAL_ERROR "the installed tree lacks the public header hitmm/${header}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/hitmm/model)
  message(FATAL_ERROR "the installed tree holds private headers (include/hitmm/model)")
endif()

run("configuring examples/cpp" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/cpp -B ${WORK_DIR}/build
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run("building examples/cpp" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("running the example" ${WORK_DIR}/build/hitmm_example "two people shake hands" ${WORK_DIR}/shake.json
    ${SOURCE_DIR}/models/default 2)
file(READ ${WORK_DIR}/shake.json json)
string(JSON format GET "${json}" format)
string(JSON frames GET "${json}" n_frames)
if(NOT format STREQUAL "hitmm.interaction" OR NOT frames EQUAL 60)
  message(FATAL_ERROR "the example wrote format '${format}' with ${frames} frames; expected hitmm.interaction, 60 (2 s at 30 fps)")
endif()
message(STATUS "installed hitmm: examples/cpp built and generated ${frames} frames")
