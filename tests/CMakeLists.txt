# One GoogleTest program per folder: tests/<group>/*_test.cpp -> bin/test_<group>.
include(GoogleTest)
# Test folders of planners/ code (one per planner, plus the platform's own).
set(DEPBENCH_PLANNER_TEST_GROUPS planners dep vph dwa vfh_plus ftg recovery guide)
file(GLOB _groups LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(group IN LISTS _groups)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${group} AND NOT group STREQUAL "data" AND NOT group STREQUAL "fuzz")
    file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*_test.cpp)
    if(_sources)
      add_executable(test_${group} ${_sources})
      if(group IN_LIST DEPBENCH_PLANNER_TEST_GROUPS)
        # Planner tests link the planners alone: proof that they need no simulator.
        target_link_libraries(test_${group} PRIVATE depbench_planners GTest::gtest GTest::gtest_main)
      else()
        target_link_libraries(test_${group} PRIVATE depbench_suites depbench_report depbench_sim
                              depbench_planners GTest::gtest GTest::gtest_main)
      endif()
      target_compile_definitions(test_${group} PRIVATE
        DEPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        DEPBENCH_CLI="$<TARGET_FILE:depbench>")
      if(group STREQUAL "apps")
        add_dependencies(test_${group} depbench)  # CLI tests run the built binary
      endif()
      if(group STREQUAL "perf")
        add_dependencies(test_${group} depbench)  # bench flag tests run the binary
      endif()
      if(group STREQUAL "suite")
        add_dependencies(test_${group} depbench)  # end-to-end suite tests run the binary
      endif()
      gtest_discover_tests(test_${group} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                           DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${group})
    endif()
  endif()
endforeach()

# planners/ installs as its own CMake package: a consumer built against the installed files
# alone feeds DEP a scan (tests/install/consumer).
set(_consumer_flags "")
if(DEPBENCH_SANITIZE)
  set(_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME PlannersPackage.ConsumerBuildsAgainstTheInstalledPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.sh ${CMAKE_BINARY_DIR}
                 "${_consumer_flags}")
set_tests_properties(PlannersPackage.ConsumerBuildsAgainstTheInstalledPackage PROPERTIES
                     LABELS install TIMEOUT 300)

add_subdirectory(fuzz)  # seed-corpus replay of the libFuzzer targets (tests/fuzz/CMakeLists.txt)

# A real single-node Slurm (scripts/slurm/local_cluster.sh, as root) runs the ci suite as an
# array job of 4 shards plus the merge; exit 77 (skipped, with the reason) where Slurm cannot
# start. scripts/test.sh runs it on its own, its output shown. 600 s: a first run installs
# slurm-wlm and munge with apt; the jobs themselves are bounded at 180 s inside.
add_test(NAME Slurm.ArrayJobOfTheCiSuiteMergesToTheLocalRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:depbench>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.ArrayJobOfTheCiSuiteMergesToTheLocalRun PROPERTIES
                     LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)
