# Tests of hardware/: parsers on real data, drivers and emulator over pseudo-terminals, recorder.
set(CMAKE_AUTOMOC ON)
rollbench_add_test(hw_frames SOURCES tst_frames.cpp LIBS rollbench_hardware)
rollbench_add_test(hw_hrm SOURCES tst_hrm.cpp LIBS rollbench_hardware)
rollbench_add_test(hw_pty_link SOURCES tst_pty_link.cpp pty_support.h LIBS rollbench_hardware TIMEOUT 120)
rollbench_add_test(hw_recorder SOURCES tst_recorder.cpp pty_support.h LIBS rollbench_hardware TIMEOUT 120)
rollbench_add_test(hw_stand_safety SOURCES tst_stand_safety.cpp pty_support.h LIBS rollbench_hardware TIMEOUT 180)
