# core: the method and everything without a GUI. See README.md for what each target may use.
add_subdirectory(archive)
add_subdirectory(dsp)
add_subdirectory(io)
add_subdirectory(json)
add_subdirectory(program)
add_subdirectory(report)
add_subdirectory(session)
add_subdirectory(version)
