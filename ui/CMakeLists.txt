# rollbench_ui: Qt Widgets — the test wizard, plots, the main window and the QA session browser.
# Links the layers below; nothing below links Qt Widgets. See README.md.
set(CMAKE_AUTOMOC ON)

add_library(rollbench_ui STATIC
  plots/replot_throttle.cpp
  plots/plot_view.cpp
  plots/plot_tools.cpp
  plots/transfer_view.cpp
  plots/spectrum_plot.cpp
  plots/strip_chart.cpp
  plots/linearity_chart.cpp
  plots/allan_plot.cpp
  plots/qa_summary_chart.cpp
  plots/live_analyzer.cpp
  common/app_settings.cpp
  common/language.cpp
  common/retranslate.cpp
  common/sort_arrows.cpp
  common/settings_form.cpp
  common/user_message.cpp
  common/verdict_banner.cpp
  wizard/wizard_page.cpp
  wizard/run_controller.cpp
  wizard/connection_check.cpp
  wizard/setup_page.cpp
  wizard/setup_page_devices.cpp
  wizard/conditions_page.cpp
  wizard/conditions_page_show.cpp
  wizard/conditions_page_lever.cpp
  wizard/imo_profile_page.cpp
  wizard/program_page.cpp
  wizard/program_page_view.cpp
  wizard/program_page_trial.cpp
  wizard/stand_limits_box.cpp
  wizard/rest_page.cpp
  wizard/rest_page_run.cpp
  wizard/linearity_page.cpp
  wizard/linearity_page_run.cpp
  wizard/recording_page.cpp
  wizard/recording_page_run.cpp
  wizard/results_page.cpp
  wizard/results_page_show.cpp
  wizard/results_page_imo.cpp
  wizard/results_page_prediction.cpp
  wizard/protocol_page.cpp
  wizard/protocol_page_preview.cpp
  wizard/test_wizard.cpp
  browser/session_table_model.cpp
  browser/session_view.cpp
  browser/session_view_actions.cpp
  browser/session_browser.cpp
  browser/session_browser_actions.cpp
  browser/session_browser_archive.cpp
  browser/session_browser_verify.cpp
  browser/archive_panel.cpp
  browser/archive_settings.cpp
  browser/archive_source.cpp
  browser/archive_table_model.cpp
  browser/archive_trend_chart.cpp
  main/lab_settings_dialog.cpp
  main/device_settings_dialog.cpp
  main/main_window.cpp
  main/main_window_menus.cpp
)
target_include_directories(rollbench_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rollbench_ui PUBLIC
  rollbench_archive rollbench_report rollbench_hardware rollbench_session rollbench_program
  rollbench_dsp rollbench_io rollbench_json rollbench_version
  Qt6::Widgets Qt6::Charts Qt6::PrintSupport Qt6::Svg Qt6::Concurrent
  QCustomPlotQt6::QCustomPlotQt6)
rollbench_apply_warnings(rollbench_ui)

# The application icon, compiled into the library (resource /icons); the translations below.
qt_add_resources(rollbench_ui rollbench_icons
  PREFIX /icons
  BASE ${PROJECT_SOURCE_DIR}/resources/icons
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/rollbench.svg)
# lupdate reads the layers below too: the GUI shows the recorder's fault reasons and health messages
# (tr() in hardware) and core's QCoreApplication::translate texts, so their contexts go into the same
# .ts files. Only the scan is shared; nothing below ui links Qt Widgets.
function(rollbench_translatable_sources out_var)
  set(result "")
  foreach(target IN LISTS ARGN)
    get_target_property(dir ${target} SOURCE_DIR)
    get_target_property(sources ${target} SOURCES)
    foreach(source IN LISTS sources)
      if(source MATCHES "\\.(cpp|h)$" AND NOT source MATCHES "^\\$<")
        get_filename_component(path "${source}" ABSOLUTE BASE_DIR "${dir}")
        list(APPEND result "${path}")
      endif()
    endforeach()
  endforeach()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()
rollbench_translatable_sources(rollbench_lupdate_sources
  rollbench_ui rollbench_hardware rollbench_archive rollbench_report rollbench_session
  rollbench_program rollbench_dsp rollbench_io rollbench_json rollbench_noise)
# Compiled into rollbench_report (resource /i18n), which every executable links: the protocol is
# translated in its own language (core/report/protocol_texts.cpp), also from the command line.
qt_add_translations(rollbench_report
  TS_FILES
    ${PROJECT_SOURCE_DIR}/resources/translations/rollbench_en.ts
    ${PROJECT_SOURCE_DIR}/resources/translations/rollbench_ru.ts
  SOURCES ${rollbench_lupdate_sources}
  # lupdate finds the classes' namespaces (the contexts, rb::ui::SetupPage) in the layers' headers.
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/hardware
    ${PROJECT_SOURCE_DIR}/core
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -locations relative -no-obsolete)
# Also installed as files, for the package and for translators' checks (the GUI uses the embedded copy).
# (qt_add_translations writes the .qm files beside this folder's build, named after the .ts files.)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rollbench_en.qm ${CMAKE_CURRENT_BINARY_DIR}/rollbench_ru.qm
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rollbench/translations)
