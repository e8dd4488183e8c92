# The controller-settings search (tools/tune/search_gains.py, docs/controller.md "Tuning").
# Smoke test: the shipped defaults, as the search's centre, score what they scored when they
# were chosen on seed 1 (2.0, the most there is: stepping, the 1 m/s walk and case A to 1.5 m/s
# without a fall, tracked and clean, all three case B pushes survived and recovered within 3 s).
add_test(NAME tune_search_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/tune/search_gains.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/smoke --candidates 1 --seeds 1 --jobs 1
          --center ${PROJECT_SOURCE_DIR}/tools/tune/default_center.json --min-score 1.95)
set_tests_properties(tune_search_smoke PROPERTIES LABELS "tools;closed_loop" TIMEOUT 300)

# The hill climb around it (tools/tune/hill_climb.py): one round of two candidates from the shipped
# defaults keeps at least their score (the centre is a round's candidate 0).
add_test(NAME tune_hill_climb_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/tune/hill_climb.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/climb_smoke --rounds 1 --candidates 2 --require-no-fall
          --center ${PROJECT_SOURCE_DIR}/tools/tune/default_center.json --min-score 1.95
          -- --seeds 1 --jobs 1)
set_tests_properties(tune_hill_climb_smoke PROPERTIES LABELS "tools;closed_loop" TIMEOUT 300)

# The gait-quality score and a narrowed range (issue 16's re-search): the shipped defaults on the
# two cases score 2.25 on seed 1 without --gait-score and 2.58 with it (the shuffle's 5-8 mm swing
# apex and 3.1-3.6 kN peaks earn 0.33-0.41 of each run's gait point), so above 2.4 only if the
# report's gait block is read and scored; --range clamps nothing here (the defaults are inside it).
add_test(NAME tune_search_gait_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/tune/search_gains.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/gait_smoke --candidates 1 --seeds 1 --jobs 1 --suite cases
          --gait-score --range swing_friction_compensation=0,0.5
          --center ${PROJECT_SOURCE_DIR}/tools/tune/default_center.json --min-score 2.4)
set_tests_properties(tune_search_gait_smoke PROPERTIES LABELS "tools;closed_loop" TIMEOUT 300)

# The turn's score (kind "heading", suite turn): the speed along and across the base's own heading
# over the last 3 s of the 0.8 rad/s turn at 1.5 m/s. The shipped defaults score 1.894 on seed 1
# (1.512 m/s along, -0.030 across); tools/tune/flow_damped_center.json, which follows the
# commanded path with its body 0.1 rad behind the heading, 1.331 (0.200 m/s across); a score
# taken in the world frame, where the heading turns through 2.4 rad in those 3 s, would be near 1.
add_test(NAME tune_search_turn_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/tune/search_gains.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/turn_smoke --candidates 1 --seeds 1 --jobs 1 --suite turn
          --center ${PROJECT_SOURCE_DIR}/tools/tune/default_center.json --min-score 1.85)
set_tests_properties(tune_search_turn_smoke PROPERTIES LABELS "tools;closed_loop" TIMEOUT 300)

# --require-tracking: the shipped defaults track every walk of the regression suite to its final
# command (score 2.0 on seed 1), so a share above 1 must cost them exactly the 0.5 penalty (rank
# 1.500, below --min-score: the exit message is the pass condition).
add_test(NAME tune_hill_climb_tracking_smoke
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/tune/hill_climb.py --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/climb_tracking_smoke --rounds 1 --candidates 1 --require-tracking 1.01
          --center ${PROJECT_SOURCE_DIR}/tools/tune/default_center.json --min-score 1.95
          -- --seeds 1 --jobs 1)
set_tests_properties(tune_hill_climb_tracking_smoke PROPERTIES LABELS "tools;closed_loop" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "best rank 1\\.500 below --min-score 1\\.95")
