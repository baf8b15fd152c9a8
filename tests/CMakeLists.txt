find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so a failure names its stage. Two kinds, told apart by ctest LABELS:
#   unit/test_<stage>.cpp      (label unit)      mirrors wasm/core/: synthetic inputs with known answers, readers on real files
#   accuracy/test_<what>.cpp   (label accuracy)  experiments on real data and the demo: measured relations and pins
add_library(keypose_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/unit/support/test_data.cpp)
target_include_directories(keypose_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_link_libraries(keypose_test_support PUBLIC keypose_core GTest::gtest)
# Only the data finder needs the path (an absolute path in every test, or in the precompiled header, would
# defeat ccache across checkouts).
set_source_files_properties(unit/support/test_data.cpp PROPERTIES
  COMPILE_DEFINITIONS KEYPOSE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# GoogleTest and Eigen parsed once, not in every test file (measured: 1-2.5 s of CPU less per test file, about
# 10 % of the test build): the support library's precompiled header, reused by every test executable.
target_precompile_headers(keypose_test_support PRIVATE <gtest/gtest.h> <Eigen/Dense> <string> <vector>)
foreach(kind unit accuracy)
  file(GLOB kind_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/test_*.cpp)
  foreach(test_source ${kind_tests})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source})
    target_link_libraries(${test_name} PRIVATE keypose_test_support GTest::gtest_main)
    target_precompile_headers(${test_name} REUSE_FROM keypose_test_support)
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "KEYPOSE_SOURCE_DIR=${CMAKE_SOURCE_DIR}" LABELS ${kind})
  endforeach()
endforeach()

