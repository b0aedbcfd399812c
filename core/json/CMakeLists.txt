# rollbench_json: results as JSON (QtCore only), shared by the CLI, sessions and the GUI.
add_library(rollbench_json STATIC
  analysis_json.cpp
)
target_link_libraries(rollbench_json PUBLIC rollbench_dsp Qt6::Core)
rollbench_apply_warnings(rollbench_json)
