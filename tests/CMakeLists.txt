find_package(GTest REQUIRED)
include(GoogleTest)

set(HITMM_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

include(cpp/motion/tests.cmake)
include(cpp/data/tests.cmake)
include(cpp/synth/tests.cmake)
# text first: the other torch test targets reuse its precompiled header
include(cpp/text/tests.cmake)
include(cpp/tokenizer/tests.cmake)
include(cpp/train/tests.cmake)
include(cpp/model/tests.cmake)
include(cpp/sample/tests.cmake)
include(cpp/eval/tests.cmake)

# The installed library and its package config, used by an outside project (examples/cpp).
add_test(NAME install_tree_example
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_tree_example
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_example.cmake)
set_tests_properties(install_tree_example PROPERTIES TIMEOUT 900 ENVIRONMENT "HITMM_NUM_THREADS=1")

# ASan + UBSan on the reader layers' tests and 15 s of libFuzzer per reader (scripts/sanitize.sh
# builds its own clang tree beside this one).
find_program(CLANGXX_EXECUTABLE clang++)
if(CLANGXX_EXECUTABLE AND NOT HITMM_SANITIZE)
  add_test(NAME sanitizers
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh --seconds 15 --build ${PROJECT_BINARY_DIR}/sanitize)
  set_tests_properties(sanitizers PROPERTIES TIMEOUT 2400)
elseif(NOT CLANGXX_EXECUTABLE)
  message(WARNING "clang++ not found (scripts/setup.sh installs it): the sanitizer and fuzz test is not registered")
endif()

if(HITMM_BUILD_PYTHON)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${HITMM_PYTHON_DIR};HITMM_TEST_DATA_DIR=${HITMM_TEST_DATA_DIR};HITMM_CLI=$<TARGET_FILE:hitmm>")

  find_program(BLENDER_EXECUTABLE blender)
  if(BLENDER_EXECUTABLE)
    # The add-on in a real window (its threaded, modal Generate; undo) needs an X server, Xvfb.
    find_program(XVFB_RUN_EXECUTABLE xvfb-run)
    if(NOT XVFB_RUN_EXECUTABLE)
      message(WARNING "xvfb-run not found (Debian packages xvfb, xauth): the Blender GUI tests are not registered")
    endif()
    # Each suite twice: the model in Blender's Python, and (_executable) out of process through the
    # hitmm executable, as in a Blender whose Python cannot import the native module.
    foreach(variant "" "_executable")
      set(env "PYTHONPATH=${HITMM_PYTHON_DIR}" "HITMM_TEST_DATA_DIR=${HITMM_TEST_DATA_DIR}" "HITMM_CLI=$<TARGET_FILE:hitmm>")
      if(variant)
        list(APPEND env "HITMM_ADDON_BACKEND=executable")
      endif()
      add_test(NAME blender_tests${variant}
        COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
                --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_tests.py)
      set_tests_properties(blender_tests${variant} PROPERTIES ENVIRONMENT "${env}")
      if(XVFB_RUN_EXECUTABLE)
        add_test(NAME blender_gui_tests${variant}
          COMMAND ${XVFB_RUN_EXECUTABLE} -a -s "-screen 0 1024x768x24"
                  ${BLENDER_EXECUTABLE} --factory-startup --window-geometry 0 0 800 600 --enable-event-simulate
                  --python-exit-code 1 --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_gui_tests.py)
        set_tests_properties(blender_gui_tests${variant} PROPERTIES ENVIRONMENT "${env}" TIMEOUT 300)
      endif()
    endforeach()
  else()
    message(WARNING "blender not found: the headless Blender tests are not registered")
  endif()
endif()
