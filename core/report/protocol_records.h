#pragma once
// Private to core/report: the protocol's technical records (ISO/IEC 17025 7.5) — the session, its
// file and the content digest of the data the protocol was computed from — as a section, and as
// XMP metadata of the PDF that readProtocolRecords() (evidence.h) reads back.
#include <QByteArray>

#include "report/evidence.h"
#include "report/protocol.h"
#include "report/protocol_content.h"

namespace rb::report {

// The records of the session as it is now: its digest recomputed through its newest analysis.
ProtocolRecords technicalRecords(const session::SessionReader& session, const QString& protocolId);
Section recordsSection(const ProtocolRecords& records, const session::SessionReader& session,
                       Language language);
QByteArray recordsXmp(const ProtocolRecords& records, const QString& title);

}  // namespace rb::report
