# rollbench_report: the test protocol PDF (QtGui: QPdfWriter, QPainter), its signature and
# verification (poppler-qt6 + NSS), page previews. No QtWidgets. See README.md.
pkg_check_modules(POPPLER_QT6 REQUIRED IMPORTED_TARGET poppler-qt6)
add_library(rollbench_report STATIC
  certificate_store.cpp
  evidence_check.cpp
  nss_tools.cpp
  pdf_layout.cpp
  pending_file.cpp
  plot_painter.cpp
  preview.cpp
  protocol_content.cpp
  protocol_imo.cpp
  protocol_opinion.cpp
  protocol_issue.cpp
  protocol_pdf.cpp
  protocol_records.cpp
  protocol_rest.cpp
  protocol_results.cpp
  protocol_texts.cpp
  session_signature.cpp
  sign_verify.cpp
)
target_link_libraries(rollbench_report PUBLIC rollbench_session Qt6::Gui PRIVATE PkgConfig::POPPLER_QT6 rollbench_version)
rollbench_apply_warnings(rollbench_report)
