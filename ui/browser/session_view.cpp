#include "browser/session_view.h"

#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include "common/background.h"
#include "common/retranslate.h"
#include "dsp/memory_policy.h"
#include "plots/plot_tools.h"
#include "report/signing.h"
#include "session/session_review.h"

namespace rb::ui {

struct SessionView::Loaded {
  session::SessionMetadata metadata;
  std::vector<session::RunInfo> runs;
  std::optional<session::AnalysisRecord> dynamic, linearity;
  std::vector<Revision> revisions;  // of the dynamic run, oldest first
  session::IntegrityReport integrity;
  std::vector<session::ProtocolRecord> protocols;
  session::VerdictInputs verdictInputs;
};

dsp::Spectrum psdFromJson(const QJsonObject& result) {
  dsp::Spectrum s;
  const QJsonObject psd = result.value("psd").toObject();
  for (const QJsonValue& v : psd.value("frequency_hz").toArray())
    s.frequency_hz.push_back(v.toDouble());
  for (const QJsonValue& v : psd.value("density_deg2_per_hz").toArray())
    s.density.push_back(v.toDouble());
  return s;
}

namespace {

// The result without its arrays (the PSD, Welch's PSD, the transfer function, the correlation).
QJsonObject withoutArrays(QJsonObject result) {
  for (const char* key : {"psd", "welch_psd", "transfer", "error_correlation_deg2"})
    result.remove(QLatin1String(key));
  return result;
}

QString kindText(session::RunKind kind) {
  switch (kind) {
    case session::RunKind::Linearity:
      return SessionView::tr("linearity");
    case session::RunKind::Dynamic:
      return SessionView::tr("dynamic");
    case session::RunKind::Trial:
      return SessionView::tr("trial");
    case session::RunKind::Rest:
      return SessionView::tr("at rest");
    default:
      return SessionView::tr("other");
  }
}

QString statusText(session::RunStatus status) {
  switch (status) {
    case session::RunStatus::Running:
      return SessionView::tr("running");
    case session::RunStatus::Completed:
      return SessionView::tr("completed");
    case session::RunStatus::Interrupted:
      return SessionView::tr("interrupted");
    default:
      return SessionView::tr("failed");
  }
}

}  // namespace

SessionView::SessionView(QWidget* parent)
    : QWidget(parent), nssDirectory_(report::defaultNssDirectory()) {
  verdict_ = new VerdictBanner;
  summary_ = new QTextBrowser;
  summary_->setObjectName("sessionSummary");
  psd_ = new SpectrumPlot;
  psd_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("error PSD, °²/Hz"); });
  psd_->setLogY(true);
  psd_->setLogX(true);
  linearity_ = new LinearityChart;
  window_ = new QComboBox;
  window_->setObjectName("reanalysisWindow");
  for (auto w : {dsp::LagWindow::TukeyHanning, dsp::LagWindow::Parzen, dsp::LagWindow::Bartlett}) {
    window_->addItem(QString::fromStdString(dsp::lagWindowName(w)), static_cast<int>(w));
  }
  maxLag_ = new QDoubleSpinBox;
  maxLag_->setRange(0, 3600);
  retranslate(maxLag_, "suffix", [w = maxLag_] { w->setSuffix(tr(" s")); });
  retranslate(maxLag_, "setSpecialValueText",
              [w = maxLag_] { w->setSpecialValueText(tr("by the rule")); });
  reanalyse_ = withText(new QPushButton, [] { return tr("&Re-analyse"); });
  reanalyse_->setObjectName("reanalyse");
  connect(reanalyse_, &QPushButton::clicked, this, &SessionView::reanalyse);
  verify_ = withText(new QPushButton, [] { return tr("&Verify"); });
  verify_->setObjectName("verify");
  connect(verify_, &QPushButton::clicked, this, &SessionView::verify);
  log_ = new QListWidget;
  log_->setObjectName("reviewLog");
  revisions_ = new QListWidget;
  revisions_->setObjectName("revisions");
  revisions_->setMaximumHeight(90);
  connect(revisions_, &QListWidget::itemChanged, this, [this] { overlayRevisions(); });
  auto* controls = new QFormLayout;
  controls->addRow(boundLabel([] { return tr("Lag window"); }), window_);
  controls->addRow(boundLabel([] { return tr("Maximum lag"); }), maxLag_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(reanalyse_);
  buttons->addWidget(verify_);
  controls->addRow(buttons);
  auto* left = new QVBoxLayout;
  left->addWidget(verdict_);
  left->addWidget(summary_, 1);
  left->addLayout(controls);
  left->addWidget(boundLabel([] { return tr("Analysis revisions (checked: on the plot)"); }));
  left->addWidget(revisions_);
  left->addWidget(log_);
  auto* right = new QVBoxLayout;
  right->addWidget(withToolbar(psd_), 1);
  right->addWidget(linearity_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 2);
  layout->addLayout(right, 3);
  clearView(false);
}

