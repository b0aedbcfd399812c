# rollbench_session: the .rbsession SQLite store (QtCore + QtSql only). See README.md.
add_library(rollbench_session STATIC
  audit_chain.cpp
  chunk_codec.cpp
  chunk_scan.cpp
  content_digest.cpp
  file_seal.cpp
  imo_session.cpp
  integrity.cpp
  live_lock.cpp
  metadata_store.cpp
  schema.cpp
  session_import.cpp
  session_prediction.cpp
  reader_evidence.cpp
  reader_records.cpp
  session_compare.cpp
  session_reader.cpp
  session_review.cpp
  session_types.cpp
  session_verdict.cpp
  sha256.cpp
  session_writer.cpp
  sql_util.cpp
  writer_close.cpp
  writer_records.cpp
  writer_state.cpp
)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(rollbench_session PUBLIC rollbench_dsp rollbench_json Qt6::Core Qt6::Sql
  PRIVATE rollbench_version ZLIB::ZLIB OpenSSL::Crypto)
rollbench_apply_warnings(rollbench_session)
