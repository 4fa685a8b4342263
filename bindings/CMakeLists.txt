# The _hitmm module, built for Debian's python3 (the interpreter Debian's Blender embeds), and the
# pure-Python package around it, assembled in ${HITMM_PYTHON_DIR}/hitmm.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(Python_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

pybind11_add_module(_hitmm module.cpp bind_motion.cpp bind_pipeline.cpp)
target_precompile_headers(_hitmm PRIVATE <ATen/ATen.h>)
target_link_libraries(_hitmm PRIVATE hitmm_data hitmm_sample)
set_target_properties(_hitmm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HITMM_PYTHON_DIR}/hitmm)

set(hitmm_py_files __init__.py __init__.pyi py.typed model.py _python_check.py)
foreach(f ${hitmm_py_files})
  configure_file(python/hitmm/${f} ${HITMM_PYTHON_DIR}/hitmm/${f} COPYONLY)
endforeach()
# The Python the module is built for, checked by the package at import (_python_check.py).
configure_file(python/hitmm/_build_info.py.in ${HITMM_PYTHON_DIR}/hitmm/_build_info.py @ONLY)

# The Blender add-on as one installable zip, carrying this build's native module and the bundled
# model: cmake --build build --target addon_zip  ->  build/hitmm_addon.zip
add_custom_target(addon_zip
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/blender_addon/make_zip.py ${HITMM_PYTHON_DIR}
          ${PROJECT_SOURCE_DIR}/models/default ${PROJECT_BINARY_DIR}/hitmm_addon.zip
  DEPENDS _hitmm
  COMMENT "hitmm_addon.zip: the Blender add-on with the native module and the default model")
