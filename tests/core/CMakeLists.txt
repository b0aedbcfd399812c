# Tests of core/: each links only the target it tests.
add_subdirectory(archive)
add_subdirectory(dsp)
add_subdirectory(noise)
add_subdirectory(program)
add_subdirectory(session)
add_subdirectory(report)
add_subdirectory(json)
