# Packaging tests (label `packaging`): a downstream project finds crosswind from this build
# tree, from an install prefix and by add_subdirectory, builds against crosswind::crosswind
# and runs. Each test configures the consumer afresh, with this build's compiler, build
# type, generator and dependencies (the same Kokkos, Eigen, fmt and toml++ packages).

set(consumer_source "${CMAKE_CURRENT_SOURCE_DIR}/consumer")
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/install-prefix")

set(consumer_options "-DCROSSWIND_EXPECTED_VERSION=${PROJECT_VERSION}")
foreach(dep IN ITEMS Kokkos Eigen3 fmt tomlplusplus)
  if(${dep}_DIR)
    list(APPEND consumer_options "-D${dep}_DIR=${${dep}_DIR}")
  endif()
endforeach()
if(CMAKE_CXX_FLAGS)
  list(APPEND consumer_options "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}")
endif()

# crosswind_add_packaging_test(<name> <how the consumer gets crosswind: -D options> [driver options])
function(crosswind_add_packaging_test name how)
  set(options ${consumer_options} ${how})
  list(JOIN options "|" options)
  add_test(NAME packaging.${name}
           COMMAND "${CMAKE_COMMAND}"
                   "-DCONSUMER_SOURCE_DIR=${consumer_source}"
                   "-DCONSUMER_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-${name}"
                   "-DGENERATOR=${CMAKE_GENERATOR}" "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
                   "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}" "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
                   "-DCONFIG=$<CONFIG>" "-DCTEST_COMMAND=${CMAKE_CTEST_COMMAND}"
                   "-DCONSUMER_OPTIONS=${options}" ${ARGN}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
  set_tests_properties(packaging.${name} PROPERTIES LABELS packaging TIMEOUT 600)
endfunction()

# find_package(crosswind) from the build tree's export.
crosswind_add_packaging_test(build_tree "-Dcrosswind_DIR=${PROJECT_BINARY_DIR}"
  "-DEXPECT_CROSSWIND_DIR=${PROJECT_BINARY_DIR}")

# Install into a fresh prefix, check what was installed, then find_package(crosswind) there.
add_test(NAME packaging.install
         COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DPREFIX=${prefix}" "-DCONFIG=$<CONFIG>"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/install.cmake")
set_tests_properties(packaging.install PROPERTIES LABELS packaging FIXTURES_SETUP crosswind_installed)

add_test(NAME packaging.install_contents
         COMMAND "${CMAKE_COMMAND}" "-DPREFIX=${prefix}" "-DCMAKE_DIR=${crosswind_cmake_dir}"
                 "-DINCLUDE_DIR=${CMAKE_INSTALL_INCLUDEDIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DBINARY_DIR=${PROJECT_BINARY_DIR}" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake")
set_tests_properties(packaging.install_contents PROPERTIES LABELS packaging FIXTURES_REQUIRED crosswind_installed)

crosswind_add_packaging_test(install_tree "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DEXPECT_CROSSWIND_DIR=${prefix}/${crosswind_cmake_dir}"
  "-DFORBIDDEN_PATHS=${PROJECT_SOURCE_DIR}/include|${PROJECT_BINARY_DIR}/include")
set_tests_properties(packaging.install_tree PROPERTIES FIXTURES_REQUIRED crosswind_installed)

# add_subdirectory(<checkout> crosswind-build): crosswind is not the top-level project, so
# nothing of it but the interface library may be configured or built.
crosswind_add_packaging_test(add_subdirectory "-DCROSSWIND_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  -DEXPECT_SUBPROJECT=ON)
