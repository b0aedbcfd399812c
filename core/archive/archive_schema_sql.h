#pragma once
// The SQL of each schema version (archive_schema_v*.cpp), applied in order by initArchive().
namespace rb::archive {

extern const char* const kEvidenceTables[7];  // the tables whose rows never change
const char* schemaV1();

}  // namespace rb::archive
