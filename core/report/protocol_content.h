#pragma once
// Private to core/report: the protocol as structured content (sections of paragraphs, fields,
// tables and plots), made from a session before anything is drawn.
#include <QString>
#include <QStringList>
#include <optional>
#include <utility>
#include <vector>

#include "dsp/series.h"
#include "report/evidence.h"
#include "report/protocol.h"
#include "report/protocol_texts.h"

namespace rb::report {

struct PlotSeries {
  QString name;
  std::vector<double> x, y;
  bool stems = false;  // discrete lines (program harmonics) instead of a curve
};

struct PlotSpec {
  QString title, xLabel, yLabel;
  bool logY = false;
  std::vector<PlotSeries> series;
  std::optional<dsp::Band> band;  // shaded: the working band
  bool logX = false;              // decades of frequency (a PSD); x <= 0 is not drawn
};

struct TableSpec {
  QStringList headers;
  std::vector<QStringList> rows;
};

struct Block {
  enum class Kind { Paragraph, Emphasis, Fields, Table, Plot };
  Kind kind = Kind::Paragraph;
  QString text;
  std::vector<std::pair<QString, QString>> fields;
  TableSpec table;
  PlotSpec plot;
};

struct Section {
  QString heading;
  std::vector<Block> blocks;
};

struct ProtocolContent {
  QString protocolId, title, labName;
  ProtocolRecords records;  // technical records (protocol_records.h), also in the PDF's XMP
  std::vector<Section> sections;
  QStringList deviations;
  QString conformity;
};

Block paragraph(const QString& text);
Block emphasis(const QString& text);
Block fields(std::vector<std::pair<QString, QString>> rows);

ProtocolContent buildContent(const session::SessionReader& session, const ProtocolOptions& options,
                             const ProtocolTexts& texts);
// The subsection "Sensor noise at rest" (protocol_rest.cpp) when the session holds a rest run's
// noise analysis; dynamicResult: the dynamic analysis whose budget may carry its drift.
void addRestNoise(const session::SessionReader& session, const ProtocolTexts& t, Section& sec,
                  const QJsonObject* dynamicResult);
// The results section (7.8.2.1 m) with its tables and plots; adds deviations it finds.
Section buildResults(const session::SessionReader& session, const ProtocolTexts& t,
                     QStringList& deviations, QString& conformity, QString& conformityText);

}  // namespace rb::report
