softgrasp_add_test(test_cli quality_command_test.cpp contact_command_test.cpp staged_files_test.cpp
                   reproduce_command_test.cpp graspit_scene_test.cpp)
target_link_libraries(test_cli PRIVATE softgrasp_cli)
# The real executable, end to end.
add_test(NAME cli.version COMMAND softgrasp_app --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "softgrasp [0-9]+\\.[0-9]+")
add_test(NAME cli.example_cube COMMAND softgrasp_app quality --json
         ${PROJECT_SOURCE_DIR}/examples/cube_two_soft_fingers.json)
set_tests_properties(cli.example_cube PROPERTIES PASS_REGULAR_EXPRESSION "\"epsilon_l1\": 0\\.046")
# an output that cannot be written (a full disk) is an error, not exit 0 (issue 17 item 5)
add_test(NAME cli.full_disk
         COMMAND sh -c "$<TARGET_FILE:softgrasp_app> quality ${PROJECT_SOURCE_DIR}/examples/cube_two_soft_fingers.json 2>&1 >/dev/full; echo exit=$?")
set_tests_properties(cli.full_disk PROPERTIES PASS_REGULAR_EXPRESSION
                     "softgrasp: cannot write to standard output \\(No space left on device\\)\nexit=2")
add_test(NAME cli.bad_mu COMMAND softgrasp_app quality ${PROJECT_SOURCE_DIR}/tests/cli/data/bad_mu.json)
set_tests_properties(cli.bad_mu PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.contact_not_converged
         COMMAND softgrasp_app contact --force 0.05 --resolution 0.0005 --max-iterations 1)
set_tests_properties(cli.contact_not_converged PROPERTIES WILL_FAIL TRUE)
# The GraspIt! DLR-hand example as shipped: it names the shared files relative to itself
# (examples/../../shared), so it runs only where they are there (graspit_scene_test.cpp runs it
# against SOFTGRASP_SHARED_DIR wherever that is).
if(EXISTS ${SOFTGRASP_SHARED_DIR}/graspit-models
   AND EXISTS ${PROJECT_SOURCE_DIR}/../shared/graspit-models)
  add_test(NAME cli.graspit_dlr_scene COMMAND softgrasp_app grasp --json --quiet
           ${PROJECT_SOURCE_DIR}/examples/graspit_dlr_cube.json)
  set_tests_properties(cli.graspit_dlr_scene PROPERTIES PASS_REGULAR_EXPRESSION
                       "\"model\": \"finite_area\",[^}]*\"force_closure\": true")
endif()
# `softgrasp contact --surface` (curved rigid bodies) and surface-file fingers meshed by gmsh.
softgrasp_add_test(test_cli_contact_surface contact_surface_test.cpp)
target_link_libraries(test_cli_contact_surface PRIVATE softgrasp_cli)
# `softgrasp contact --surface sphere:R --material neo-hookean` (curved bodies in the Newton
# solver) and `--fixed-plane` for surface-file fingers (issue 3 items 4, 7).
softgrasp_add_test(test_cli_contact_newton_surface contact_newton_surface_test.cpp)
target_link_libraries(test_cli_contact_newton_surface PRIVATE softgrasp_cli)
# `softgrasp contact --contact-method smoothed --surface sphere:R|cylinder:R` (issue 3 item 4).
softgrasp_add_test(test_cli_contact_smoothed_surface contact_smoothed_surface_test.cpp)
target_link_libraries(test_cli_contact_smoothed_surface PRIVATE softgrasp_cli)
# `softgrasp contact --approach D` with the Newton solver and curved bodies (issue 3 item 4).
softgrasp_add_test(test_cli_contact_approach contact_approach_test.cpp)
target_link_libraries(test_cli_contact_approach PRIVATE softgrasp_cli)
# `softgrasp contact --coupled-friction` through the Newton solver (neo-Hookean, ANP; issue 3).
softgrasp_add_test(test_cli_contact_coupled contact_coupled_newton_test.cpp)
target_link_libraries(test_cli_contact_coupled PRIVATE softgrasp_cli)
# `softgrasp contact --coupled-friction --surface sphere:R|cylinder:R` (Newton, issue 3 item 4).
softgrasp_add_test(test_cli_contact_coupled_surface contact_coupled_surface_test.cpp)
target_link_libraries(test_cli_contact_coupled_surface PRIVATE softgrasp_cli)
# `softgrasp thumb`: the human fingerpad data reader and option errors (issue 7).
softgrasp_add_test(test_cli_thumb thumb_command_test.cpp)
target_link_libraries(test_cli_thumb PRIVATE softgrasp_cli)
# `softgrasp thumb --skin-modulus/--skin-nu/--skin-thickness`: tissue layers end to end (issue 7).
softgrasp_add_test(test_cli_thumb_layers thumb_layers_test.cpp)
target_link_libraries(test_cli_thumb_layers PRIVATE softgrasp_cli)
# The README's main job exactly as scripts/run.sh runs it, from a fresh empty working directory
# (a fresh clone has no out/; issue 16): exit 0, the report and figures written.
find_program(SOFTGRASP_MAIN_JOB_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME cli.main_job
         COMMAND ${SOFTGRASP_MAIN_JOB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/main_job_test.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:softgrasp_app>)
set_tests_properties(cli.main_job PROPERTIES TIMEOUT 900)