# The benchmarks are not tests (npm test never runs them): outside the default build, built by the target benches
# (scripts/bench.sh, npm run bench).
find_package(benchmark QUIET)
file(GLOB KEYPOSE_NATIVE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
if(benchmark_FOUND AND KEYPOSE_NATIVE_BENCHES)
  add_custom_target(benches)
  foreach(bench_source ${KEYPOSE_NATIVE_BENCHES})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    add_executable(${bench_name} EXCLUDE_FROM_ALL ${bench_source})
    add_dependencies(benches ${bench_name})
    target_link_libraries(${bench_name} PRIVATE keypose_test_support benchmark::benchmark)
    target_include_directories(${bench_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  endforeach()
endif()

# The command line end to end: a magnetic-capture CSV (a seed the project made from the body model) converted to TRC.
if(TARGET keypose)
  add_test(NAME Cli.ConvertMagneticCsvToTrc
           COMMAND keypose convert ${CMAKE_SOURCE_DIR}/tests/fuzz/seeds/fuzz_read_magnetic_csv/own-offsets.csv
                   ${CMAKE_CURRENT_BINARY_DIR}/own-offsets.trc)
  set_tests_properties(Cli.ConvertMagneticCsvToTrc PROPERTIES PASS_REGULAR_EXPRESSION "\"synthesized\": *0")
  # Usage errors: one message format ("keypose CMD: --FLAG: 'VALUE' is not a number") and one exit code, 2.
  add_test(NAME Cli.BadNumberExitsTwoInConvert
           COMMAND sh -c "\"$<TARGET_FILE:keypose>\" convert in.c3d out.trc --sigma abc; echo exit=$?")
  set_tests_properties(Cli.BadNumberExitsTwoInConvert PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"keypose convert: --sigma: 'abc' is not a number\".*exit=2")
  add_test(NAME Cli.BadNumberExitsTwoInBeats
           COMMAND sh -c "\"$<TARGET_FILE:keypose>\" beats music.wav --min-bpm 9O; echo exit=$?")
  set_tests_properties(Cli.BadNumberExitsTwoInBeats PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"keypose beats: --min-bpm: '9O' is not a number\".*exit=2")
  add_test(NAME Cli.MeterOutsideTwoToFourExitsTwoInBeats
           COMMAND sh -c "\"$<TARGET_FILE:keypose>\" beats music.wav --meter 5; echo exit=$?")
  set_tests_properties(Cli.MeterOutsideTwoToFourExitsTwoInBeats PROPERTIES PASS_REGULAR_EXPRESSION
                       "--meter: '5' is not one of auto, 2, 3, 4\".*exit=2")
  add_test(NAME Cli.UnknownOptionExitsTwo
           COMMAND sh -c "\"$<TARGET_FILE:keypose>\" lowdim --dims 2 --synht; echo exit=$?")
  set_tests_properties(Cli.UnknownOptionExitsTwo PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"keypose lowdim: unknown option '--synht'\".*exit=2")
  add_test(NAME Cli.MissingRequiredOptionExitsTwo
           COMMAND sh -c "\"$<TARGET_FILE:keypose>\" synth --performers 2; echo exit=$?")
  set_tests_properties(Cli.MissingRequiredOptionExitsTwo PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"keypose synth: --out is required\".*exit=2")
  # The archive index (issue 23): tests/cli/test_index_archive.sh, one case each, on small synthetic archives and
  # on the whole real data folder.
  set(index_cases second-run:SecondRunSkipsEveryTakeAndRedoesAChangedOne
                  killed-run:KilledAndResumedRunEndsWithTheWholeRunsRows
                  shards:ThreeShardsMergedGiveOneShardsRows
                  broken-file:BrokenFileIsOneErrorRowAndTheRestIndexed
                  manifest:ManifestKeepsMetadataAndMusic
                  mapping:MappingFixAppliesToItsRigOnly
                  joint-take:VideoStyleJointTakeIndexedOnItsMusic
                  real-data:WholeDataFolderIndexedWithMusicWhereItHasSome)
  foreach(entry ${index_cases})
    string(REPLACE ":" ";" parts ${entry})
    list(GET parts 0 index_case)
    list(GET parts 1 index_claim)
    add_test(NAME Cli.Index${index_claim}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_index_archive.sh ${index_case} $<TARGET_FILE:keypose>
                     ${CMAKE_CURRENT_BINARY_DIR}/index-tests)
    set_tests_properties(Cli.Index${index_claim} PROPERTIES SKIP_RETURN_CODE 77 LABELS cli)
  endforeach()
  # The archive's search (issue 24): tests/cli/test_index_search.sh, one case each, on a 3-take synthetic archive.
  set(search_cases own-keypose:OwnKeyposeComesFirstAtDistanceZero
                   exclude-take:ExcludeTakeLeavesOnlyTheOtherTakes
                   take-not-indexed:TakeOutsideTheArchiveIsReadAndFindsItsCopy
                   pose-file:OneFrameTrcIsAQueryPose
                   errors:NotAnArchiveNewerSchemaAndMissingTakeEachSaySo)
  foreach(entry ${search_cases})
    string(REPLACE ":" ";" parts ${entry})
    list(GET parts 0 search_case)
    list(GET parts 1 search_claim)
    add_test(NAME Cli.IndexSearch${search_claim}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_index_search.sh ${search_case} $<TARGET_FILE:keypose>
                     ${CMAKE_CURRENT_BINARY_DIR}/search-tests)
    set_tests_properties(Cli.IndexSearch${search_claim} PROPERTIES LABELS cli)
  endforeach()
  # Help is asked for, not a usage error: the command list (or a command's options) on stdout, exit 0. stderr is
  # dropped, so the text must be on stdout.
  add_test(NAME Cli.HelpFlagsAndHelpCommandPrintTheCommandListAndExitZero
           COMMAND sh -c "for a in --help -h help; do \"$<TARGET_FILE:keypose>\" $a 2>/dev/null; echo exit=$?; done")
  set_tests_properties(Cli.HelpFlagsAndHelpCommandPrintTheCommandListAndExitZero PROPERTIES
                       PASS_REGULAR_EXPRESSION
                       "usage: keypose COMMAND.*keypose convert IN.*exit=0.*usage: keypose COMMAND.*exit=0.*usage: keypose COMMAND.*exit=0"
                       FAIL_REGULAR_EXPRESSION "unknown command;exit=[1-9]")
  add_test(NAME Cli.CommandHelpAndHelpCommandPrintItsOptionsAndExitZero
           COMMAND sh -c "for a in 'convert --help' 'help convert'; do \"$<TARGET_FILE:keypose>\" $a 2>/dev/null; echo exit=$?; done")
  set_tests_properties(Cli.CommandHelpAndHelpCommandPrintItsOptionsAndExitZero PROPERTIES
                       PASS_REGULAR_EXPRESSION "--sigma.*exit=0.*--sigma.*exit=0"
                       FAIL_REGULAR_EXPRESSION "unknown command;exit=[1-9]")
endif()
