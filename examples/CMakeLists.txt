add_subdirectory(truck_gust)
add_subdirectory(tire_table)
