# The command-line tool, run as a user runs it (cmake/check_tool_run.cmake).
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(contract ${PROJECT_SOURCE_DIR}/tests/data/contract)

# tool_test(<name> <exit status> ARGS <arguments...> [INPUT <stdin file>] [EXPECTED <file>]
#           [MATCH <regex>])
function(tool_test name exit_status)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "INPUT;EXPECTED;MATCH" "ARGS")
  list(JOIN arg_ARGS "|" args)
  set(definitions "-DTOOL=$<TARGET_FILE:celldda_tool>" "-DARGS=${args}" "-DALLOWED_RC=${exit_status}")
  foreach(option INPUT EXPECTED MATCH)
    if(DEFINED arg_${option})
      list(APPEND definitions "-D${option}=${arg_${option}}")
    endif()
  endforeach()
  add_test(NAME tool.${name}
    COMMAND ${CMAKE_COMMAND} ${definitions} -P ${PROJECT_SOURCE_DIR}/cmake/check_tool_run.cmake)
endfunction()

# tool_refusals(<prefix> <fixture or ""> <refusal...>): each refusal "name|message|arguments
# separated by ^" must exit 2 with its message on stderr and nothing on stdout.
function(tool_refusals prefix fixture)
  foreach(refusal IN LISTS ARGN)
    string(REPLACE "|" ";" fields "${refusal}")
    list(GET fields 0 name)
    list(GET fields 1 message)
    list(GET fields 2 command)
    string(REPLACE "^" ";" command "${command}")
    tool_test(${prefix}.${name} 2 ARGS ${command} MATCH "${message}" EXPECTED ${here}/grid/empty.txt)
    if(fixture)
      set_tests_properties(tool.${prefix}.${name} PROPERTIES FIXTURES_REQUIRED ${fixture})
    endif()
  endforeach()
endfunction()

foreach(convention cell node)
  foreach(precision double float)
    tool_test(contract.${convention}.${precision} 0
      ARGS trace --convention ${convention} --precision ${precision} ${contract}/rays.txt
      EXPECTED ${contract}/expected-${convention}-${precision}.txt)
  endforeach()
endforeach()
tool_test(mixed_input_from_stdin 1 ARGS trace --convention=node
  INPUT ${here}/mixed_input.txt EXPECTED ${here}/mixed_expected.txt)
# Every mode and precision, cut by the cap and whole (the tool counts, then prints, each
# through trace()): on this ray all three modes list the same 1000 entries.
foreach(mode exact seed fast)
  foreach(precision double float)
    tool_test(truncated_at_cap.${mode}.${precision} 1
      ARGS trace --mode ${mode} --precision ${precision} --max-cells 3 ${here}/long_ray.txt
      EXPECTED ${here}/long_expected.txt)
    tool_test(whole_list.${mode}.${precision} 0
      ARGS trace --mode ${mode} --precision ${precision} ${here}/long_ray.txt
      MATCH "^ray 0 1000\n0 0 0 0x0p\\+0 0x1p-1\n.*\n999 0 0 0x1.f34p\\+9 0x1.f38p\\+9\n$")
  endforeach()
endforeach()
# Ray 0 starts at (0.5, 0.5, 0.5), the lower corner of cell (1, 1, 1), and reaches x = 1.5 at
# t = 1 = t1: cell 1 entered at t0 = -0, printed +0, then cell 2's zero-length entry at t1.
# Ray 1 is unreadable; exit status 1 for it.
tool_test(number_syntax 1 ARGS trace ${here}/number_syntax_input.txt
  MATCH "^ray 0 2\n1 1 1 0x0p\\+0 0x1p\\+0\n2 1 1 0x1p\\+0 0x1p\\+0\nerror 1 unreadable line\n$")
# The float origin is 1 + 2^-23 (float_decimal_input.txt says why): it leaves cell 1 at x = 1.5,
# at t = 1/2 - 2^-23 = 0x1.fffff8p-2, a float. Read through double, the origin would be 1 and
# that exit 1/2.
tool_test(float_reads_decimals_once 0 ARGS trace --precision float ${here}/float_decimal_input.txt
  MATCH "^ray 0 2\n1 1 1 0x0p\\+0 0x1.fffff8p-2\n2 1 1 0x1.fffff8p-2 0x1p\\+0\n$")
