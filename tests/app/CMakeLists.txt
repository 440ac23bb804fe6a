# app tests: configuration, sessions and training (lab), and the command line end to end.
rlpr_test(lab_tests SOURCES agreement_test.cpp config_test.cpp grid_world_test.cpp session_test.cpp transfer_test.cpp DEPS lab)
# Experiment statistics, verdicts and reports.
rlpr_test(lab_experiment_tests SOURCES stats_test.cpp report_test.cpp DEPS lab)
rlpr_test(lab_learning_tests SOURCES learning_test.cpp DEPS lab LABELS slow)
rlpr_test(cli_tests SOURCES cli_test.cpp grid_cli_test.cpp DEPS lab LABELS cli)
add_dependencies(cli_tests rlpr-lab)
target_compile_definitions(cli_tests PRIVATE RLPR_CLI="$<TARGET_FILE:rlpr-lab>")
add_subdirectory(gui)
add_subdirectory(views)
rlpr_test(experiment_tests SOURCES experiment_spec_test.cpp experiment_cell_test.cpp DEPS lab)
rlpr_test(experiment_runner_tests SOURCES experiment_runner_test.cpp DEPS lab LABELS cli)
add_dependencies(experiment_runner_tests rlpr-lab)
target_compile_definitions(experiment_runner_tests PRIVATE RLPR_CLI="$<TARGET_FILE:rlpr-lab>")
