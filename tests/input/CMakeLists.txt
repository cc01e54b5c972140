# Bad input to the drivers (issue 6, "Reliability"): each test runs a driver on one bad input
# and requires exit code 1, the message (a regular expression), at most 4 lines of output,
# no crash, and the output folder left as it was (check_bad_input.cmake). Every one fails in
# the validation, before any simulation starts (well under a second each). docs/validation.md,
# "Bad input", lists them with their messages.
set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(out_root "${CMAKE_CURRENT_BINARY_DIR}/out")
set(cases "${PROJECT_SOURCE_DIR}/examples/cases")

# bad_input(NAME EXE EXPECT [ARGS a b ...] [NO_OUT]): the driver EXE (a target) with ARGS;
# unless NO_OUT, --out gets a folder seeded with the files a previous run of EXE left.
function(bad_input name exe expect)
  cmake_parse_arguments(arg "NO_OUT" "" "ARGS" ${ARGN})
  set(args ${arg_ARGS})
  set(extra)
  if(NOT arg_NO_OUT)
    set(out "${out_root}/${name}")
    list(APPEND args --out "${out}")
    if(exe STREQUAL "truck_gust")
      set(sentinels "case.toml;summary.md;quasi-steady.csv")
    elseif(exe STREQUAL "crosswind_case")
      set(sentinels "case.toml;history.csv;summary.csv")
    else()
      set(sentinels "case.toml;sweep.csv;coefficients.toml")
    endif()
    set(extra "-DOUT=${out}" "-DSENTINELS=${sentinels}")
  endif()
  add_test(NAME input.${name}
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:${exe}>" "-DARGS=${args}" "-DEXPECT=${expect}" ${extra}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.cmake")
  set_tests_properties(input.${name} PROPERTIES LABELS input TIMEOUT 60
                       ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1")
endfunction()

# --- truck_gust --------------------------------------------------------------------------
# The case file
bad_input(truck_gust_missing_case_file truck_gust
  "cannot read the case file '/nonexistent/case.toml': it does not exist" ARGS /nonexistent/case.toml)
bad_input(truck_gust_case_file_is_a_folder truck_gust
  "cannot read the case file '.*/data': it is a folder" ARGS "${data}")
bad_input(truck_gust_empty_case_file truck_gust
  "empty.toml: the case file is empty; give at least one key" ARGS "${data}/empty.toml")
bad_input(truck_gust_blank_case_file truck_gust
  "blank.toml: the case file is empty" ARGS "${data}/blank.toml")
bad_input(truck_gust_comments_only_case_file truck_gust
  "comments.toml: the case file sets no key \\(only comments\\)" ARGS "${data}/comments.toml")
bad_input(truck_gust_not_toml truck_gust
  "not_toml.toml:1:[0-9]+: not a valid TOML case file" ARGS "${data}/not_toml.toml")
# Keys and sections, with the nearest as a suggestion
bad_input(truck_gust_unknown_key truck_gust
  "--set les.cell_x=40: unknown case key 'les.cell_x' \\(did you mean 'les.cells_x'\\?\\)" ARGS --set les.cell_x=40)
bad_input(truck_gust_key_in_wrong_table truck_gust
  "unknown case key 'run.cfl_limit' \\(did you mean 'les.cfl_limit'\\?\\)" ARGS --set run.cfl_limit=2.0)
bad_input(truck_gust_unknown_key_in_file truck_gust
  "unknown_key.toml: unknown case key 'vehicle.mas' \\(did you mean 'vehicle.mass'\\?\\)" ARGS "${data}/unknown_key.toml")
bad_input(truck_gust_unknown_section truck_gust
  "unknown_section.toml: unknown case section '\\[vehical\\]' \\(did you mean '\\[vehicle\\]'\\?\\)"
  ARGS "${data}/unknown_section.toml")
bad_input(truck_gust_unknown_key_far_off truck_gust
  "unknown case key 'vehicle.colour'\n" ARGS --set vehicle.colour=red)
# Types and ranges
bad_input(truck_gust_wrong_type truck_gust
  "case key 'vehicle.mass' must be like its default \\(the number 9000\\), got the string \"heavy\"" ARGS --set vehicle.mass=heavy)
bad_input(truck_gust_integer_expected truck_gust
  "case key 'les.cells_x' must be an integer, got the number 40.5" ARGS --set les.cells_x=40.5)
bad_input(truck_gust_negative_mass truck_gust
  "vehicle.mass must be positive, got -1 kg" ARGS --set vehicle.mass=-1)
bad_input(truck_gust_zero_body_width truck_gust
  "body.width must be positive, got 0 m" ARGS --set body.width=0)
bad_input(truck_gust_negative_body_length truck_gust
  "body.length must be positive, got -12 m" ARGS --set body.length=-12)
bad_input(truck_gust_infinite_duration truck_gust
  "case key 'run.duration' must be a finite number, got inf" ARGS --set run.duration=inf)
bad_input(truck_gust_negative_vehicle_dt truck_gust
  "run.vehicle_dt must be positive, got -5e-05 s" ARGS --set run.vehicle_dt=-5e-5)
bad_input(truck_gust_grid_below_stencil truck_gust
  "les.cells_y must be >= 8 \\(the third-order stencil and the multigrid need them\\), got 4" ARGS --set les.cells_y=4)
bad_input(truck_gust_negative_cells truck_gust
  "les.cells_z must be >= 8 .*got -16" ARGS --set les.cells_z=-16)
bad_input(truck_gust_dt_above_cfl_limit truck_gust
  "les.dt = 0.02 s is above the stability limit: .* its CFL number is [0-9.]+, above les.cfl_limit = 1; les.dt must be at most 0.018 s"
  ARGS --preset smoke --variants one-way --set les.dt=0.02)
bad_input(truck_gust_output_interval_not_a_multiple_of_dt truck_gust
  "run.output_interval \\(0.02 s\\) must be a whole multiple of les.dt \\(0.003 s\\)"
  ARGS --preset smoke --variants coupled --set les.dt=0.003)
bad_input(truck_gust_gust_behind_truck truck_gust
  "gust.x_start = 0 m puts the gust's upstream ramp .* behind the nose at t = 0" ARGS --set gust.x_start=0)
bad_input(truck_gust_gust_inside_les_domain truck_gust
  "gust.x_start = 20 m: the gust is already inside the LES domain at t = 0"
  ARGS --preset smoke --variants one-way --set gust.x_start=20)
bad_input(truck_gust_gust_narrower_than_les_grid truck_gust
  "gust.width = 2.5 m is narrower than the LES grid carries"
  ARGS --preset smoke --variants coupled --set gust.width=2.5)
bad_input(truck_gust_bad_mesh_motion truck_gust
  "les.mesh_motion must be \"moving_body\" or \"rotating_frame\", got \"ale\"" ARGS --set les.mesh_motion=ale)
bad_input(truck_gust_missing_tire_table truck_gust
  "case key 'tire.table_file': cannot read the file '/nonexistent/tires.csv'"
  ARGS --set tire.model=table --set tire.table_file=/nonexistent/tires.csv)
bad_input(truck_gust_malformed_tire_table truck_gust
  "tire.table_file: .*bad_numbers.csv:3: column 'Fw' holds 'lots', not a finite number"
  ARGS --set tire.model=table --set "tire.table_file=${data}/bad_numbers.csv")
bad_input(truck_gust_malformed_pac2002_file truck_gust
  "tire.pac2002_file: .*not_toml.toml:1:[0-9]+: not valid TOML" ARGS --set "tire.pac2002_file=${data}/not_toml.toml")
bad_input(truck_gust_malformed_replay_file truck_gust
  "aero.replay_file: .*bad_numbers.csv:3: column 'Fw' holds 'lots', not a finite number"
  ARGS --variants replay --set "aero.replay_file=${data}/bad_numbers.csv")
bad_input(truck_gust_replay_without_file truck_gust
  "variant 'replay' needs aero.replay_file" ARGS --variants replay)
# Variants, presets, options
bad_input(truck_gust_unknown_variant truck_gust
  "unknown variant 'coupld' \\(coupled, one-way, quasi-steady, quasi-steady-fixed, strip, replay\\)" ARGS --variants coupld)
bad_input(truck_gust_unknown_preset truck_gust
  "--preset: unknown preset 'smok' \\(default, smoke, paper\\)" ARGS --preset smok)
bad_input(truck_gust_unknown_option truck_gust
  "unknown option '--varaints' \\(did you mean '--variants'\\?\\)" ARGS --varaints strip)
bad_input(truck_gust_option_without_value truck_gust
  "option --set needs a value" NO_OUT ARGS --variants strip --set)
# The output folder
bad_input(truck_gust_out_is_a_file truck_gust
  "output folder '.*/data/blocker': a file of that name exists and is not a folder" NO_OUT
  ARGS --variants strip --out "${data}/blocker")
bad_input(truck_gust_out_under_a_file truck_gust
  "output folder '.*/data/blocker/run': cannot create it, '.*/data/blocker' is a file, not a folder" NO_OUT
  ARGS --variants strip --out "${data}/blocker/run")
bad_input(truck_gust_out_unwritable truck_gust
  "output folder '/proc/crosswind-out': cannot create it" NO_OUT ARGS --variants strip --out /proc/crosswind-out)
# body.stl (read and checked with the case, before any variant runs)
bad_input(truck_gust_stl_missing truck_gust
  "cannot read STL file '/nonexistent/truck.stl': it does not exist or is not readable" ARGS --set body.stl=/nonexistent/truck.stl)
bad_input(truck_gust_stl_empty truck_gust
  "empty.stl': the STL file is empty" ARGS --set "body.stl=${data}/empty.stl")
bad_input(truck_gust_stl_truncated truck_gust
  "truncated.stl' line [0-9]+: malformed ASCII STL: expected 'endloop', found the end of the file"
  ARGS --set "body.stl=${data}/truncated.stl")
bad_input(truck_gust_stl_corrupt_binary truck_gust
  "corrupt_binary.stl': truncated or corrupt binary STL: the header announces 16 triangles"
  ARGS --set "body.stl=${data}/corrupt_binary.stl")
bad_input(truck_gust_stl_non_finite truck_gust
  "body.stl: '.*nan.stl': triangle 1 has a non-finite coordinate" ARGS --set "body.stl=${data}/nan.stl")
bad_input(truck_gust_stl_degenerate truck_gust
  "body.stl: '.*degenerate.stl': triangle 4 is degenerate \\(zero area\\)" ARGS --set "body.stl=${data}/degenerate.stl")
bad_input(truck_gust_stl_not_closed truck_gust
  "body.stl: '.*open.stl': the surface is not closed" ARGS --set "body.stl=${data}/open.stl")

# --- crosswind_case ----------------------------------------------------------------------
set(tg "${cases}/taylor_green_periodic.toml")
set(cyl "${cases}/cylinder_re40.toml")
bad_input(crosswind_case_no_case_file crosswind_case "no case file given" NO_OUT)
bad_input(crosswind_case_missing_case_file crosswind_case
  "cannot read the case file '/nonexistent/case.toml'" ARGS /nonexistent/case.toml)
bad_input(crosswind_case_empty_case_file crosswind_case
  "empty.toml: the case file is empty" ARGS "${data}/empty.toml")
bad_input(crosswind_case_not_toml crosswind_case
  "not_toml.toml:1:[0-9]+: not a valid TOML case file" ARGS "${data}/not_toml.toml")
bad_input(crosswind_case_unknown_key crosswind_case
  "unknown case key 'grid.x.cell' \\(did you mean 'grid.x.cells'\\?\\)" ARGS "${tg}" --set grid.x.cell=16)
bad_input(crosswind_case_unknown_section crosswind_case
  "unknown case section '\\[shceme\\]' \\(did you mean '\\[scheme\\]'\\?\\)" ARGS "${tg}" --set shceme.sgs=wale)
bad_input(crosswind_case_wrong_type crosswind_case
  "case key 'flow.nu' must be like its default \\(the number 0.01\\), got true" ARGS "${tg}" --set flow.nu=true)
bad_input(crosswind_case_negative_viscosity crosswind_case
  "case key 'flow.nu' must be finite and >= 0, got -0.01" ARGS "${tg}" --set flow.nu=-0.01)
bad_input(crosswind_case_negative_cells crosswind_case
  "case key 'grid.x.cells': the central2 scheme needs at least 2 cells along each axis .*got -4" ARGS "${tg}" --set grid.x.cells=-4)
bad_input(crosswind_case_grid_below_stencil crosswind_case
  "case key 'grid.z.cells': the kawamura_kuwahara3 scheme needs at least 4 cells along each axis \\(2 ghost layers at each end\\), got 2"
  ARGS "${tg}" --set scheme.convection=kawamura_kuwahara3)
bad_input(crosswind_case_fixed_dt_above_limit crosswind_case
  "case key 'time.dt' = 2 s is above the stability limit of the flow at the start: .*time.dt must be at most 0.0[0-9]+ s"
  ARGS "${tg}" --set time.dt=2.0)
bad_input(crosswind_case_unknown_sgs crosswind_case
  "case key 'scheme.sgs': unknown value \"smagorinksy\" \\(expected \"none\", \"smagorinsky\"" ARGS "${tg}" --set scheme.sgs=smagorinksy)
bad_input(crosswind_case_unknown_option crosswind_case
  "unknown option '--qiuet' \\(did you mean '--quiet'\\?\\)" ARGS "${tg}" --qiuet)
bad_input(crosswind_case_out_unwritable crosswind_case
  "output folder '/proc/crosswind-out': cannot create it" NO_OUT ARGS "${tg}" --out /proc/crosswind-out)
bad_input(crosswind_case_body_unknown_key crosswind_case
  "body\\[0\\] 'ball': unknown key 'positon' \\(did you mean 'position'\\?\\)"
  ARGS "${cyl}" "--set" "body=[{name = \"ball\", kind = \"sphere\", radius = 0.5, positon = [0.0, 0.0, 0.0]}]")
bad_input(crosswind_case_body_negative_radius crosswind_case
  "body\\[0\\] 'ball': radius must be > 0, got -0.5"
  ARGS "${cyl}" "--set" "body=[{name = \"ball\", kind = \"sphere\", radius = -0.5}]")
bad_input(crosswind_case_body_outside_domain crosswind_case
  "body\\[0\\] 'ball': ibm: the body reaches no cell of the grid"
  ARGS "${cyl}" "--set" "body=[{name = \"ball\", kind = \"sphere\", radius = 0.5, position = [100.0, 0.0, 0.0]}]")
bad_input(crosswind_case_stl_body_not_closed crosswind_case
  "body\\[0\\] 'hull': '.*open.stl': the surface is not closed"
  ARGS "${cyl}" "--set" "body=[{name = \"hull\", kind = \"stl\", path = \"${data}/open.stl\"}]")
bad_input(crosswind_case_stl_body_non_finite crosswind_case
  "body\\[0\\] 'hull': '.*nan.stl': triangle 1 has a non-finite coordinate"
  ARGS "${cyl}" "--set" "body=[{name = \"hull\", kind = \"stl\", path = \"${data}/nan.stl\"}]")
bad_input(crosswind_case_stl_body_truncated crosswind_case
  "body\\[0\\] 'hull': '.*truncated.stl' line [0-9]+: malformed ASCII STL"
  ARGS "${cyl}" "--set" "body=[{name = \"hull\", kind = \"stl\", path = \"${data}/truncated.stl\"}]")

# --- yaw_sweep ---------------------------------------------------------------------------
bad_input(yaw_sweep_unknown_preset yaw_sweep
  "unknown preset 'smok' \\(did you mean 'smoke'\\?\\) \\(expected one of: default, smoke\\)" ARGS --preset smok)
bad_input(yaw_sweep_unknown_sweep_key yaw_sweep
  "unknown case key 'sweep.beta' \\(did you mean 'sweep.beta_deg'\\?\\)" ARGS --set "sweep.beta=[0.0, 10.0]")
bad_input(yaw_sweep_angle_out_of_range yaw_sweep
  "sweep.beta_deg must be increasing and in \\[0, 90\\) degrees, entry 2 is 95" ARGS --preset smoke --set "sweep.beta_deg=[0.0, 95.0]")
bad_input(yaw_sweep_even_fit_degree yaw_sweep
  "sweep.fit_degree must be odd, in \\[1, 15\\], got 4" ARGS --preset smoke --set sweep.fit_degree=4)
bad_input(yaw_sweep_unknown_option yaw_sweep
  "unknown option '--preseet' \\(did you mean '--preset'\\?\\)" ARGS --preseet smoke)
bad_input(yaw_sweep_stl_not_closed yaw_sweep
  "body.stl: '.*open.stl': the surface is not closed" ARGS --preset smoke --set "body.stl=${data}/open.stl")
bad_input(yaw_sweep_dt_above_cfl_limit yaw_sweep
  "les.dt = 0.05 s is above the stability limit: the stream of V_R = 35.5 m/s .* les.dt must be at most 0.02 s"
  ARGS --preset smoke --set les.dt=0.05)
bad_input(yaw_sweep_domain_too_narrow_for_the_angles yaw_sweep
  "les.half_width \\(5 m\\) must exceed the turned body's half-width plus les.margin" ARGS --preset smoke --set les.half_width=5)
bad_input(yaw_sweep_out_unwritable yaw_sweep
  "output folder '/proc/crosswind-out': cannot create it" NO_OUT ARGS --preset smoke --out /proc/crosswind-out)
bad_input(yaw_sweep_out_is_a_file yaw_sweep
  "output folder '.*/data/blocker': a file of that name exists and is not a folder" NO_OUT
  ARGS --preset smoke --out "${data}/blocker")
