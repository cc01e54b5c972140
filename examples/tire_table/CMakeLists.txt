# tire_table: tabulates the PAC2002 MagicFormula into the CSV the Table tire model reads.
add_executable(tire_table main.cpp)
target_link_libraries(tire_table PRIVATE crosswind::crosswind)
if(TARGET crosswind_build_flags)
  target_link_libraries(tire_table PRIVATE crosswind_build_flags)
endif()
