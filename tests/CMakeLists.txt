find_package(GTest REQUIRED)
include(GoogleTest)

set(HITMM_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

add_executable(hitmm_tests
  cpp/test_rotations.cpp
  cpp/test_kinematics.cpp
  cpp/test_features.cpp
  cpp/test_root_relative.cpp
  cpp/test_interaction.cpp
  cpp/test_bvh.cpp
  cpp/test_npy.cpp
  cpp/test_corrupt_inputs.cpp
  cpp/test_cmu_pair.cpp
  cpp/test_dataset.cpp
)
target_link_libraries(hitmm_tests PRIVATE hitmm_data GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(hitmm_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_tests PRIVATE <ATen/ATen.h> <gtest/gtest.h>)
gtest_discover_tests(hitmm_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")

include(cpp/data/tests.cmake)
include(cpp/synth/tests.cmake)
include(cpp/tokenizer/tests.cmake)
include(cpp/train/tests.cmake)
include(cpp/text/tests.cmake)
include(cpp/model/tests.cmake)
include(cpp/sample/tests.cmake)
include(cpp/eval/tests.cmake)

if(HITMM_BUILD_PYTHON)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${HITMM_PYTHON_DIR};HITMM_TEST_DATA_DIR=${HITMM_TEST_DATA_DIR};HITMM_CLI=$<TARGET_FILE:hitmm>")

  find_program(BLENDER_EXECUTABLE blender)
  if(BLENDER_EXECUTABLE)
    add_test(NAME blender_tests
      COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
              --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_tests.py)
    set_tests_properties(blender_tests PROPERTIES
      ENVIRONMENT "PYTHONPATH=${HITMM_PYTHON_DIR};HITMM_TEST_DATA_DIR=${HITMM_TEST_DATA_DIR}")
    # The add-on in a real window (its threaded, modal Generate; undo): needs an X server, Xvfb.
    find_program(XVFB_RUN_EXECUTABLE xvfb-run)
    if(XVFB_RUN_EXECUTABLE)
      add_test(NAME blender_gui_tests
        COMMAND ${XVFB_RUN_EXECUTABLE} -a -s "-screen 0 1024x768x24"
                ${BLENDER_EXECUTABLE} --factory-startup --window-geometry 0 0 800 600 --enable-event-simulate
                --python-exit-code 1 --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_gui_tests.py)
      set_tests_properties(blender_gui_tests PROPERTIES
        ENVIRONMENT "PYTHONPATH=${HITMM_PYTHON_DIR};HITMM_TEST_DATA_DIR=${HITMM_TEST_DATA_DIR}"
        TIMEOUT 300)
    else()
      message(WARNING "xvfb-run not found (Debian packages xvfb, xauth): the Blender GUI tests are not registered")
    endif()
  else()
    message(WARNING "blender not found: the headless Blender tests are not registered")
  endif()
endif()
