# rollbench_json: results as JSON (QtCore only), shared by the CLI, sessions and the GUI.
add_library(rollbench_json STATIC
  analysis_json.cpp
  json_fields.cpp
  json_text.cpp
  imo_profile_json.cpp
  linearity_json.cpp
  noise_json.cpp
  program_json.cpp
  uncertainty_json.cpp
)
target_link_libraries(rollbench_json PUBLIC rollbench_dsp Qt6::Core)
target_link_libraries(rollbench_json PUBLIC rollbench_program rollbench_noise)
rollbench_apply_warnings(rollbench_json)
