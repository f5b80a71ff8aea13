add_subdirectory(cli)
if(SSFSRVM_BUILD_WORKBENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/workbench/CMakeLists.txt)
  add_subdirectory(workbench)
endif()
