# rollbench_io: import of records from text files. Plain C++20 and POSIX (mmap); no Qt.
add_library(rollbench_io STATIC
  column_text.cpp
  csv_reader.cpp
  file_text.cpp
  iso_time.cpp
)
target_link_libraries(rollbench_io PUBLIC rollbench_dsp)
rollbench_apply_warnings(rollbench_io)
