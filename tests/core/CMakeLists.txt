# Tests of core/: each links only the target it tests.
add_subdirectory(dsp)