tool_test(level_and_mode_options 0 ARGS trace --level 3 --mode fast --precision float ${here}/long_ray.txt
  MATCH "^ray 0 125\n0 0 0 0x0p\\+0 0x1.ep\\+2\n")
tool_test(seed_mode 0 ARGS trace --mode seed ${contract}/rays.txt MATCH "ray 11 ")
tool_test(help 0 ARGS --help MATCH "trace")
tool_test(trace_help 0 ARGS trace --help MATCH "--convention.*--precision.*--mode.*--level.*--max-cells")
foreach(bad "--convention;edge" "--precision;half" "--mode;magic" "--level;32" "--level;-1"
            "--max-cells;0" "--max-cells;ten" "--frobnicate" "--level" "no-such-file.txt")
  string(REPLACE ";" "_" name "${bad}")
  tool_test(bad_arguments.${name} 2 ARGS trace ${bad} MATCH "celldda trace: ")
endforeach()
tool_test(unknown_command 2 ARGS untrace MATCH "unknown command")

# `celldda scene` and `celldda trace --grid` (built with OpenVDB and NanoVDB): the scenes read
# back and checked against what their help promises, byte-identical for one seed, and every
# query on every scene grid checked by grid_trace_check.cpp against the oracle's brute force.
if(TARGET celldda_scenes AND TARGET celldda_oracle_trees)
  add_executable(celldda_grid_trace_check grid_trace_check.cpp)
  target_link_libraries(celldda_grid_trace_check PRIVATE
    celldda_oracle_trees celldda::nanovdb celldda_project_options)
  set(grid_dir ${here}/grid)
  set(scenes ${CMAKE_CURRENT_BINARY_DIR}/scenes)
  set(tool_and_check -DTOOL=$<TARGET_FILE:celldda_tool> -DCHECK=$<TARGET_FILE:celldda_grid_trace_check>)
  add_test(NAME tool.grid.fixtures COMMAND ${CMAKE_COMMAND} ${tool_and_check} -DDIR=${scenes} -DHERE=${grid_dir}
    -P ${grid_dir}/make_fixtures.cmake)
  set_tests_properties(tool.grid.fixtures PROPERTIES FIXTURES_SETUP grid_scenes)

  include(${grid_dir}/scenes.cmake)
  foreach(scene IN LISTS grid_scenes)
    string(REPLACE "|" ";" fields "${scene}")
    list(GET fields 0 name)
    list(GET fields 1 kind)
    list(GET fields 2 size)
    list(GET fields 4 grids)
    list(GET fields 5 spaces)
    string(REPLACE "," ";" grids "${grids}")
    string(REPLACE "," ";" spaces "${spaces}")
    add_test(NAME tool.scene.${name}.reads_back COMMAND celldda_grid_trace_check check-scene ${kind} ${scenes}/${name}.vdb ${size})
    set_tests_properties(tool.scene.${name}.reads_back PROPERTIES FIXTURES_REQUIRED grid_scenes)
    foreach(grid IN LISTS grids)
      foreach(space IN LISTS spaces)
        set(queries active active-whole first spans nodes)
        if(grid MATCHES "^(density|surface)$")  # scalar grids
          list(APPEND queries zero-crossing)
        endif()
        foreach(query IN LISTS queries)
          set(test tool.grid.${name}.${grid}.${space}.${query})
          add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} ${tool_and_check} -DDIR=${scenes} -DSCENE=${name}
            -DGRID=${grid} -DQUERY=${query} -DSPACE=${space} -P ${grid_dir}/check_queries.cmake)
          set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED grid_scenes)
        endforeach()
      endforeach()
    endforeach()
  endforeach()
  # A rotated grid (written by the checker): world rays through OpenVDB's own map to index space.
  # (Its NanoVDB copy maps rays by NanoVDB's formula, which the checker does not reproduce.)
  foreach(query active active-whole first spans nodes zero-crossing)
    set(test tool.grid.rotated.rotated.world.${query})
    add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} ${tool_and_check} -DDIR=${scenes} -DSCENE=rotated
      -DGRID=rotated -DQUERY=${query} -DSPACE=world -DFORMATS=vdb -P ${grid_dir}/check_queries.cmake)
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED grid_scenes)
  endforeach()
  foreach(kind sphere-points point-clusters fog near-empty level-set-sphere)
    add_test(NAME tool.scene.deterministic.${kind} COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:celldda_tool>
      -DDIR=${CMAKE_CURRENT_BINARY_DIR}/deterministic -DKIND=${kind} -DSIZE=5 -P ${grid_dir}/deterministic.cmake)
  endforeach()

  # Every refusal: exit status 2, its message on stderr, nothing on stdout (name|message|arguments
  # separated by ^).
  set(fog ${scenes}/fog.vdb)
  set(rays ${here}/long_ray.txt)
  set(refusals
    "missing_file|cannot open .*no-such\\.vdb|trace^--grid^no-such.vdb^${rays}"
    "unreadable_file|cannot read .*long_ray\\.txt as an OpenVDB or NanoVDB file|trace^--grid^${rays}^${rays}"
    "wrong_grid_name.vdb|holds no grid named 'nope'. its grids: 'density'|trace^--grid^${fog}^--grid-name^nope^${rays}"
    "wrong_grid_name.nvdb|holds no grid named 'nope'. its grids: 'cluster_index', 'cluster_points'|trace^--grid^${scenes}/clusters.nvdb^--grid-name^nope^${rays}"
    "several_grids|holds 2 grids .*choose one with --grid-name|trace^--grid^${scenes}/clusters.nvdb^${rays}"
    "empty_grid_name|holds no grid named ''. its grids: 'density'|trace^--grid^${fog}^--grid-name=^${rays}"
    "unsupported_type.vdb|cannot read .*vec4\\.vdb.*Tree_vec4s_5_4_3 is not registered|trace^--grid^${scenes}/vec4.vdb^${rays}"
    "unsupported_type.nvdb|unsupported NanoVDB grid type Vec4f|trace^--grid^${scenes}/vec4.nvdb^${rays}"
    "nonlinear_map|map \\(NonlinearFrustumMap\\) cannot be traced with --world: map is not linear|trace^--grid^${scenes}/frustum.vdb^--world^${rays}"
    "zero_crossing_points.vdb|--zero-crossing needs a grid of scalar values|trace^--grid^${scenes}/sphere.vdb^--zero-crossing^${rays}"
    "two_queries|give one of|trace^--grid^${fog}^--spans^--nodes^${rays}"
    "tiles_without_active|--tiles goes with --active only|trace^--grid^${fog}^--spans^--tiles^whole^${rays}"
    "mode_with_grid|--mode does not go with --grid|trace^--grid^${fog}^--mode^seed^${rays}"
    "missing_rays_file|cannot open no-such-rays\\.txt|trace^--grid^${fog}^no-such-rays.txt"
    "scene_anisotropic_points|sphere-points needs a uniform voxel size|scene^--kind^sphere-points^--voxel-size^1,1,2^-o^${scenes}/x.vdb"
    "scene_anisotropic_level_set|level-set-sphere needs a uniform voxel size|scene^--kind^level-set-sphere^--voxel-size^1,2,1^-o^${scenes}/x.vdb"
    "scene_size|--size for fog takes 1 to 128, not 129|scene^--kind^fog^--size^129^-o^${scenes}/x.vdb"
    "scene_kind|--kind takes sphere-points.*not cube|scene^--kind^cube^-o^${scenes}/x.vdb"
    "scene_no_output|--output is required|scene^--kind^fog"
    "scene_bad_voxel|--voxel-size takes|scene^--kind^fog^--voxel-size^1,2^-o^${scenes}/x.vdb"
    "scene_negative_voxel|the voxel size must be positive|scene^--kind^fog^--voxel-size^-1^-o^${scenes}/x.vdb"
    "scene_unwritable|cannot write /no-such-dir/x\\.vdb|scene^--kind^fog^--size^2^-o^/no-such-dir/x.vdb"
    "scene_unwritable.nvdb|cannot write /no-such-dir/x\\.nvdb|scene^--kind^fog^--size^2^--nanovdb^-o^/no-such-dir/x.nvdb")
  tool_refusals(grid_refuses grid_scenes ${refusals})
  tool_test(grid_wrong_infinities 1 ARGS trace --grid ${fog} --first ${grid_dir}/wrong_infinities_rays.txt
    MATCH "^error 0 non-finite input\nerror 1 non-finite input\n$")
  set_tests_properties(tool.grid_wrong_infinities PROPERTIES FIXTURES_REQUIRED grid_scenes)
  tool_test(scene_help 0 ARGS scene --help
    MATCH "sphere-points.*point-clusters.*fog.*near-empty.*level-set-sphere.*--nanovdb.*--seed.*--voxel-size.*--translate")
  tool_test(grid_trace_help 0 ARGS trace --help
    MATCH "--grid FILE.*--active.*--first.*--spans.*--nodes.*--zero-crossing.*--world")
