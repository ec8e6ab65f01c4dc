# ctest `install_example`: installs this build into a fresh prefix, checks the installed headers,
# then configures, builds and runs examples/drive_membrane against the installed package
# (find_package(Velum)), as a user of the library would. Run by tests/regression/CMakeLists.txt:
#   cmake -DVELUM_BUILD_DIR=... -DVELUM_SOURCE_DIR=... -DWORK_DIR=... -DCXX=... -DBUILD_TYPE=...
#         -P install_example.cmake
foreach(v VELUM_BUILD_DIR VELUM_SOURCE_DIR WORK_DIR CXX BUILD_TYPE)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_example.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run_step("cmake --install" ${CMAKE_COMMAND} --install ${VELUM_BUILD_DIR} --prefix ${prefix})

# The package files, the library, the executable and the generated version header are there.
foreach(f lib/cmake/Velum/VelumConfig.cmake lib/cmake/Velum/VelumConfigVersion.cmake
          lib/cmake/Velum/VelumTargets.cmake lib/cmake/Velum/FindFFTW3.cmake lib/libvelum.a
          bin/velum include/velum/core/version.hpp include/velum/sim/simulation.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# No private header is installed, and every `#include "velum/..."` of an installed header names
# an installed header (else a user's build would fail on a header we kept back).
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*.hpp)
list(LENGTH headers n_headers)
set(all_includes "")
foreach(h ${headers})
  if(h MATCHES "_detail\\.hpp$|vtu_xml\\.hpp$")
    message(FATAL_ERROR "private header installed: ${h}")
  endif()
  string(APPEND all_includes "#include <${h}>\n")
  file(STRINGS ${prefix}/include/${h} lines REGEX "^#include [<\"]velum/")
  foreach(line ${lines})
    string(REGEX REPLACE "^#include [<\"](velum/[^>\"]+)[>\"].*" "\\1" inc "${line}")
    if(NOT EXISTS ${prefix}/include/${inc})
      message(FATAL_ERROR "installed header ${h} includes ${inc}, which is not installed")
    endif()
  endforeach()
endforeach()
message(STATUS "${n_headers} headers installed, none private, all includes resolved")

# The installed executable runs.
run_step("velum version" ${prefix}/bin/velum version)
message(STATUS "installed: ${step_output}")

# The validation cases are installed, and `velum validate` runs from the prefix alone: outside
# the source tree, with no VELUM_VALIDATION_DIR, it finds PREFIX/share/velum/validation.
foreach(f share/velum/validation/inflated-ring/reference.csv
          share/velum/validation/inflated-ring/quick-reference.csv
          share/velum/scripts/plot_validation.py)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=VELUM_VALIDATION_DIR
                        ${prefix}/bin/velum validate --quick inflated-ring --report-dir report
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "1 checked: 1 pass, 0 fail"
   OR NOT EXISTS ${WORK_DIR}/report/validation-quick.md)
  message(FATAL_ERROR "installed velum validate failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "installed velum validate: ${out}")

# A user's project: the example, plus one translation unit including every installed header
# (so every public header compiles with only the installed tree and the package's dependencies).
set(proj ${WORK_DIR}/project)
file(MAKE_DIRECTORY ${proj})
file(COPY ${VELUM_SOURCE_DIR}/examples/drive_membrane/main.cpp DESTINATION ${proj})
file(WRITE ${proj}/all_headers.cpp "${all_includes}int velum_all_headers_compile() { return 0; }\n")
file(READ ${VELUM_SOURCE_DIR}/examples/drive_membrane/CMakeLists.txt example_cmake)
file(WRITE ${proj}/CMakeLists.txt "${example_cmake}
add_library(all_headers OBJECT all_headers.cpp)
target_link_libraries(all_headers PRIVATE Velum::velum)
")
run_step("configuring the example" ${CMAKE_COMMAND} -S ${proj} -B ${WORK_DIR}/build
         -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
string(REGEX MATCH "Velum [^\n]*" found "${step_output}")
message(STATUS "${found}")
if(NOT found MATCHES "from ${prefix}/")
  message(FATAL_ERROR "find_package(Velum) did not take the package just installed:\n${step_output}")
endif()
run_step("building the example" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
execute_process(COMMAND ${WORK_DIR}/build/drive_membrane WORKING_DIRECTORY ${WORK_DIR}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "drive_membrane exited with ${rc}")
endif()
