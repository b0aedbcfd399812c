# Packaging: install rules for desktop integration and docs, and CPack's Debian package.
# `cpack -G DEB` in the build folder makes rollbench_<version>_amd64.deb.

install(FILES rollbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES io.github.rollbench.RollBench.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rollbench.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES rollbench-cli.1 rollbench.1 rollbench-devsim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES serial-access.md 60-rollbench-serial.rules.example ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/rollbench)

# The real ship-roll record the demo uses, with its provenance.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rollbench/data)

set(CPACK_PACKAGE_NAME "rollbench")
set(CPACK_PACKAGE_VENDOR "RollBench")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Dynamic error of navigation sensors under ship motion")
set(CPACK_PACKAGE_DESCRIPTION
    "RollBench drives a roll stand with the spectrum of a real ship's roll, records the stand's\n"
    "reference angle and a sensor's output on one clock, and reports the sensor's error\n"
    "correlation function, error PSD and RMS with its confidence interval in a signed test\n"
    "protocol (Gryazin & Belova 2023).")
set(CPACK_PACKAGE_CONTACT "RollBench maintainers <rollbench@localhost>")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "amd64")
# Explicit runtime dependencies (Debian 12 package names).
string(JOIN ", " CPACK_DEBIAN_PACKAGE_DEPENDS
  "libqt6core6 (>= 6.4)" "libqt6gui6 (>= 6.4)" "libqt6widgets6 (>= 6.4)" "libqt6sql6 (>= 6.4)"
  "libqt6sql6-sqlite (>= 6.4)" "libqt6serialport6 (>= 6.4)" "libqt6charts6 (>= 6.4)"
  "libqt6printsupport6 (>= 6.4)" "libqt6svg6 (>= 6.4)" "libqt6concurrent6 (>= 6.4)"
  "qt6-qpa-plugins" "libqcustomplot2.1-qt6" "libfftw3-double3" "libpoppler-qt6-3 (>= 22.12)"
  "libnss3-tools" "openssl" "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "poppler-utils")
include(CPack)
