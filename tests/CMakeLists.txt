find_package(GTest REQUIRED)
include(GoogleTest)
set(SSFSRVM_TEST_DATA "${SSFSRVM_SHARED_DATA}")

# Tests that need ../shared/data skip (GTEST_SKIP) when it is absent; the path can be overridden
# at run time with SSFSRVM_DATA_DIR.
function(ssfsrvm_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ssfsrvm_warnings)
  target_compile_definitions(${name} PRIVATE SSFSRVM_DATA_DIR_DEFAULT="${SSFSRVM_TEST_DATA}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(solver)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(app)
add_subdirectory(fuzz)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  add_subdirectory(mpi)
endif()
