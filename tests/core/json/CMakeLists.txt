# Tests of core/json.
rollbench_add_test(json_text SOURCES tst_json_text.cpp LIBS rollbench_json)
