# The segment editor's logic (editor/): effects on synthetic shapes with known answers, the
# masking rule, undo/redo, the worker-thread runner; and fivrs-cli edit end to end on real data.
fivrs_add_test(test_editor_effects SOURCES EditorFixtures.h test_editor_effects.cpp LIBS fivrs_editor)
fivrs_add_test(test_editor_morphology SOURCES EditorFixtures.h test_editor_morphology.cpp LIBS fivrs_editor)
fivrs_add_test(test_editor_history SOURCES EditorFixtures.h test_editor_history.cpp LIBS fivrs_editor)
# fivrs-cli edit as a process (the built binary), reading back with loadDataSource.
fivrs_add_test(test_cli_edit SOURCES test_cli_edit.cpp LIBS fivrs_editor fivrs_io Qt6::Core)
target_compile_definitions(test_cli_edit PRIVATE FIVRS_CLI_BIN="$<TARGET_FILE:fivrs-cli>")
add_dependencies(test_cli_edit fivrs-cli)
