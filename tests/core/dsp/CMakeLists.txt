foreach(unit correlation spectrum statistics resample dynamic_error real_data)
  rollbench_add_test(${unit} SOURCES tst_${unit}.cpp LIBS rollbench_dsp rollbench_io)
endforeach()
rollbench_add_test(csv_reader SOURCES tst_csv_reader.cpp LIBS rollbench_io)