endif()

# `celldda hit --points` (built with OpenVDB): each query on a hand-checked point set (times
# dyadic or derived in the comments of hit/expected-all.txt), and every refusal.
if(TARGET celldda_scenes)
  set(hit ${here}/hit)
  set(hit_points --points ${hit}/points.txt --radius 0.5)
  tool_test(hit.first 1 ARGS hit ${hit_points} ${hit}/rays.txt EXPECTED ${hit}/expected-first.txt)
  tool_test(hit.all 1 ARGS hit ${hit_points} --all ${hit}/rays.txt EXPECTED ${hit}/expected-all.txt)
  tool_test(hit.all_from_stdin 1 ARGS hit ${hit_points} --all INPUT ${hit}/rays.txt
    EXPECTED ${hit}/expected-all.txt)
  # --any answers one of ray 0's five hits (which one is the walk's choice); the other rays
  # have one hit or none.
  tool_test(hit.any 1 ARGS hit ${hit_points} --any ${hit}/rays.txt
    MATCH "^hit 0 [0-4] 0x[0-9a-f.p+]+\nhit 1 5 0x0p\\+0\nhit 2 0 0x0p\\+0\nmiss 3\nerror 4 non-finite input\nmiss 5\n$")
  tool_test(hit.voxel_size 1 ARGS hit ${hit_points} --voxel-size 0.1 ${hit}/rays.txt
    EXPECTED ${hit}/expected-first.txt)
  set(hit_refusals
    "no_points|give one of --points FILE, --grid FILE|hit"
    "missing_points|cannot open no-such-points\\.txt|hit^--points^no-such-points.txt^--radius^1"
    "no_radius|points\\.txt line 4: no radius, and no --radius given|hit^--points^${hit}/points.txt"
    "bad_point_line|rays\\.txt line 3: expected 'x y z \\[radius\\]'|hit^--points^${hit}/rays.txt^--radius^1"
    "negative_radius|--radius takes a finite number >= 0, not -1|hit^--points^${hit}/points.txt^--radius^-1"
    "bad_voxel_size|--voxel-size takes a finite number > 0, not 0|hit^--points^${hit}/points.txt^--radius^1^--voxel-size^0"
    "huge_radius|a radius spans more than 4096 voxels|hit^--points^${hit}/points.txt^--radius^5000"
    "two_queries|give one of --all, --any|hit^${hit}/rays.txt^--points^${hit}/points.txt^--radius^1^--all^--any"
    "points_and_grid|give one of --points FILE, --grid FILE|hit^--grid^x.vdb^--points^${hit}/points.txt^--radius^1"
    "grid_name_without_grid|--grid-name and --radius-attribute are for --grid|hit^--points^${hit}/points.txt^--radius^1^--grid-name^x"
    "missing_rays|cannot open no-such-rays\\.txt|hit^--points^${hit}/points.txt^--radius^1^no-such-rays.txt")
  tool_refusals(hit_refuses "" ${hit_refusals})
  tool_test(hit_help 0 ARGS hit --help
    MATCH "--points FILE.*--radius.*--voxel-size.*--all.*--any.*--grid FILE.*--grid-name.*--radius-attribute")
