# GUI tests (offscreen): plots, wizard pages, the wizard end to end on simulators, abort, browser.
set(CMAKE_AUTOMOC ON)
rollbench_add_test(ui_plots SOURCES tst_plots.cpp LIBS rollbench_ui)
rollbench_add_test(ui_device_settings SOURCES tst_device_settings.cpp ui_test_support.h
  LIBS rollbench_ui)
rollbench_add_test(ui_wizard_pages SOURCES tst_wizard_pages.cpp ui_test_support.h LIBS rollbench_ui)
rollbench_add_test(ui_recording_abort SOURCES tst_recording_abort.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
rollbench_add_test(ui_run_alarms SOURCES tst_run_alarms.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
rollbench_add_test(ui_verdict_banner SOURCES tst_verdict_banner.cpp ui_test_support.h
  LIBS rollbench_ui)
rollbench_add_test(ui_session_view_open SOURCES tst_session_view_open.cpp ui_test_support.h
  LIBS rollbench_ui)
rollbench_add_test(ui_linearity_stage SOURCES tst_linearity_stage.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
# The sensor-at-rest step (issue 15): recorded, analysed, stored; skip; stop.
rollbench_add_test(ui_rest_step SOURCES tst_rest_step.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
rollbench_add_test(ui_export SOURCES tst_export.cpp ui_test_support.h LIBS rollbench_ui)
rollbench_add_test(ui_user_messages SOURCES tst_user_messages.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
rollbench_add_test(ui_session_browser SOURCES tst_session_browser.cpp ui_test_support.h
  LIBS rollbench_ui)
rollbench_add_test(ui_test_lifecycle SOURCES tst_test_lifecycle.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
# Every page, the main window and the browser fit 1024 x 700 in English and Russian.
rollbench_add_test(ui_layout_fit SOURCES tst_layout_fit.cpp ui_test_support.h LIBS rollbench_ui)
# A language switch retranslates in place: typed values, the page and a live run are kept.
rollbench_add_test(ui_language_switch SOURCES tst_language_switch.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
# rollbench_ru.ts complete (no unfinished/empty message, same %N and & as the source); the
# embedded .qm translates ui, hardware and core strings ...
rollbench_add_test(ui_translations SOURCES tst_translations.cpp LIBS rollbench_ui)
# ... and current: lupdate over the same sources (the project ui/CMakeLists.txt gives it) on a copy
# finds no message the .ts lacks.
target_compile_definitions(tst_ui_translations PRIVATE
  ROLLBENCH_CMAKE="${CMAKE_COMMAND}"
  ROLLBENCH_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  ROLLBENCH_LUPDATE_SCRIPT="${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake"
  ROLLBENCH_LUPDATE_PROJECT="${PROJECT_BINARY_DIR}/ui/.lupdate/rollbench_report_project.cmake")
rollbench_add_test(ui_wizard_settings SOURCES tst_wizard_settings.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
# The results page's prediction in service on a stored session (issue 15).
rollbench_add_test(ui_results_prediction SOURCES tst_results_prediction.cpp ui_test_support.h
  LIBS rollbench_ui)
rollbench_add_test(wizard_end_to_end SOURCES tst_wizard_end_to_end.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 900)
# The wizard with the imo-msc363 test type, shortened, on the simulators (issue 17).
rollbench_add_test(wizard_imo SOURCES tst_wizard_imo.cpp ui_test_support.h
  LIBS rollbench_ui TIMEOUT 600)
# The whole-test runs drive the simulators at 20-40x real time, where a host stall of 25 ms is a
# second of device time: never two of them at once (tests/app: demo, demo_imo).
set_tests_properties(wizard_end_to_end wizard_imo PROPERTIES RESOURCE_LOCK simulators_at_speed)

# Not a test: screenshots of every wizard page for docs/user-guide.md (scripts/screenshots.sh).
add_executable(rollbench_ui_tour ui_tour.cpp ui_test_support.h)
target_link_libraries(rollbench_ui_tour PRIVATE rollbench_ui Qt6::Test)
target_compile_definitions(rollbench_ui_tour PRIVATE ROLLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rollbench_apply_warnings(rollbench_ui_tour)

# Not a test: the measured run of the GUI's frame times and memory (scripts/measure_gui.sh).
add_executable(rollbench_ui_measure ui_measure.cpp ui_test_support.h)
target_link_libraries(rollbench_ui_measure PRIVATE rollbench_ui Qt6::Test)
target_compile_definitions(rollbench_ui_measure PRIVATE ROLLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rollbench_apply_warnings(rollbench_ui_measure)

# The browser's archive source against a real PostgreSQL server the test starts.
rollbench_add_test(ui_archive_browser SOURCES tst_archive_browser.cpp ui_test_support.h
  LIBS rollbench_ui rollbench_archive TIMEOUT 600)
target_include_directories(tst_ui_archive_browser PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
