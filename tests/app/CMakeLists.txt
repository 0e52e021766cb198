inkrig_add_test(app cli COST 150 SOURCES tst_cli.cpp LIBS Qt6::Gui)
target_compile_definitions(tst_app_cli PRIVATE INKRIG_CLI_PATH="$<TARGET_FILE:inkrig>")
add_dependencies(tst_app_cli inkrig)
