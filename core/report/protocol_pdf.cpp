// renderProtocol: the protocol content drawn onto A4 pages with QPdfWriter.
#include <QBuffer>
#include <QPdfWriter>

#include "report/pdf_layout.h"
#include "report/plot_painter.h"
#include "report/protocol.h"
#include "report/protocol_content.h"
#include "report/protocol_records.h"

namespace rb::report {
namespace {

void addText(PdfComposer& c, const QString& text, const QFont& font, bool keepWithNext = false,
             double spaceAfter = 1.2) {
  const double h = c.textHeight(text, font, c.contentWidth()) + c.mm(spaceAfter);
  c.add(
      h,
      [text, font](QPainter& p, const QRectF& r) {
        p.setFont(font);
        p.setPen(Qt::black);
        p.drawText(r, Qt::TextWordWrap, text);
      },
      keepWithNext);
}

void addFields(PdfComposer& c, const std::vector<std::pair<QString, QString>>& rows) {
  const QFont label = c.font(8.5, true), value = c.font(8.5);
  const double split = c.contentWidth() * 0.36, gap = c.mm(2);
  for (const auto& [key, text] : rows) {
    const double h = std::max(c.textHeight(key, label, split - gap),
                              c.textHeight(text, value, c.contentWidth() - split)) +
                     c.mm(0.8);
    c.add(h, [=](QPainter& p, const QRectF& r) {
      p.setPen(Qt::black);
      p.setFont(label);
      p.drawText(QRectF(r.left(), r.top(), split - gap, r.height()), Qt::TextWordWrap, key);
      p.setFont(value);
      p.drawText(QRectF(r.left() + split, r.top(), r.width() - split, r.height()), Qt::TextWordWrap,
                 text);
    });
  }
  c.add(c.mm(1.5), [](QPainter&, const QRectF&) {});
}

void addRow(PdfComposer& c, const QStringList& cells, bool header) {
  const QFont font = c.font(8, header);
  const double h = c.textHeight(QStringLiteral("Ag"), font, c.contentWidth()) + c.mm(1.2);
  c.add(
      h,
      [=](QPainter& p, const QRectF& r) {
        const double w = r.width() / std::max<qsizetype>(1, cells.size());
        p.setFont(font);
        p.setPen(QPen(QColor(150, 150, 150), 0));
        p.drawLine(r.bottomLeft(), r.bottomRight());
        p.setPen(Qt::black);
        for (qsizetype i = 0; i < cells.size(); ++i)
          p.drawText(QRectF(r.left() + i * w, r.top(), w, r.height()), Qt::AlignCenter, cells[i]);
      },
      header);
}

void addBlock(PdfComposer& c, const Block& b) {
  switch (b.kind) {
    case Block::Kind::Paragraph:
      return addText(c, b.text, c.font(8.5));
    case Block::Kind::Emphasis:
      return addText(c, b.text, c.font(9, true), false, 1.5);
    case Block::Kind::Fields:
      return addFields(c, b.fields);
    case Block::Kind::Table:
      addRow(c, b.table.headers, true);
      for (const auto& row : b.table.rows) addRow(c, row, false);
      return c.add(c.mm(2), [](QPainter&, const QRectF&) {});
    case Block::Kind::Plot: {
      const double dpm = c.mm(1);
      return c.add(c.mm(72), [plot = b.plot, dpm](QPainter& p, const QRectF& r) {
        paintPlot(p, r, plot, dpm);
      });
    }
  }
}

void addContent(PdfComposer& c, const ProtocolContent& content, const ProtocolTexts& t) {
  addText(c, content.title, c.font(14, true), false, 2);
  addText(c, QStringLiteral("%1 %2").arg(t.protocolNo, content.protocolId) + "  (7.8.2.1 a, d)",
          c.font(11, true), false, 3);
  for (const auto& section : content.sections) {
    if (!section.heading.isEmpty()) addText(c, section.heading, c.font(10.5, true), true, 1.5);
    for (const auto& block : section.blocks) addBlock(c, block);
  }
  addText(c, QStringLiteral("\u2014 %1 %2 \u2014").arg(t.endOfReport, content.protocolId),
          c.font(10, true), false, 0);
}

PdfComposer::Frame frame(const ProtocolContent& content, const ProtocolTexts& t, double dpm) {
  return [=](QPainter& p, const QRectF& page, int index, int count) {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(7.5);
    f.setStyleStrategy(QFont::PreferNoShaping);
    p.setFont(f);
    p.setPen(Qt::black);
    const QRectF head(page.left() + 20 * dpm, 10 * dpm, page.width() - 38 * dpm, 6 * dpm);
    p.drawText(head, Qt::AlignLeft | Qt::AlignVCenter, content.labName);
    p.drawText(head, Qt::AlignRight | Qt::AlignVCenter,
               QStringLiteral("%1 %2").arg(t.protocolNo, content.protocolId));
    p.setPen(QPen(Qt::gray, 0.2 * dpm));
    p.drawLine(head.bottomLeft(), head.bottomRight());
    const QRectF foot(head.left(), page.bottom() - 14 * dpm, head.width(), 6 * dpm);
    p.drawLine(foot.topLeft(), foot.topRight());
    p.setPen(Qt::black);
    p.drawText(foot, Qt::AlignLeft | Qt::AlignVCenter,
               QStringLiteral("%1 %2").arg(t.protocolNo, content.protocolId));
    p.drawText(foot, Qt::AlignRight | Qt::AlignVCenter, t.pageOf.arg(index + 1).arg(count));
  };
}

}  // namespace

QString nextProtocolId(const session::SessionReader& session) {
  const QString prefix = session.metadata().sessionId.left(8).toUpper();
  return QStringLiteral("RB-%1-P%2").arg(prefix).arg(session.protocols().size() + 1);
}

ProtocolDocument renderProtocol(const session::SessionReader& session,
                                const ProtocolOptions& options) {
  ProtocolOptions o = options;
  if (o.protocolId.isEmpty()) o.protocolId = nextProtocolId(session);
  if (!o.issued.isValid()) o.issued = QDateTime::currentDateTimeUtc();
  const ProtocolTexts& t = protocolTexts(o.language);
  const ProtocolContent content = buildContent(session, o, t);
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  int pages = 0;
  {
    QPdfWriter writer(&buffer);
    writer.setTitle(QStringLiteral("%1 %2").arg(t.protocolNo, o.protocolId));
    writer.setCreator(QStringLiteral("RollBench"));
    writer.setDocumentXmpMetadata(recordsXmp(content.records, writer.title()));
    PdfComposer composer(writer);
    addContent(composer, content, t);
    QPainter painter(&writer);
    pages = composer.paint(painter, frame(content, t, composer.mm(1)));
    painter.end();
  }
  return {o.protocolId, buffer.data(), pages, content.deviations, content.conformity};
}

}  // namespace rb::report
