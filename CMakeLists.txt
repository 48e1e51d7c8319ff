cmake_minimum_required(VERSION 3.18)
project(reliquary LANGUAGES CXX)

# One build: the native library, its Python module, the tools and the tests.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(RELIQUARY_TESTS "Build the tests" ON)
option(RELIQUARY_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Blender's Python on Debian is /usr/bin/python3; the module must match it.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python that Blender uses")
find_package(Python3 3.11 EXACT REQUIRED COMPONENTS Interpreter Development.Module)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(embree 4 QUIET)
if(NOT embree_FOUND)
  find_package(embree 3 REQUIRED)
endif()
find_package(pybind11 CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(pugixml REQUIRED)
find_path(FAST_FLOAT_INCLUDE fast_float/fast_float.h REQUIRED)

file(GLOB RELIQUARY_CORE_SOURCES CONFIGURE_DEPENDS native/src/*.cpp native/src/detail/*.cpp)
add_library(reliquary_core STATIC ${RELIQUARY_CORE_SOURCES})
target_include_directories(reliquary_core
  PUBLIC native/include
  PRIVATE native/src ${FAST_FLOAT_INCLUDE})
target_link_libraries(reliquary_core PUBLIC Eigen3::Eigen PRIVATE TBB::tbb embree meshoptimizer::meshoptimizer pugixml::pugixml)

# The Python module goes straight into the add-on package, where Blender and python3 find it.
file(GLOB RELIQUARY_PY_SOURCES CONFIGURE_DEPENDS native/python/*.cpp)
pybind11_add_module(_native ${RELIQUARY_PY_SOURCES})
target_link_libraries(_native PRIVATE reliquary_core TBB::tbb)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # pybind11 links the module with -flto: let GCC run its link-time jobs on every core, not in series.
  target_link_options(_native PRIVATE -flto=auto)
endif()
set_target_properties(_native PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_SOURCE_DIR}/addon/reliquary)

file(GLOB RELIQUARY_TOOLS CONFIGURE_DEPENDS native/tools/*.cpp)
foreach(tool_source ${RELIQUARY_TOOLS})
  get_filename_component(tool_name ${tool_source} NAME_WE)
  add_executable(${tool_name} ${tool_source})
  target_link_libraries(${tool_name} PRIVATE reliquary_core TBB::tbb embree)
  target_include_directories(${tool_name} PRIVATE native/src)
endforeach()

if(RELIQUARY_FUZZ)
  # The core compiled once more, instrumented (clang: libFuzzer + ASan + UBSan), for the fuzzers.
  set(FUZZ_FLAGS -g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  # Only the readers: the fuzzers exercise scan I/O, and a smaller instrumented build keeps CI short.
  add_library(reliquary_fuzz_core STATIC
    native/src/scan_io.cpp native/src/ply_io.cpp native/src/point_cloud.cpp
    native/src/detail/mapped_file.cpp native/src/detail/text_rows.cpp native/src/detail/huge_pages.cpp
    native/src/e57_io.cpp native/src/detail/e57_xml.cpp
    native/src/detail/global_offset.cpp native/src/detail/atomic_file.cpp)
  target_include_directories(reliquary_fuzz_core PUBLIC native/include PRIVATE native/src ${FAST_FLOAT_INCLUDE})
  target_compile_options(reliquary_fuzz_core PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(reliquary_fuzz_core PUBLIC Eigen3::Eigen TBB::tbb embree pugixml::pugixml)
  file(GLOB RELIQUARY_FUZZERS CONFIGURE_DEPENDS native/fuzz/*.cpp)
  foreach(fuzz_source ${RELIQUARY_FUZZERS})
    get_filename_component(fuzz_name ${fuzz_source} NAME_WE)
    add_executable(${fuzz_name} ${fuzz_source})
    target_compile_options(${fuzz_name} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
    target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${fuzz_name} PRIVATE reliquary_fuzz_core)
  endforeach()
endif()

if(RELIQUARY_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB RELIQUARY_TEST_SOURCES CONFIGURE_DEPENDS tests/native/*.cpp)
  add_executable(reliquary_tests ${RELIQUARY_TEST_SOURCES})
  target_link_libraries(reliquary_tests PRIVATE reliquary_core GTest::gtest_main TBB::tbb)
  target_compile_definitions(reliquary_tests PRIVATE RELIQUARY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(reliquary_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS native)

  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/addon;RELIQUARY_BUILD_DIR=${CMAKE_BINARY_DIR}")

  # The walkthrough site in headless Chromium (puppeteer-core from addon/reliquary/web/node_modules,
  # software GL); skipped (exit 77) when chromium is missing.
  find_program(NODE_EXECUTABLE node)
  if(NODE_EXECUTABLE)
    add_test(NAME web.walkthrough COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/web/run_web_test.py)
    set_tests_properties(web.walkthrough PROPERTIES LABELS web TIMEOUT 180 SKIP_RETURN_CODE 77)
  endif()

  # Fuzz each reader, seeded and deterministic (builds an instrumented copy of the core with clang).
  find_program(CLANGXX_EXECUTABLE clang++)
  if(CLANGXX_EXECUTABLE)
    add_test(NAME fuzz.readers COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh ci)  # deterministic: -seed=1, fixed runs
    set_tests_properties(fuzz.readers PROPERTIES LABELS fuzz TIMEOUT 900
      ENVIRONMENT "RELIQUARY_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz")
  endif()

  find_program(BLENDER_EXECUTABLE blender)
  if(BLENDER_EXECUTABLE)
    file(GLOB RELIQUARY_BLENDER_TESTS CONFIGURE_DEPENDS tests/blender/test_*.py)
    foreach(blender_test ${RELIQUARY_BLENDER_TESTS})
      get_filename_component(blender_test_name ${blender_test} NAME_WE)
      add_test(NAME blender.${blender_test_name}
        COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
                --python ${blender_test})
      set_tests_properties(blender.${blender_test_name} PROPERTIES LABELS blender
        ENVIRONMENT "RELIQUARY_SOURCE_DIR=${CMAKE_SOURCE_DIR};RELIQUARY_BUILD_DIR=${CMAKE_BINARY_DIR}")
    endforeach()
  endif()
endif()
