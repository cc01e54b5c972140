# body_preview: the simplified truck's distance field as side, top and front views (CSV)
# for scripts/plot_truck_geometry.py.
add_executable(body_preview main.cpp)
target_link_libraries(body_preview PRIVATE crosswind::crosswind)
if(TARGET crosswind_build_flags)
  target_link_libraries(body_preview PRIVATE crosswind_build_flags)
endif()
add_test(NAME smoke.body_preview COMMAND body_preview --cell 0.1 --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-out")
set_tests_properties(smoke.body_preview PROPERTIES LABELS smoke TIMEOUT 60)
