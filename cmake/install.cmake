# `cmake --install build --prefix DIR` installs the library for other CMake projects:
#   find_package(hitmm REQUIRED)            # finds Torch and nlohmann_json too
#   target_link_libraries(app PRIVATE hitmm::hitmm)
# The public headers are the ones a user includes (the Pipeline, the Interaction and its files,
# the errors): they include nothing else of hitmm.
include(CMakePackageConfigHelpers)

set(HITMM_PUBLIC_HEADERS
  core/errors.h
  motion/interaction.h
  motion/interaction_io.h
  sample/pipeline.h
  sample/sampling_options.h
  text/prompt_reading.h
)
foreach(header ${HITMM_PUBLIC_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/native/include/hitmm/${header}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hitmm/${folder})
endforeach()

# The Pipeline's layers, as static libraries, and one target that links them all.
add_library(hitmm_library INTERFACE)
target_link_libraries(hitmm_library INTERFACE hitmm_sample)
set_target_properties(hitmm_library PROPERTIES EXPORT_NAME hitmm)
install(TARGETS hitmm_library hitmm_sample hitmm_model hitmm_text hitmm_tokenizer hitmm_motion hitmm_core
        EXPORT hitmmTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS hitmm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT hitmmTargets NAMESPACE hitmm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hitmm)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hitmmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hitmmConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hitmm)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hitmmConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hitmmConfig.cmake ${PROJECT_BINARY_DIR}/hitmmConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hitmm)
