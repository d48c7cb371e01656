find_package(doctest REQUIRED)
include(doctest)

# Unit tests mirror the source: tests/<layer>/test_<file>.cpp tests
# common/<layer>/<file> (and src2d/, src3d/ the front ends'). One executable,
# with the heavy headers precompiled once.
file(GLOB_RECURSE PILLOW_UNIT_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/numerics/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/kernel/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/quality/test_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/smooth/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/geometry/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/check/test_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src2d/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src3d/test_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/test_*.cpp)
# doctest's main, compiled once for both test executables.
add_library(pillow_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(pillow_doctest_main PRIVATE doctest::doctest)
target_compile_options(pillow_doctest_main PRIVATE -O1)
add_executable(unit_tests ${PILLOW_UNIT_TEST_SOURCES})
target_link_libraries(unit_tests PRIVATE pillow_doctest_main)
target_precompile_headers(unit_tests PRIVATE <doctest/doctest.h> <Eigen/Dense> <nlohmann/json.hpp> <filesystem> <string> <vector> <map> <memory> <optional>)
# Test files are compiled in batches (each test file keeps its helpers in its
# own named namespace, so batching cannot make two of them collide), at -O1:
# the code under test is in the layers' libraries, built with the build type's flags.
set_target_properties(unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)
target_compile_options(unit_tests PRIVATE -O1)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(unit_tests PRIVATE PILLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(unit_tests PRIVATE doctest::doctest)
pillow_use_front_ends(unit_tests)
# A case whose name holds a ';' would become a CMake list: its ctest would select no case and pass having run
# nothing; a run of no case fails instead.
set(PILLOW_NO_CASE_RUN "test cases: +0 [|]")
doctest_discover_tests(unit_tests PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION "${PILLOW_NO_CASE_RUN}")

# Property tests (rapidcheck through tests/support/rapidcheck_doctest.hpp).
# ctest pins the seed; run ./property_tests directly with RC_PARAMS to run
# longer, larger or with another seed, or to replay a failure (README).
find_package(rapidcheck REQUIRED)
set(PILLOW_RC_PARAMS "seed=20261214 max_success=200" CACHE STRING "RC_PARAMS for the property tests under ctest")
add_executable(property_tests property/property_claims.cpp property/property_placement.cpp property/property_smoothing.cpp property/property_external_check.cpp property/property_diff.cpp property/property_nested.cpp property/property_window.cpp)
target_precompile_headers(property_tests REUSE_FROM unit_tests)
target_include_directories(property_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Same definitions as unit_tests, or the shared precompiled header is refused.
target_compile_definitions(property_tests PRIVATE PILLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(property_tests PRIVATE pillow_check pillow_doctest_main doctest::doctest rapidcheck)
target_compile_options(property_tests PRIVATE -O1)  # generators and properties; the code under test is in the libraries
pillow_use_front_ends(property_tests)  # the nested levels' properties run the command line's layer
doctest_discover_tests(property_tests PROPERTIES LABELS property ENVIRONMENT "RC_PARAMS=${PILLOW_RC_PARAMS}" FAIL_REGULAR_EXPRESSION "${PILLOW_NO_CASE_RUN}")

# Exhaustive small-scope checks: every region of a 4x4 quad grid (all four
# Alternatives) and of a 3x3x2 and a 2x2x4 hex grid (Alternatives B and D),
# every claim on each. The 3x3x2 grids are split into shards for ctest -j.
add_executable(exhaustive_regions proof/exhaustive_regions.cpp)
target_include_directories(exhaustive_regions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exhaustive_regions PRIVATE pillow_check CLI11::CLI11)
target_compile_options(exhaustive_regions PRIVATE -O1)  # the enumeration; refining and checking are in the libraries
pillow_use_front_ends(exhaustive_regions)  # --levels 2 runs the command line's nested refinement
# The whole 3x3x2 grids (about 2 000 CPU-s) carry the label proof-long, run by
# `scripts/test.sh --long` and by CI after the default run; the default run
# (label proof) has a sixteenth of each (an eighth until placement's repair of
# its low elements made them slower), besides the 4x4 grids whole.
set(PILLOW_PROOF_TESTS "")
set(PILLOW_PROOF_LONG_TESTS "")
foreach(alt A B C D)
  add_test(NAME proof.4x4.${alt} COMMAND exhaustive_regions --grid 4x4 --alternative ${alt})
  list(APPEND PILLOW_PROOF_TESTS proof.4x4.${alt})
endforeach()
foreach(alt B D)
  foreach(shard RANGE 3)
    add_test(NAME proof-long.3x3x2.${alt}.shard${shard} COMMAND exhaustive_regions --grid 3x3x2 --alternative ${alt} --shard ${shard}/4)
    list(APPEND PILLOW_PROOF_LONG_TESTS proof-long.3x3x2.${alt}.shard${shard})
  endforeach()
  add_test(NAME proof.3x3x2.${alt}.sixteenth COMMAND exhaustive_regions --grid 3x3x2 --alternative ${alt} --shard 3/16)
  list(APPEND PILLOW_PROOF_TESTS proof.3x3x2.${alt}.sixteenth)
endforeach()
# The 2x2x4 grid (about 340 s of one core under B, 200 s under D: the default run's longest tests): an eighth of
# each in the default run, the whole in proof-long, in two shards each.
foreach(alt B D)
  add_test(NAME proof.2x2x4.${alt}.eighth COMMAND exhaustive_regions --grid 2x2x4 --alternative ${alt} --shard 5/8)
  list(APPEND PILLOW_PROOF_TESTS proof.2x2x4.${alt}.eighth)
  foreach(shard RANGE 1)
    add_test(NAME proof-long.2x2x4.${alt}.shard${shard} COMMAND exhaustive_regions --grid 2x2x4 --alternative ${alt} --shard ${shard}/2)
    list(APPEND PILLOW_PROOF_LONG_TESTS proof-long.2x2x4.${alt}.shard${shard})
  endforeach()
endforeach()
# Three-refinement (INTERPRETATIONS I24): every region of a 3x3 quad grid and of a
# 2x2x2 hex grid under every Alternative, of the 4x4 grid under D; the
# 2x2x3 grid (about 30 s each) under B and D in proof-long.
foreach(alt A B C D)
  foreach(grid 3x3 2x2x2)
    add_test(NAME proof.3ref.${grid}.${alt} COMMAND exhaustive_regions --grid ${grid} --alternative ${alt} --refinement 3)
    list(APPEND PILLOW_PROOF_TESTS proof.3ref.${grid}.${alt})
  endforeach()
endforeach()
add_test(NAME proof.3ref.4x4.D COMMAND exhaustive_regions --grid 4x4 --alternative D --refinement 3)
list(APPEND PILLOW_PROOF_TESTS proof.3ref.4x4.D)
# Two nested levels (INTERPRETATIONS I26): level 1 the whole 2x2 grid and every
# level-2 region of its 4x4 children (A and D; B and C in proof-long), and
# every level-1 region of a 4x4 grid with the largest level-2 region it
# admits, under every Alternative; in 3D,
# every level-2 region of a 1x1x2 grid's 2x2x4 children (an eighth by default,
# the whole in proof-long, about 4 min).
foreach(alt A B C D)
  add_test(NAME proof.nested.4x4.coarse.${alt} COMMAND exhaustive_regions --levels 2 --grid 4x4 --nested coarse --alternative ${alt})
  list(APPEND PILLOW_PROOF_TESTS proof.nested.4x4.coarse.${alt})
endforeach()
foreach(alt A D)
  add_test(NAME proof.nested.4x4.fine.${alt} COMMAND exhaustive_regions --levels 2 --grid 4x4 --nested fine --alternative ${alt})
  list(APPEND PILLOW_PROOF_TESTS proof.nested.4x4.fine.${alt})
endforeach()
foreach(alt B C)
  add_test(NAME proof-long.nested.4x4.fine.${alt} COMMAND exhaustive_regions --levels 2 --grid 4x4 --nested fine --alternative ${alt})
  list(APPEND PILLOW_PROOF_LONG_TESTS proof-long.nested.4x4.fine.${alt})
endforeach()
add_test(NAME proof.nested.2x2x4.fine.D.eighth COMMAND exhaustive_regions --levels 2 --grid 2x2x4 --nested fine --alternative D --shard 5/8)
list(APPEND PILLOW_PROOF_TESTS proof.nested.2x2x4.fine.D.eighth)
foreach(shard RANGE 3)
  add_test(NAME proof-long.nested.2x2x4.fine.D.shard${shard} COMMAND exhaustive_regions --levels 2 --grid 2x2x4 --nested fine --alternative D --shard ${shard}/4)
  list(APPEND PILLOW_PROOF_LONG_TESTS proof-long.nested.2x2x4.fine.D.shard${shard})
endforeach()
foreach(alt B D)
  add_test(NAME proof-long.3ref.2x2x3.${alt} COMMAND exhaustive_regions --grid 2x2x3 --alternative ${alt} --refinement 3)
  list(APPEND PILLOW_PROOF_LONG_TESTS proof-long.3ref.2x2x3.${alt})
endforeach()
# PASS_REGULAR_EXPRESSION replaces the exit status, so sanitizer reports are failures by name.
set(PILLOW_SANITIZER_REPORTS "FAILED:|ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:")
set_tests_properties(${PILLOW_PROOF_TESTS} PROPERTIES LABELS proof PASS_REGULAR_EXPRESSION "claims C1-C6 hold on every one"
  FAIL_REGULAR_EXPRESSION "${PILLOW_SANITIZER_REPORTS}")
set_tests_properties(${PILLOW_PROOF_LONG_TESTS} PROPERTIES LABELS proof-long PASS_REGULAR_EXPRESSION "claims C1-C6 hold on every one"
  FAIL_REGULAR_EXPRESSION "${PILLOW_SANITIZER_REPORTS}")
# A 1/256 slice of one 3D grid, so the sanitizer job runs the exhaustive checker too.
add_test(NAME exhaustive.smoke COMMAND exhaustive_regions --grid 3x3x2 --alternative D --shard 5/256)
set_tests_properties(exhaustive.smoke PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "1024 regions, claims C1-C6 hold on every one"
  FAIL_REGULAR_EXPRESSION "${PILLOW_SANITIZER_REPORTS}")

# The command line, end to end.
set(PR $<TARGET_FILE:pillowref>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${OUT})
add_test(NAME cli.refine_box_3d COMMAND ${PR} refine --grid 12x12x12 --select box:4:6,4:6,4:6 -o ${OUT}/box.vtu --summary ${OUT}/box.json)
add_test(NAME cli.refine_2d_legacy COMMAND ${PR} refine --grid 10x10 --select box:2:5,3:7 --alternative B -o ${OUT}/q.vtk)
add_test(NAME cli.refine_corner_sphere COMMAND ${PR} refine --grid 8x8x8 --select sphere:0,0,0,2.5 -o ${OUT}/corner.vtu)
add_test(NAME cli.refine_one_axis COMMAND ${PR} refine --grid 8x8x8 --select box:2:5,2:5,2:5 --axes 1 -o ${OUT}/axis1.vtu)
add_test(NAME cli.table COMMAND ${PR} table)
set_tests_properties(cli.table PROPERTIES PASS_REGULAR_EXPRESSION "chopped-even +D +448 +3584 +3096 +3072 +3072 +yes" FAIL_REGULAR_EXPRESSION "false")
add_test(NAME cli.demo COMMAND ${PR} demo -o ${OUT}/demo)
add_test(NAME cli.error_out_of_range COMMAND ${PR} refine --grid 4x4x4 --select box:0:9,0:1,0:1 -o ${OUT}/never.vtu)
set_tests_properties(cli.error_out_of_range PROPERTIES PASS_REGULAR_EXPRESSION "box:0:9,0:1,0:1: range 0:9 on axis 1 must satisfy")
add_test(NAME cli.error_empty COMMAND ${PR} refine --grid 4x4 --select box:0:1,0:1 --unselect box:0:1,0:1 -o ${OUT}/never.vtu)
set_tests_properties(cli.error_empty PROPERTIES PASS_REGULAR_EXPRESSION "selection is empty")
add_test(NAME cli.error_bad_grid COMMAND ${PR} refine --grid 4x0x4 --select box:0:1,0:1,0:1)
set_tests_properties(cli.error_bad_grid PROPERTIES PASS_REGULAR_EXPRESSION "every extent must be between 1")
add_test(NAME cli.error_huge_grid COMMAND ${PR} refine --grid 100000x100000x100000 --select box:0:1,0:1,0:1)
set_tests_properties(cli.error_huge_grid PROPERTIES PASS_REGULAR_EXPRESSION "grid is too large")
add_test(NAME cli.error_bad_cell_file COMMAND ${PR} refine --grid 4x4 --select-file ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_cells.txt)
set_tests_properties(cli.error_bad_cell_file PROPERTIES PASS_REGULAR_EXPRESSION "bad_cells.txt:3: cell index 7 on axis 2 is outside 0..3")
add_test(NAME cli.error_unknown_shape COMMAND ${PR} refine --shape sphere)
set_tests_properties(cli.error_unknown_shape PROPERTIES PASS_REGULAR_EXPRESSION "no such 3D shape")
add_test(NAME cli.refine_warped_grid COMMAND ${PR} refine --grid 6x5 --nodes ${CMAKE_CURRENT_SOURCE_DIR}/data/warped_nodes_6x5.txt --select box:0:3,1:4 -o ${OUT}/warped.vtu)
set_tests_properties(cli.refine_warped_grid PROPERTIES PASS_REGULAR_EXPRESSION "conformal +true" FAIL_REGULAR_EXPRESSION "FAILS")
add_test(NAME cli.error_inverted_grid COMMAND ${PR} refine --grid 2x2 --nodes ${CMAKE_CURRENT_SOURCE_DIR}/data/inverted_nodes_2x2.txt --select box:0:1,0:1)
set_tests_properties(cli.error_inverted_grid PROPERTIES PASS_REGULAR_EXPRESSION "inverted_nodes_2x2.txt: cell \\(1,1\\) is inverted")
# Claim C7 end to end: two runs, on one thread and on two, write byte-identical files.
add_test(NAME cli.deterministic_run1 COMMAND ${PR} refine --shape tripod --alternative B --threads 1 -o ${OUT}/det1.vtu --summary ${OUT}/det1.json)
add_test(NAME cli.deterministic_run2 COMMAND ${PR} refine --shape tripod --alternative B --threads 2 -o ${OUT}/det2.vtu --summary ${OUT}/det2.json)
add_test(NAME cli.error_bad_threads COMMAND ${PR} refine --shape cube --threads -1 -o ${OUT}/never.vtu)
set_tests_properties(cli.error_bad_threads PROPERTIES PASS_REGULAR_EXPRESSION "--threads -1: expected 0 \\(every core\\) to 1024")
add_test(NAME cli.error_huge_threads COMMAND ${PR} refine --shape cube --threads 100000 -o ${OUT}/never.vtu)
set_tests_properties(cli.error_huge_threads PROPERTIES PASS_REGULAR_EXPRESSION "--threads 100000: expected 0 \\(every core\\) to 1024")
add_test(NAME cli.deterministic_compare COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/det1.vtu ${OUT}/det2.vtu)
add_test(NAME cli.deterministic_compare_summary COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/det1.json ${OUT}/det2.json)
add_test(NAME cli.deterministic_clean COMMAND ${CMAKE_COMMAND} -E rm -f ${OUT}/det1.vtu ${OUT}/det2.vtu ${OUT}/det1.json ${OUT}/det2.json)
set_tests_properties(cli.deterministic_clean PROPERTIES FIXTURES_SETUP deterministic_clean)
set_tests_properties(cli.deterministic_run1 cli.deterministic_run2 PROPERTIES FIXTURES_SETUP deterministic_runs FIXTURES_REQUIRED deterministic_clean)
set_tests_properties(cli.deterministic_compare cli.deterministic_compare_summary PROPERTIES FIXTURES_REQUIRED deterministic_runs)
add_test(NAME cli.no_output_on_error COMMAND ${CMAKE_COMMAND} -E cat ${OUT}/never.vtu)
add_test(NAME cli.no_picture_on_error COMMAND ${CMAKE_COMMAND} -E cat ${OUT}/never.svg)
set_tests_properties(cli.no_picture_on_error PROPERTIES WILL_FAIL TRUE DEPENDS "cli.error_render_cut;cli.error_render_zone_data" LABELS cli)
set_tests_properties(cli.no_output_on_error PROPERTIES WILL_FAIL TRUE DEPENDS "cli.error_out_of_range;cli.error_empty;cli.error_bad_threads;cli.error_huge_threads")
# Quality, smoothing, pictures (issues 4 and 6). The picture checks use
# Debian's Python (scripts/install-deps.sh --test installs it and Chromium).
set(SYSTEM_PYTHON /usr/bin/python3)
add_test(NAME cli.refine_smooth_metrics COMMAND ${PR} refine --shape stair --smooth laplace --metrics -o ${OUT}/stair.vtk --summary ${OUT}/stair.json)
set_tests_properties(cli.refine_smooth_metrics PROPERTIES PASS_REGULAR_EXPRESSION "S1-smoothing-kept-domain-and-quality +holds.*condition" FAIL_REGULAR_EXPRESSION "FAILS"
  FIXTURES_SETUP stair_mesh)
add_test(NAME cli.quality COMMAND ${PR} quality ${OUT}/stair.vtk -o ${OUT}/stair-quality.vtu --json ${OUT}/stair-quality.json)
set_tests_properties(cli.quality PROPERTIES PASS_REGULAR_EXPRESSION "2928 hexes.*verdict_scaled_jacobian.*shape.*condition" FIXTURES_REQUIRED stair_mesh FIXTURES_SETUP stair_quality)
add_test(NAME cli.quality_reads_its_own_output COMMAND ${PR} quality ${OUT}/stair-quality.vtu)
set_tests_properties(cli.quality_reads_its_own_output PROPERTIES PASS_REGULAR_EXPRESSION "2928 hexes" FIXTURES_REQUIRED stair_quality)
add_test(NAME cli.error_quality_missing COMMAND ${PR} quality ${OUT}/no-such-mesh.vtu)
set_tests_properties(cli.error_quality_missing PROPERTIES PASS_REGULAR_EXPRESSION "no-such-mesh.vtu: cannot open")
add_test(NAME cli.error_quality_bad_file COMMAND ${PR} quality ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_cells.txt)
set_tests_properties(cli.error_quality_bad_file PROPERTIES PASS_REGULAR_EXPRESSION "bad_cells.txt: unknown mesh format")
add_test(NAME cli.error_smooth COMMAND ${PR} refine --shape cube --smooth wobble)
set_tests_properties(cli.error_smooth PROPERTIES PASS_REGULAR_EXPRESSION "--smooth: wobble not in")
# demo2d: pass X1 meets the pairs {0,1}, {2,3}, {4,5} of columns 1-4, pass X2
# the pair {2,3} of row 2: 4 processed pairs, so 2 + 2 x 4 = 10 pictures.
add_test(NAME cli.demo2d COMMAND ${PR} demo2d --grid 8x6 --select box:1:5,2:3 -o ${OUT}/demo2d)
set_tests_properties(cli.demo2d PROPERTIES PASS_REGULAR_EXPRESSION "wrote 10 steps \\(4 processed slice pairs\\)" FIXTURES_SETUP demo2d)
add_test(NAME cli.demo2d_pictures COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pictures.py demo2d ${OUT}/demo2d 10)
add_test(NAME cli.demo2d_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_demo2d.sh ${OUT}/demo2d 10)
set_tests_properties(cli.demo2d_pictures cli.demo2d_browser PROPERTIES FIXTURES_REQUIRED demo2d)
set_tests_properties(cli.demo2d_browser PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME cli.render COMMAND ${PR} render ${OUT}/stair-quality.vtu -o ${OUT}/stair-cut.svg --cut x<8 --color quality --png ${OUT}/stair-cut.png)
set_tests_properties(cli.render PROPERTIES PASS_REGULAR_EXPRESSION "faces of [0-9]+ elements" FIXTURES_REQUIRED stair_quality FIXTURES_SETUP render)
add_test(NAME cli.render_zone COMMAND ${PR} render ${OUT}/stair.vtk -o ${OUT}/stair-zone.svg --cut y<7 --color zone)
set_tests_properties(cli.render_zone PROPERTIES FIXTURES_REQUIRED stair_mesh FIXTURES_SETUP render_zone)
add_test(NAME cli.render_picture COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pictures.py render ${OUT}/stair-cut.svg)
set_tests_properties(cli.render_picture PROPERTIES FIXTURES_REQUIRED render)
add_test(NAME cli.render_zone_picture COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pictures.py render ${OUT}/stair-zone.svg)
set_tests_properties(cli.render_zone_picture PROPERTIES FIXTURES_REQUIRED render_zone)
add_test(NAME cli.error_render_cut COMMAND ${PR} render ${OUT}/stair.vtk -o ${OUT}/never.svg --cut w<3)
set_tests_properties(cli.error_render_cut PROPERTIES PASS_REGULAR_EXPRESSION "--cut w<3: expected AXIS<VALUE" FIXTURES_REQUIRED stair_mesh)
add_test(NAME cli.error_render_zone_data COMMAND ${PR} render ${OUT}/stair-quality.vtu -o ${OUT}/never.svg --color zone)
set_tests_properties(cli.error_render_zone_data PROPERTIES PASS_REGULAR_EXPRESSION "no in_urz cell data" FIXTURES_REQUIRED stair_quality)
set_tests_properties(cli.refine_smooth_metrics cli.quality cli.quality_reads_its_own_output cli.error_quality_missing cli.error_quality_bad_file
  cli.error_smooth cli.demo2d cli.demo2d_pictures cli.demo2d_browser cli.render cli.render_zone cli.render_picture cli.render_zone_picture
  cli.error_render_cut cli.error_render_zone_data PROPERTIES LABELS cli)

set_tests_properties(cli.refine_box_3d cli.refine_2d_legacy cli.refine_corner_sphere cli.refine_one_axis cli.table cli.demo
  cli.error_out_of_range cli.error_empty cli.error_bad_grid cli.error_huge_grid cli.error_bad_cell_file cli.error_unknown_shape
  cli.refine_warped_grid cli.error_inverted_grid cli.no_output_on_error
  cli.deterministic_run1 cli.deterministic_run2 cli.deterministic_compare cli.deterministic_compare_summary cli.deterministic_clean
  PROPERTIES LABELS cli)
# A doctest-discovered case gets a ctest COST through a file ctest includes after doctest's own (as the
# sanitize-long labels below): the three-level 3D property (about 120 s) would otherwise start last and run alone.
set(PILLOW_CASE_COST_FILE "${CMAKE_CURRENT_BINARY_DIR}/case_costs.cmake")
file(WRITE ${PILLOW_CASE_COST_FILE}
  "set_tests_properties([==[property: 3D three nested levels: every claim, C4 across levels, pillowref check]==] PROPERTIES COST 120)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PILLOW_CASE_COST_FILE})
if(PILLOW_SANITIZE)
  # The unit and property cases that take 100-480 s each under the sanitizers (3-60 s in Release; the windows'
  # in 3D: their 2D properties and the window's unit cases run the same code), label
  # sanitize-long there (test.sh --sanitize leaves them out, --sanitize --long runs them); smaller cases run
  # the same code. doctest's discovered tests exist only once ctest reads their file, so the labels go in a file
  # ctest includes after it.
  set(PILLOW_SANITIZE_LONG_CASES
    "Table 3-1 quality targets of issue 4"
    "nesting margin: the farthest transition zones measured, one cell inside it (3D)"
    "adapt an STL cube: every level-2 cell at its faces holds 8 elements, conformal and positive"
    "level_grid: placeholder cells at the zone's concave corners stay positive (a ball, three levels)"
    "property: 3D three nested levels: every claim, C4 across levels, pillowref check"
    "property: 3D two nested levels: every claim, C4 across levels, pillowref check"
    "smoothing problem: an element that leans into a neighbour cell is kept there (its home cell)"
    "refine on a window: the same files as --whole-grid"
    "property: 3D refinement on a window is the whole grid's"
    "property: 3D smoothing on a window is the whole grid's")
  set(PILLOW_SANITIZE_LONG_FILE "${CMAKE_CURRENT_BINARY_DIR}/sanitize_long_cases.cmake")
  file(WRITE ${PILLOW_SANITIZE_LONG_FILE} "")
  foreach(c ${PILLOW_SANITIZE_LONG_CASES})
    string(FIND "${c}" "property:" is_property)
    if(is_property EQUAL 0)
      set(l property)
    else()
      set(l unit)
    endif()
    file(APPEND ${PILLOW_SANITIZE_LONG_FILE} "set_tests_properties([==[${c}]==] PROPERTIES LABELS \"${l};sanitize-long\")\n")
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PILLOW_SANITIZE_LONG_FILE})
  # ctest ignores a name it does not know: a renamed case would rejoin the short run unnoticed; this fails instead.
  # The command-line tests of that label (set below, where they are defined): the expected count comes from both lists.
  set(PILLOW_SANITIZE_LONG_CLI cli.table cli.demo cli.regions_as_placed cli.compare cli.adapt_sphere
    cli.adapt_torus_inside cli.check_sphere_smoothed)
  list(LENGTH PILLOW_SANITIZE_LONG_CASES n_long_cases)
  list(LENGTH PILLOW_SANITIZE_LONG_CLI n_long_cli)
  math(EXPR n_long "${n_long_cases} + ${n_long_cli}")
  add_test(NAME sanitize_long_labels COMMAND ${CMAKE_CTEST_COMMAND} -N -L sanitize-long WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(sanitize_long_labels PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "Total Tests: ${n_long}\n")
  # The whole Table 3-1 with optimisation (cli.table) runs 20 minutes under the sanitizers (54 s in Release) and the
  # demo (every shape with the default smoothing) more than 25 minutes; test.sh --sanitize leaves them out,
  # --sanitize --long runs them (more at the end of this file).
endif()

# pillowref check (issue 5): our refine's meshes pass in every format, each
# broken fixture fails with its own kind (broken_fixtures.py), and VTK, Gmsh
# and meshio read our files and agree with our counts and scaled Jacobians,
# and write files our readers read (oracles.py; Debian's Python packages,
# installed by scripts/install-deps.sh --test).
add_test(NAME cli.check_broken_fixtures COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/broken_fixtures.py ${PR} ${OUT}/broken)
set_tests_properties(cli.check_broken_fixtures PROPERTIES PASS_REGULAR_EXPRESSION "every broken fixture fails check with its own kind")
add_test(NAME cli.check_oracles COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/oracles.py ${PR} ${OUT}/oracles)
set_tests_properties(cli.check_oracles PROPERTIES PASS_REGULAR_EXPRESSION "VTK, Gmsh and meshio agree with pillowref on every file")
# Three-refinement (issue 16): outputs pass check --expect 3 (and fail the 2^D count), a corner cell,
# Table 4-1's comparison, and the options three-refinement refuses.
add_test(NAME cli.refine3_corner_check COMMAND bash -c "$<TARGET_FILE:pillowref> refine --grid 6x6x6 --select box:0:1,0:1,0:1 --refinement 3 -q -o ${OUT}/r3corner.vtu && $<TARGET_FILE:pillowref> check ${OUT}/r3corner.vtu --grid 6x6x6 --select box:0:1,0:1,0:1 --expect 3 && ! $<TARGET_FILE:pillowref> check ${OUT}/r3corner.vtu --grid 6x6x6 --select box:0:1,0:1,0:1 > /dev/null")
set_tests_properties(cli.refine3_corner_check PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "elements per selected cell \\(1 cells, expect 27\\): 27: 1 cell")
foreach(fmt vtu msh)
  add_test(NAME cli.refine3_stair_${fmt} COMMAND bash -c "$<TARGET_FILE:pillowref> refine --shape stair --refinement 3 -q -o ${OUT}/r3stair.${fmt} --summary ${OUT}/r3stair-${fmt}.json && $<TARGET_FILE:pillowref> check ${OUT}/r3stair.${fmt} --shape stair --expect 3")
  set_tests_properties(cli.refine3_stair_${fmt} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "every check passes")
endforeach()
add_test(NAME cli.compare COMMAND ${PR} compare --smooth none)
# Since placement repairs its low elements (INTERPRETATIONS I28), three-refinement's cube as placed is above
# two-refinement's (0.509 against 0.501); that row, and it alone, may say so (README "Three-refinement").
set_tests_properties(cli.compare PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "test-b +2632 .*hold.*factor of 2 \\(ratio > 2\\): +yes.*before smoothing: +(yes|NO on cube \\([0-9.]+ < [0-9.]+\\)[^,]).*thesis's before smoothing: +yes"
  FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME proof-long.compare_smoothed COMMAND ${PR} compare)
set_tests_properties(proof-long.compare_smoothed PROPERTIES LABELS proof-long
  PASS_REGULAR_EXPRESSION "factor of 2 \\(ratio > 2\\): +yes" FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME cli.error_refine3_offset COMMAND ${PR} refine --grid 4x4 --select box:1:2,1:2 --refinement 3 --pair-offset 1)
set_tests_properties(cli.error_refine3_offset PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "three-refinement pillows every layer alone")
add_test(NAME cli.error_refine_4 COMMAND ${PR} refine --grid 4x4 --select box:1:2,1:2 --refinement 4)
set_tests_properties(cli.error_refine_4 PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "--refinement: 4 not in")

# The conformance kit and pillowref diff (issue 18): Debian's Python and meshio.
add_test(NAME cli.conformance_kit COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/conformance_kit.py ${PR} ${OUT}/conformance)
set_tests_properties(cli.conformance_kit PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "PASS: bad input refused with one line" FAIL_REGULAR_EXPRESSION "FAIL")
# The whole kit: every case written, and each reference compared with itself.
add_test(NAME cli.suite_full COMMAND bash -c "set -e; rm -rf ${OUT}/kit-full; $<TARGET_FILE:pillowref> suite -o ${OUT}/kit-full > /dev/null; n=0; for c in ${OUT}/kit-full/*/; do $<TARGET_FILE:pillowref> diff $c/reference.vtu --case $c | grep -q 'verdict: identical topology'; n=$((n+1)); done; echo \"$n cases, every reference identical to itself\"")
set_tests_properties(cli.suite_full PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^6[0-9] cases, every reference identical to itself")
add_test(NAME cli.error_diff_without_grid COMMAND ${PR} diff ${OUT}/box.vtu ${OUT}/box.vtu)
set_tests_properties(cli.error_diff_without_grid PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "diff: give the original grid")
foreach(fmt vtu vtk msh)
  add_test(NAME cli.check_stair_${fmt} COMMAND bash -c "$<TARGET_FILE:pillowref> refine --shape stair -q -o ${OUT}/check-stair.${fmt} && $<TARGET_FILE:pillowref> check ${OUT}/check-stair.${fmt} --shape stair --json ${OUT}/check-stair-${fmt}.json")
  set_tests_properties(cli.check_stair_${fmt} PROPERTIES PASS_REGULAR_EXPRESSION "elements per selected cell \\(48 cells, expect 8\\): 8: 48 cells.*every check passes" LABELS cli)
endforeach()
add_test(NAME cli.check_expect_3 COMMAND ${PR} check ${OUT}/box.vtu --grid 12x12x12 --select box:4:6,4:6,4:6 --expect 3)
set_tests_properties(cli.check_expect_3 PROPERTIES PASS_REGULAR_EXPRESSION "cell \\(4,4,4\\) is selected and holds 8 elements, not 27" DEPENDS cli.refine_box_3d)
add_test(NAME cli.check_expect_3_status COMMAND ${PR} check ${OUT}/box.vtu --grid 12x12x12 --select box:4:6,4:6,4:6 --expect 3)
set_tests_properties(cli.check_expect_3_status PROPERTIES WILL_FAIL TRUE DEPENDS cli.refine_box_3d)
add_test(NAME cli.check_without_domain COMMAND ${PR} check ${OUT}/box.vtu)
set_tests_properties(cli.check_without_domain PROPERTIES PASS_REGULAR_EXPRESSION "volume equals the original domain's +not checked.*every check passes" DEPENDS cli.refine_box_3d)
add_test(NAME cli.error_check_missing COMMAND ${PR} check ${OUT}/no-such-mesh.msh)
set_tests_properties(cli.error_check_missing PROPERTIES PASS_REGULAR_EXPRESSION "no-such-mesh.msh: cannot open")
add_test(NAME cli.error_check_select_without_grid COMMAND ${PR} check ${OUT}/box.vtu --select box:0:1,0:1,0:1)
set_tests_properties(cli.error_check_select_without_grid PROPERTIES PASS_REGULAR_EXPRESSION "--select needs the original" DEPENDS cli.refine_box_3d)
add_test(NAME cli.error_check_dimension COMMAND ${PR} check ${OUT}/box.vtu --grid 4x4 --select box:0:1,0:1)
set_tests_properties(cli.error_check_dimension PROPERTIES PASS_REGULAR_EXPRESSION "--grid has 2 extents, the mesh is 3D" DEPENDS cli.refine_box_3d)
add_test(NAME cli.error_check_expect COMMAND ${PR} check ${OUT}/box.vtu --expect 4)
set_tests_properties(cli.error_check_expect PROPERTIES PASS_REGULAR_EXPRESSION "--expect 4: expected 2" DEPENDS cli.refine_box_3d)
add_test(NAME cli.error_refine_format COMMAND ${PR} refine --grid 4x4 --select box:0:1,0:1 -o ${OUT}/never.stl)
set_tests_properties(cli.error_refine_format PROPERTIES PASS_REGULAR_EXPRESSION "never.stl: unknown output format")
set_tests_properties(cli.check_broken_fixtures cli.check_oracles cli.check_expect_3 cli.check_expect_3_status cli.check_without_domain cli.error_check_missing
  cli.error_check_select_without_grid cli.error_check_dimension cli.error_check_expect cli.error_refine_format PROPERTIES LABELS cli)
# Regression: before smoothing had an edge floor, `optimize` shrank an edge of
# this sphere region to 1.8e-7, which check reported as coincident nodes.
add_test(NAME cli.check_sphere_smoothed COMMAND bash -c "$<TARGET_FILE:pillowref> refine --grid 12x12x12 --select sphere:6,6,6,4 -q -o ${OUT}/sphere.vtu --binary && $<TARGET_FILE:pillowref> check ${OUT}/sphere.vtu --grid 12x12x12 --select sphere:6,6,6,4")
set_tests_properties(cli.check_sphere_smoothed PROPERTIES PASS_REGULAR_EXPRESSION "280 cells, expect 8\\): 8: 280 cells.*every check passes" LABELS cli)
add_test(NAME cli.error_zlib_format COMMAND ${PR} refine --shape stair --zlib -o ${OUT}/never-zlib.msh)
set_tests_properties(cli.error_zlib_format PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^pillowref: error: --zlib compresses .vtu files only, not .*never-zlib.msh")
# Issue 14: a selection so scattered (random 30 % of a 10^3 grid, seed 5)
# that it gives more elements (8 033) than refining every cell (8 000): warned.
add_test(NAME cli.refine_scattered_warning COMMAND bash -c "$<TARGET_FILE:pillowref> refine --grid 10x10x10 --select-file ${CMAKE_CURRENT_SOURCE_DIR}/data/scattered_30_percent_10x10x10.txt --smooth none --summary ${OUT}/scattered.json && grep '\"more_elements_than_whole_grid\": true' ${OUT}/scattered.json")
set_tests_properties(cli.refine_scattered_warning PROPERTIES PASS_REGULAR_EXPRESSION "warning +this selection gives more elements \\(8033\\) than refining the whole grid would \\(8000\\).*more_elements_than_whole_grid" LABELS cli)
# Issue 14: the 48^3 ball of radius 12 as placed wrote coincident nodes (the
# quality search squashed pillow layers); refine now runs pillowref check on
# what it writes, and this one passes it.
add_test(NAME cli.refine_ball_48_as_placed COMMAND bash -c "$<TARGET_FILE:pillowref> refine --grid 48x48x48 --select sphere:24,24,24,12 --smooth none -o ${OUT}/ball48.vtu && $<TARGET_FILE:pillowref> check ${OUT}/ball48.vtu --grid 48x48x48 --select sphere:24,24,24,12")
set_tests_properties(cli.refine_ball_48_as_placed PROPERTIES PASS_REGULAR_EXPRESSION "C1-all-quad-hex +holds.*pillowref-check +holds.*every check passes" FAIL_REGULAR_EXPRESSION "FAILS" LABELS cli)
add_test(NAME cli.error_check_empty_selection COMMAND ${PR} check ${OUT}/box.vtu --grid 12x12x12 --select sphere:100,100,100,1)
set_tests_properties(cli.error_check_empty_selection PROPERTIES PASS_REGULAR_EXPRESSION "check: the selection is empty" DEPENDS cli.refine_box_3d LABELS cli)
add_test(NAME cli.error_check_tolerance COMMAND ${PR} check ${OUT}/box.vtu --tolerance inf)
set_tests_properties(cli.error_check_tolerance PROPERTIES PASS_REGULAR_EXPRESSION "must be positive and at most 0.1" DEPENDS cli.refine_box_3d LABELS cli)

# Fault tests (issue 12): a write that fails part-way (an LD_PRELOAD shim
# that makes write(2) return ENOSPC; test-only, never linked into
# pillowref), a full tmpfs (skipped where it cannot be mounted), kill -9
# during a write, two concurrent writers, a memory limit, special paths.
add_library(failing_write SHARED fault/failing_write.cpp)
target_link_libraries(failing_write PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(failing_write PROPERTIES CXX_VISIBILITY_PRESET default)
foreach(case write_failure full_tmpfs kill_during_write concurrent_writers memory_limit paths)
  add_test(NAME fault.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault/fault_tests.sh ${PR} $<TARGET_FILE:failing_write> ${CMAKE_CURRENT_BINARY_DIR}/fault ${case})
  set_tests_properties(fault.${case} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "PASS: " FAIL_REGULAR_EXPRESSION "FAIL: |${PILLOW_SANITIZER_REPORTS}" SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(fault.kill_during_write fault.memory_limit PROPERTIES RUN_SERIAL TRUE)

# Non-finite coordinates (issue 12): quality and render refuse the mesh naming
# the node; check reports it as bad_coordinate.
add_test(NAME cli.error_quality_nan COMMAND ${PR} quality ${CMAKE_CURRENT_SOURCE_DIR}/data/nan_node.vtk)
set_tests_properties(cli.error_quality_nan PROPERTIES PASS_REGULAR_EXPRESSION "nan_node.vtk: node 5 has coordinate nan, not a finite number" LABELS cli)
add_test(NAME cli.error_render_nan COMMAND ${PR} render ${CMAKE_CURRENT_SOURCE_DIR}/data/nan_node.vtk -o ${OUT}/never.svg)
set_tests_properties(cli.error_render_nan PROPERTIES PASS_REGULAR_EXPRESSION "nan_node.vtk: node 5 has coordinate nan, not a finite number" LABELS cli)
add_test(NAME cli.check_nan COMMAND ${PR} check ${CMAKE_CURRENT_SOURCE_DIR}/data/nan_node.vtk)
set_tests_properties(cli.check_nan PROPERTIES PASS_REGULAR_EXPRESSION "bad_coordinate: node 5 has a coordinate that is not a finite number" LABELS cli)
add_test(NAME cli.check_nan_status COMMAND bash -c "$<TARGET_FILE:pillowref> check ${CMAKE_CURRENT_SOURCE_DIR}/data/nan_node.vtk > /dev/null; test $? -eq 3")
set_tests_properties(cli.check_nan_status PROPERTIES LABELS cli)

# The layers (issue 13): no include reaches up or sideways past its layer.
add_test(NAME layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "goes to its own layer or one below" FAIL_REGULAR_EXPRESSION "LAYER VIOLATION")

# The installable package (issue 13): a separate project finds it and uses it.
add_test(NAME install.find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(install.find_package PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "PASS: .*external check passes|external check passes.*PASS: " FAIL_REGULAR_EXPRESSION "FAILS|FAIL:")

# The Python module (issue 13): Debian's /usr/bin/python3, numpy and meshio.
if(TARGET pillowref_python)
  set(PILLOW_PYTHON_TEST_ENV "PYTHONPATH=${PILLOW_PYTHON_MODULE_DIR};PILLOWREF=$<TARGET_FILE:pillowref>")
  if(PILLOW_SANITIZE)
    # The interpreter is not instrumented: the ASan runtime must be loaded
    # first, and the interpreter's own allocations are not ours to leak-check.
    # libstdc++ beside it, so that ASan's __cxa_throw interceptor finds the real one.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE PILLOW_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE PILLOW_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND PILLOW_PYTHON_TEST_ENV "LD_PRELOAD=${PILLOW_LIBASAN} ${PILLOW_LIBSTDCXX}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  add_test(NAME python.bindings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pillowref.py -v)
  set_tests_properties(python.bindings PROPERTIES LABELS python
    ENVIRONMENT "${PILLOW_PYTHON_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "FAILED|Error|${PILLOW_SANITIZER_REPORTS}" PASS_REGULAR_EXPRESSION "OK")
endif()

# Nested levels and adapt (issue 17, INTERPRETATIONS I26).
add_test(NAME cli.refine_levels COMMAND bash -c "$<TARGET_FILE:pillowref> refine --grid 8x8x8 --select box:0:8,0:8,0:8 --level 2:box:4:12,4:12,4:12 --level 3:box:12:20,12:20,12:20 --smooth laplace -o ${OUT}/levels3.vtu --summary ${OUT}/levels3.json && $<TARGET_FILE:pillowref> check ${OUT}/levels3.vtu --grid 8x8x8")
set_tests_properties(cli.refine_levels PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "level 3 +512 of 32768 cells.*C4-nested-element-counts +holds.*pillowref-check +holds.*every check passes" FAIL_REGULAR_EXPRESSION "FAILS")
add_test(NAME cli.error_level_nesting COMMAND ${PR} refine --grid 8x8x8 --select box:1:7,1:7,1:7 --level 2:box:5:11,5:11,5:11)
set_tests_properties(cli.error_level_nesting PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^pillowref: error: level 2's region: cell \\(5,5,5\\) is closer than 4 level-2 cells to a cell outside level 1's region")
add_test(NAME cli.error_level_skipped COMMAND ${PR} refine --grid 8x8 --select box:0:8,0:8 --level 3:box:0:4,0:4)
set_tests_properties(cli.error_level_skipped PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "level 2 has no region")
add_test(NAME cli.error_level_range COMMAND ${PR} refine --grid 8x8 --select box:0:8,0:8 --level 2:box:0:40,0:4)
set_tests_properties(cli.error_level_range PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "--level 2:box:0:40,0:4: range 0:40 on axis 1")
add_test(NAME cli.adapt_sphere COMMAND bash -c "$<TARGET_FILE:pillowref> adapt --grid 16x16x16 --geometry sphere:8,8,8,5 --levels 2 --smooth none -o ${OUT}/adapt_sphere.vtu --summary ${OUT}/adapt_sphere.json && $<TARGET_FILE:pillowref> check ${OUT}/adapt_sphere.vtu --grid 16x16x16 && $<TARGET_FILE:pillowref> render ${OUT}/adapt_sphere.vtu -o ${OUT}/adapt_sphere.svg --color level --cut 'y<8'")
set_tests_properties(cli.adapt_sphere PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "level 2 +2216 of 32768 cells.*pillowref-check +holds.*every check passes.*wrote .*adapt_sphere.svg" FAIL_REGULAR_EXPRESSION "FAILS")
add_test(NAME cli.adapt_torus_inside COMMAND ${PR} adapt --grid 16x16x8 --geometry torus:8,8,4,5,2 --levels 2 --smooth none --keep inside -o ${OUT}/adapt_torus.vtu)
set_tests_properties(cli.adapt_torus_inside PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "kept_elements .*C4-nested-element-counts +holds" FAIL_REGULAR_EXPRESSION "FAILS")
add_test(NAME cli.error_adapt_geometry COMMAND ${PR} adapt --grid 8x8 --geometry sphere:1,2,3,4)
set_tests_properties(cli.error_adapt_geometry PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^pillowref: error: --geometry sphere:1,2,3,4: a 2D geometry is circle")
add_test(NAME cli.error_adapt_stl COMMAND ${PR} adapt --grid 8x8x8 --geometry ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.stl)
set_tests_properties(cli.error_adapt_stl PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "CMakeLists.stl.*(does not exist|no such|cannot)")
add_test(NAME cli.error_levels_memory COMMAND ${PR} refine --grid 64x64x64 --select box:0:64,0:64,0:64 --level 2:box:4:124,4:124,4:124 --level 3:box:20:40,20:40,20:40 --max-memory 1G --smooth none)
set_tests_properties(cli.error_levels_memory PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^pillowref: error: refine over 3 nested levels needs about [0-9.]+ GiB, more than --max-memory 1.0 GiB")
add_test(NAME cli.error_adapt_levels_nodes COMMAND ${PR} adapt --grid 64x64x64 --geometry sphere:32,32,32,20 --levels 6 --smooth none)
set_tests_properties(cli.error_adapt_levels_nodes PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^pillowref: error: level 4's grid would have more than 33554432 nodes")

# The benchmarks (issue 15) run once at a tiny size, so that they cannot rot;
# their figures come from scripts/bench.sh, never from a test.
if(PILLOW_BENCHMARKS)
  foreach(b refine_benchmark check_benchmark adapt_benchmark)
    add_test(NAME bench.smoke.${b} COMMAND ${b} --smoke --benchmark_min_time=0)
    set_tests_properties(bench.smoke.${b} PROPERTIES LABELS cli FAIL_REGULAR_EXPRESSION "ERROR OCCURRED|error")
  endforeach()
endif()

# Issue 14's regions (README "Regions away from the thesis's shapes"): balls of
# radius 4-10 in 24^3 and 32^3, ellipsoids, a diagonal slab, a hollow box, a
# half ball, random 10 % and 30 %, on the uniform, warped, cylindrical-shell
# and spherical-shell grids, as placed: every one passes every claim and
# `pillowref check` (refine exits 3 otherwise). About 80 s; under the
# sanitizers it joins sanitize-long.
# The regions on the uniform and warped grids; those on the cylindrical and spherical shells (about 250 s since
# placement repairs its low elements) have the label regions-long: test.sh --long runs them (in Release); CI's 90
# minutes do not allow them.
add_test(NAME cli.regions_as_placed COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/regions_table.py $<TARGET_FILE:pillowref> --as-placed --except shell)
set_tests_properties(cli.regions_as_placed PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "22 of 22 regions pass every claim and pillowref check.*22 of 22 regions meet the placement bounds"
  FAIL_REGULAR_EXPRESSION "[|] no [(]")
add_test(NAME regions-long.as_placed_shells COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/regions_table.py $<TARGET_FILE:pillowref> --as-placed --only shell)
set_tests_properties(regions-long.as_placed_shells PROPERTIES LABELS regions-long PASS_REGULAR_EXPRESSION "14 of 14 regions pass every claim and pillowref check.*14 of 14 regions meet the placement bounds"
  FAIL_REGULAR_EXPRESSION "[|] no [(]")
# Under the sanitizers, the command-line runs of 3-4 minutes there (the regions; comparisons, adapt and a sphere
# with the default smoothing) join sanitize-long; the Release run has them all.
if(PILLOW_SANITIZE)
  set_tests_properties(${PILLOW_SANITIZE_LONG_CLI} PROPERTIES LABELS "cli;sanitize-long")
endif()

# ctest starts the costliest tests first; a fresh build directory has no record of their times, so the longest
# (seconds of one core in Release) say theirs, or they start last and run alone at the end of a -j2 run.
set_tests_properties(cli.regions_as_placed PROPERTIES COST 100)
set_tests_properties(proof.3x3x2.B.sixteenth PROPERTIES COST 75)
set_tests_properties(cli.demo PROPERTIES COST 120)
set_tests_properties(cli.table PROPERTIES COST 110)
set_tests_properties(proof.3x3x2.D.sixteenth PROPERTIES COST 55)
