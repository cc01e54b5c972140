# Immersed-boundary validation (label ibm).
crosswind_add_test(test_ibm_cylinder SOURCES test_ibm_cylinder.cpp LABELS ibm)
crosswind_add_test(test_ibm_frames SOURCES test_ibm_frames.cpp LABELS ibm)
crosswind_add_test(test_ibm_accelerating SOURCES test_ibm_accelerating.cpp LABELS ibm)
# 3-D, about 10 minutes on two cores: label long (run with ctest -L long).
crosswind_add_test(test_ibm_sphere SOURCES test_ibm_sphere.cpp LABELS long)
# The surface-loads resolution study (docs/validation.md): not tests, built on request.
#   cmake --build build -j1 --target ibm_cylinder_dump ibm_surface_study ibm_sphere_dump ibm_sphere_study
#   DH=20 OUTF=cyl20.dump build/bin/ibm_cylinder_dump && build/bin/ibm_surface_study cyl20.dump
#   build/bin/ibm_sphere_dump && build/bin/ibm_sphere_study sphere.dump   (about 8 minutes)
add_executable(ibm_cylinder_dump EXCLUDE_FROM_ALL study/cylinder_dump.cpp)
target_link_libraries(ibm_cylinder_dump PRIVATE crosswind_test_main)
target_include_directories(ibm_cylinder_dump PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(ibm_surface_study EXCLUDE_FROM_ALL study/surface_study.cpp)
add_executable(ibm_sphere_dump EXCLUDE_FROM_ALL study/sphere_dump.cpp)
target_link_libraries(ibm_sphere_dump PRIVATE crosswind_test_main)
target_include_directories(ibm_sphere_dump PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(ibm_sphere_study EXCLUDE_FROM_ALL study/sphere_study.cpp)