QString SessionView::summaryText() const {
  return summary_->toPlainText();
}

void SessionView::open(const QString& path) {
  load(path, false);
}

void SessionView::clearView(bool keepLog) {
  dynamicRun_.reset();
  verdict_->clearVerdict();
  summary_->clear();
  psd_->removeCurves();
  psd_->replot();
  linearity_->setTable({});
  showRevisions({});
  if (!keepLog) log_->clear();
  reanalyse_->setEnabled(false);
  verify_->setEnabled(false);
}

// keepLog: the same session read again after a re-analysis keeps what the log says about it.
void SessionView::load(const QString& path, bool keepLog) {
  path_ = path;
  clearView(keepLog);
  // The summary is drawn again in the new language from what is held (keyed: each open replaces).
  retranslate(summary_, "summary", [this, name = QFileInfo(path).fileName()] {
    summary_->setPlainText(tr("Reading %1…").arg(name));
  });
  runInBackground(
      this,
      [path] {
        session::SessionReader reader(path);
        Loaded data;
        data.metadata = reader.metadata();
        data.runs = reader.runs();
        data.integrity = reader.openReport();
        data.protocols = reader.protocols();
        data.verdictInputs = session::verdictInputs(reader);
        const auto run = reader.lastRun(session::RunKind::Dynamic);
        // One result parsed at a time, its arrays dropped before the next is read.
        using Part = session::SessionReader::Part;
        for (const auto& head : reader.analyses(Part::WithoutResult)) {
          if (head.kind == "linearity") data.linearity = reader.analysis(head.id);
          if (!run || head.kind != "dynamic" || head.runId != run->id) continue;
          Revision r{*reader.analysis(head.id), {}};
          r.psd = psdFromJson(r.record.result);
          r.record.result = withoutArrays(std::move(r.record.result));
          data.revisions.push_back(std::move(r));
        }
        // The latest revision (as SessionReader::latestAnalysis picks it).
        for (const auto& r : data.revisions)
          if (!data.dynamic || r.record.revision > data.dynamic->revision) data.dynamic = r.record;
        return data;
      },
      [this, path](Loaded data) {
        if (path != path_) return;  // another session was opened meanwhile
        showRevisions(std::move(data.revisions));
        retranslate(summary_, "summary", [this, data = std::move(data)] { show(data); });
        reanalyse_->setEnabled(dynamicRun_.has_value());
        verify_->setEnabled(true);
        dsp::releaseFreedMemory();  // the reading's and the replaced view's buffers
        emit loaded(path_);
      },
      [this, path](const QString& error) {
        if (path != path_) return;
        retranslate(summary_, "summary", [this, error] { summary_->setPlainText(error); });
        emit openFailed(path, error);
        emit failed(tr("Open session"), error);
      });
}

namespace {

const QColor kRevisionColors[] = {QColor(214, 39, 40), QColor(31, 119, 180), QColor(44, 160, 44),
                                  QColor(148, 103, 189), QColor(140, 86, 75)};

QString revisionText(const session::AnalysisRecord& a) {
  const double sigma = a.result.value("error_rms_deg").toDouble();
  const QString window = a.parameters.value("analysis").toObject().value("window").toString();
  return SessionView::tr("rev. %1: σ = %2°, %3, %4 — %5")
      .arg(a.revision)
      .arg(QLocale().toString(sigma, 'f', 4), window, a.createdUtc.left(16).replace('T', ' '),
           a.reason.isEmpty() ? SessionView::tr("first analysis") : a.reason);
}

}  // namespace

void SessionView::showRevisions(std::vector<Revision> revisions) {
  shownRevisions_ = std::move(revisions);
  const std::size_t count = shownRevisions_.size();
  {
    const QSignalBlocker quiet(revisions_);
    revisions_->clear();
    for (std::size_t i = 0; i < count; ++i) {
      auto* item = new QListWidgetItem;
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(i + 1 == count ? Qt::Checked : Qt::Unchecked);
      revisions_->addItem(item);
    }
  }
  // The rows' texts follow the interface language; their check marks stay.
  retranslate(revisions_, "revisions", [this] {
    const QSignalBlocker quiet(revisions_);
    for (int row = 0; row < revisions_->count(); ++row)
      revisions_->item(row)->setText(
          revisionText(shownRevisions_[static_cast<std::size_t>(row)].record));
  });
  overlayRevisions();
}