endif()

# `celldda hit --grid`: the PointDataGrids of the grid tests' sphere scene (voxel 0.5,
# translated) and clusters scene, their seeded rays, every answer checked by
# hit_grid_check.cpp against a CORE brute force over every ball read through OpenVDB; and every
# refusal of a grid.
if(TARGET celldda_scenes AND TARGET celldda_oracle_trees AND TARGET celldda_oracle_points)
  add_executable(celldda_hit_grid_check hit_grid_check.cpp)
  target_link_libraries(celldda_hit_grid_check PRIVATE celldda::openvdb celldda_oracle_points celldda_project_options)
  target_include_directories(celldda_hit_grid_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  set(hit_grid_cases
    "sphere|points|world|0.3"
    "sphere|points|world|0.15"
    "clusters|cluster_points|index|0.7")
  foreach(case IN LISTS hit_grid_cases)
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 name)
    list(GET fields 1 grid)
    list(GET fields 2 space)
    list(GET fields 3 radius)
    foreach(query first all)
      set(test tool.hit.grid.${name}.r${radius}.${query})
      add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:celldda_tool>
        -DCHECK=$<TARGET_FILE:celldda_hit_grid_check> -DGRIDFILE=${scenes}/${name}.vdb -DGRID=${grid}
        -DRAYS=${scenes}/${name}-${grid}-${space}-rays.txt -DRADIUS=${radius} -DQUERY=${query}
        -DOUT=${scenes}/hit-${name}-${radius}-${query}.txt -P ${hit}/check_grid_hits.cmake)
      set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED grid_scenes)
    endforeach()
  endforeach()
  set(sphere_grid ${scenes}/sphere.vdb)
  set(hit_grid_refusals
    "not_point_data|the grid 'density' is Tree_float_5_4_3, not a PointDataGrid|hit^--grid^${scenes}/fog.vdb^--radius^1"
    "no_radius|--grid takes one of --radius R, --radius-attribute NAME|hit^--grid^${sphere_grid}"
    "two_radii|--grid takes one of --radius R, --radius-attribute NAME|hit^--grid^${sphere_grid}^--radius^1^--radius-attribute^pscale"
    "no_radius_attribute|the radius attribute is absent or not of float|hit^--grid^${sphere_grid}^--radius-attribute^pscale"
    "voxel_size|--voxel-size is for --points|hit^--grid^${sphere_grid}^--radius^1^--voxel-size^2"
    "missing_file|cannot open no-such\\.vdb|hit^--grid^no-such.vdb^--radius^1"
    "wrong_name|holds no grid named 'nope'|hit^--grid^${sphere_grid}^--grid-name^nope^--radius^1"
    "empty_name|holds no grid named ''|hit^--grid^${sphere_grid}^--grid-name=^--radius^1"
    "huge_radius|a radius spans more than 4096 voxels|hit^--grid^${sphere_grid}^--radius^5000")
  tool_refusals(hit_grid_refuses grid_scenes ${hit_grid_refusals})
