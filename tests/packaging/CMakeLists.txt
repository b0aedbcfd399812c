# The Debian package as a lab gets it: Depends, contents, and rollbench-cli from a scratch root.
add_test(NAME package_contents
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package_contents PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