// The checked revisions' PSDs on one plot, each named by its revision and σ.
void SessionView::overlayRevisions() {
  psd_->removeCurves();
  for (int row = 0; row < revisions_->count(); ++row) {
    if (revisions_->item(row)->checkState() != Qt::Checked) continue;
    const auto& [a, psd] = shownRevisions_[static_cast<std::size_t>(row)];
    const double sigma = a.result.value("error_rms_deg").toDouble();
    psd_->setCurve(
        [revision = a.revision, sigma] {
          return tr("rev. %1: σ %2°").arg(revision).arg(QLocale().toString(sigma, 'f', 4));
        },
        kRevisionColors[row % 5], psd);
  }
  psd_->fitToData();
  psd_->replot();
}

void SessionView::show(const Loaded& d) {
  const auto& m = d.metadata;
  QStringList html;
  html << "<h3>" + (m.device.type + " " + m.device.model).toHtmlEscaped() + "</h3>";
  // Only the fields that were filled in: an empty one printed "firmware" with nothing after it.
  QStringList item, people;
  if (!m.device.serial.isEmpty()) item << tr("serial %1").arg(m.device.serial);
  if (!m.device.firmware.isEmpty()) item << tr("firmware %1").arg(m.device.firmware);
  if (!m.operatorName.isEmpty()) people << tr("operator %1").arg(m.operatorName);
  if (!m.customer.name.isEmpty()) people << tr("customer %1").arg(m.customer.name);
  if (!m.lab.name.isEmpty()) people << tr("lab %1").arg(m.lab.name);
  if (!item.isEmpty()) html << item.join(", ").toHtmlEscaped();
  if (!people.isEmpty()) html << people.join("; ").toHtmlEscaped();
  if (m.standLeverArm_m || m.shipLeverArm_m) {
    const auto metres = [](const std::optional<double>& v) {
      return v ? tr("%1 m").arg(QLocale().toString(*v)) : tr("not given");
    };
    html << tr("Lever arm (height above the roll axis): on the stand %1, on the ship %2")
                .arg(metres(m.standLeverArm_m), metres(m.shipLeverArm_m))
                .toHtmlEscaped();
  }
  html << tr("Created %1 with RollBench %2 (%3)")
              .arg(m.createdUtc, m.softwareVersion, m.gitHash)
              .toHtmlEscaped();
  // The runs the results come from first; interrupted or failed attempts apart, below them.
  const auto runLine = [](const session::RunInfo& r) {
    // "linearity — linearity" said nothing twice: the kind only when the name is the kind.
    const bool bare = r.name.isEmpty() || r.name == session::kindName(r.kind);
    const QString what = bare ? kindText(r.kind) : tr("%1 — %2").arg(kindText(r.kind), r.name);
    return tr("%1 (%2) %3")
        .arg(what, statusText(r.status), storedText(r.statusDetail))
        .trimmed()
        .toHtmlEscaped();
  };
  const auto listRuns = [&](const QString& heading, bool completed) {
    QStringList lines;
    for (const auto& r : d.runs)
      if ((r.status == session::RunStatus::Completed) == completed) lines << runLine(r);
    if (lines.isEmpty()) return;
    html << "<b>" + heading + "</b>";
    html << lines;
  };
  listRuns(tr("Runs"), true);
  listRuns(tr("Interrupted, failed or unfinished attempts"), false);
  dynamicRun_.reset();
  if (d.dynamic) {
    dynamicRun_ = d.dynamic->runId;
    const QJsonObject& r = d.dynamic->result;
    const QJsonArray ci = r.value("error_rms_ci95_deg").toArray();
    html << "<b>" +
                tr("σ = %1° (95 % CI %2–%3°), bias %4°, revision %5")
                    .arg(QLocale().toString(r.value("error_rms_deg").toDouble(), 'f', 4),
                         QLocale().toString(ci.at(0).toDouble(), 'f', 4),
                         QLocale().toString(ci.at(1).toDouble(), 'f', 4),
                         QLocale().toString(r.value("bias_deg").toDouble(), 'f', 4))
                    .arg(d.dynamic->revision) +
                "</b>";
  } else {
    html << tr("No dynamic result stored.");
  }
  linearity_->setTable(d.linearity ? d.linearity->result : QJsonObject{});
  html << (d.integrity.ok() ? tr("Integrity: no problem found on opening.")
                            : tr("Integrity: %1 problem(s) found.").arg(d.integrity.issues.size()));
  for (const auto& p : d.protocols) {
    html << tr("Protocol %1 issued %2 — %3")
                .arg(p.protocolId, p.issuedUtc,
                     p.isSigned ? tr("signed by %1").arg(p.signer) : tr("unsigned"))
                .toHtmlEscaped();
  }
  summary_->setHtml(html.join("<br>"));
  verdict_->setVerdict(session::decideVerdict(d.verdictInputs), d.verdictInputs);
}

}  // namespace rb::ui