endif()

# `celldda render --slice` (built with libpng): each picture read back whole with libpng, every
# count the command prints checked against `celldda trace` on the same ray, and each refusal
# leaving no file (render_slice_check.cmake).
find_package(PNG)
if(PNG_FOUND)
  add_executable(celldda_png_read_check png_read_check.cpp)
  target_link_libraries(celldda_png_read_check PRIVATE PNG::PNG celldda_project_options)
  set(slice_dir ${CMAKE_CURRENT_BINARY_DIR}/render_slice)
  set(slice_check -DTOOL=$<TARGET_FILE:celldda_tool> -P ${here}/render_slice_check.cmake)
  # name|ray (empty: the built-in one)|more arguments separated by ^
  set(slice_draws
    "built_in||"
    "built_in.double||--precision^double"
    # o + 1/2 rounds to a whole voxel in float (ties to even: x down, y up), and the recipe
    # visits a row of cells beside the ray; the ray ends on a node corner, so the node DDA's
    # list ends with a zero-length entry (contract section 3).
    "large_coordinates.float|8388608 8388609 0 2 1 0 0 3|"
    "large_coordinates.double|8388608 8388609 0 2 1 0 0 3|--precision^double"
    "general.double|0.1 0.7 0.3 0.37 -0.91 0 -2 5.5|--precision^double^--cells^12^--pixels-per-cell^16"
    # On the cell boundary x = 3.5 (the + side's cell), dz = -0.
    "on_a_cell_boundary|3.5 -2.5 7 0 1 -0 0 4|--cells=5^--pixels-per-cell=9"
    # t0 = t1 on a cell corner: one zero-length entry each.
    "one_instant|1.5 1.5 0 1 -1 0 0 0|--cells^2^--pixels-per-cell^256")
  foreach(draw IN LISTS slice_draws)
    string(REPLACE "|" ";" fields "${draw}")
    list(GET fields 0 name)
    list(GET fields 1 ray)
    list(GET fields 2 more)
    string(REPLACE "^" "|" more "${more}")
    set(definitions -DMODE=draw -DREADER=$<TARGET_FILE:celldda_png_read_check> -DDIR=${slice_dir}/${name} "-DARGS=${more}")
    if(NOT ray STREQUAL "")
      list(APPEND definitions "-DRAY=${ray}")
    endif()
    add_test(NAME tool.render_slice.draws.${name} COMMAND ${CMAKE_COMMAND} ${definitions} ${slice_check})
  endforeach()
  # name|message (a regular expression)|ray (empty: none given)|more arguments separated by ^
  set(slice_refusals
    "dz_not_zero|--ray must lie in a plane z = const: its dz is 0.5, not 0|0 0 0 1 1 0.5 0 1|"
    "nan|--ray .* holds a non-finite number|0 nan 0 1 0 0 0 1|"
    "infinite_t1|--ray .* holds a non-finite number|0 0 0 1 0 0 0 inf|"
    "float_overflow|--ray .* holds a non-finite number .in float.|1e39 0 0 1 0 0 0 1|"
    "seven_numbers|--ray takes eight numbers|0 0 0 1 0 0 0|"
    "zero_direction|the ray cannot be traced .celldda.: zero direction|0 0 0 0 0 0 0 1|"
    "reversed_range|the ray cannot be traced .celldda.: t0 greater than t1|0 0 0 1 0 0 1 0|"
    "index_out_of_range|the ray cannot be traced .celldda.: index outside the 32-bit range|3e9 0 0 1 0 0 0 1|"
    "too_many_cells|the ray crosses more than 1000000 cells|0 0 0 1 0 0 0 3e6|"
    "unwritable|cannot write .*/no-such-dir/slice.png: No such file or directory||--output^@DIR@/no-such-dir/slice.png"
    "output_is_a_directory|cannot write .*/taken: Is a directory||--output^@DIR@/taken"
    "no_output|--output is required||"
    "empty_output|--output takes a file name||--output="
    "cells_too_few|--cells takes an integer from 2 to 64, not 1||--cells^1"
    "cells_not_a_number|--cells takes an integer from 2 to 64, not ten||--cells^ten"
    "pixels_per_cell|--pixels-per-cell takes an integer from 8 to 256, not 0||--pixels-per-cell^0"
    "picture_too_big|--cells times --pixels-per-cell is at most 2048, not 4096||--cells^16^--pixels-per-cell^256"
    "precision|--precision takes float or double, not half||--precision^half"
    "unknown_option|unknown option --frobnicate||--frobnicate"
    "missing_value|missing value for --cells||--cells")
  foreach(refusal IN LISTS slice_refusals)
    string(REPLACE "|" ";" fields "${refusal}")
    list(GET fields 0 name)
    list(GET fields 1 message)
    list(GET fields 2 ray)
    list(GET fields 3 more)
    string(REPLACE "^" "|" more "${more}")
    set(definitions -DMODE=refuse -DDIR=${slice_dir}/refuses.${name} "-DMESSAGE=${message}" "-DARGS=${more}")
    if(NOT ray STREQUAL "")
      list(APPEND definitions "-DRAY=${ray}")
    endif()
    if(name STREQUAL "output_is_a_directory")
      list(APPEND definitions -DPREPARE=taken)
    elseif(name MATCHES "^(no_output|empty_output)$")
      list(APPEND definitions -DNO_OUTPUT=1)
    endif()
    add_test(NAME tool.render_slice.refuses.${name} COMMAND ${CMAKE_COMMAND} ${definitions} ${slice_check})
  endforeach()
  tool_test(render_slice_help 0 ARGS render --slice --help
    MATCH "--ray.*--precision float.double.*--cells N.*--pixels-per-cell P.*--output FILE")
  tool_test(help_lists_render 0 ARGS --help MATCH "render   --slice")
  # `celldda render` (points, built with OpenVDB too): the built-in scene, a points file and a
  # PointDataGrid file; the
  # celldda panel must equal, pixel by pixel, the first hit of a brute force over every ball,
  # and the node DDA must be seen to clip (missed pixels); the picture read back whole.
  if(TARGET celldda_scenes)
    set(points_dir ${CMAKE_CURRENT_BINARY_DIR}/render_points)
    file(MAKE_DIRECTORY ${points_dir})
    tool_test(render_points.built_in 0 ARGS render --size 48 --seed 3 --output ${points_dir}/built-in.png
      MATCH "scene: built-in, seed 3, 100 points\nnode DDA +2304 rays, [0-9]+ rays/s, [0-9]+ hits; of the brute force's hits: [1-9][0-9]* missed[^\n]*\nseed, float +2304 rays[^\n]*\ncelldda +2304 rays, [0-9]+ rays/s, [0-9]+ hits; of the brute force's hits: 0 missed, 0 on another ball\nPNG 176x[0-9]+ ")
    tool_test(render_points.file 0 ARGS render --size 40 --points ${here}/hit/points.txt --radius 0.5
      --output ${points_dir}/file.png MATCH "scene: .*points.txt, 6 points")
    add_test(NAME tool.render_points.png_reads_back
      COMMAND $<TARGET_FILE:celldda_png_read_check> ${points_dir}/built-in.png)
    set_tests_properties(tool.render_points.png_reads_back PROPERTIES DEPENDS tool.render_points.built_in
      PASS_REGULAR_EXPRESSION "^png 176 [0-9]+ colours ([2-9][0-9]|[0-9][0-9][0-9]+) rgb")
    tool_test(render_points.grid_without_radius 2 ARGS render --grid x.vdb --output x.png
      MATCH "--grid takes one of --radius R, --radius-attribute NAME")
    tool_test(render_points.grid_and_points 2 ARGS render --grid x.vdb --points y.txt --radius 1 --output x.png
      MATCH "give one of --points FILE, --grid FILE")
    if(TARGET celldda_oracle_trees)  # the grid tests' scene files (fixture grid_scenes)
      # The sphere scene's PointDataGrid (voxel 0.5, translated): celldda's panel equals the
      # brute force's pixel by pixel, and the node DDA clips.
      tool_test(render_points.grid 0 ARGS render --size 40 --grid ${scenes}/sphere.vdb --radius 0.3
        --output ${points_dir}/grid.png
        MATCH "scene: .*sphere.vdb 'points', 288 points\nnode DDA +1600 rays, [0-9]+ rays/s, [0-9]+ hits; of the brute force's hits: [1-9][0-9]* missed[^\n]*\nseed, float[^\n]*\ncelldda +1600 rays, [0-9]+ rays/s, [0-9]+ hits; of the brute force's hits: 0 missed, 0 on another ball\n")
      tool_test(render_points.grid_not_points 2 ARGS render --grid ${scenes}/fog.vdb --radius 1 --output x.png
        MATCH "the grid 'density' is Tree_float_5_4_3, not a PointDataGrid")
      set_tests_properties(tool.render_points.grid tool.render_points.grid_not_points
        PROPERTIES FIXTURES_REQUIRED grid_scenes)
    endif()
    tool_test(render_points.no_output 2 ARGS render --size 40 MATCH "--output is required")
    tool_test(render_points.bad_size 2 ARGS render --size 9 --output x.png MATCH "--size takes 32 to 2048, not 9")
    tool_test(render_points.help 0 ARGS render --help
      MATCH "node DDA.*seed, float.*celldda.*--points FILE.*--grid FILE.*--radius-attribute NAME.*--size N")
  endif()
endif()
