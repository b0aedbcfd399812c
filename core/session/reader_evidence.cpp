// SessionReader: the content digest, stored and recomputed (content_digest.h).
#include <QJsonDocument>

#include "session/content_digest.h"
#include "session/reader_state.h"

namespace rb::session {
namespace {

ContentDigest storedDigest(const std::vector<AuditEntry>& audit) {
  for (auto it = audit.rbegin(); it != audit.rend(); ++it)
    if (it->action == QLatin1String("session.close"))
      return ContentDigest::fromJson(QJsonDocument::fromJson(it->detail.toUtf8()).object());
  return {};
}

}  // namespace

QString SessionReader::contentDigest() const {
  return storedDigest(audit()).sha256;
}

qint64 SessionReader::contentDigestAnalysesThrough() const {
  return storedDigest(audit()).analysesThrough;
}

QString SessionReader::recomputeContentDigest() const {
  return computeContentDigest(d_->db()).sha256;
}

QString SessionReader::recomputeContentDigest(qint64 throughAnalysis) const {
  return computeContentDigest(d_->db(), throughAnalysis).sha256;
}

}  // namespace rb::session
