#pragma once
// One session for QA, read-only: the item, the runs and their status, the latest dynamic result
// with its error PSD, the linearity table, the integrity check, the protocols; re-analysis with
// other parameters (stored as a new revision, the original kept) and verification (the keyless
// checks and the lab's signatures of its content digest).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonObject>
#include <QListWidget>
#include <QPushButton>
#include <QTextBrowser>
#include <QWidget>

#include "common/verdict_banner.h"
#include "plots/linearity_chart.h"
#include "plots/spectrum_plot.h"

namespace rb::ui {

class SessionView : public QWidget {
  Q_OBJECT
 public:
  explicit SessionView(QWidget* parent = nullptr);
  // Clears the view (nothing of the previous session stays: PSD, K chart, log, verdict; Re-analyse
  // and Verify disabled), then reads the file in the background; loaded() follows, or
  // openFailed() and failed() with the view left empty but for the error.
  void open(const QString& path);
  QString path() const { return path_; }
  QString summaryText() const;
  // The session's one verdict, as the banner above the summary shows it.
  const VerdictBanner* verdictBanner() const { return verdict_; }
  void reanalyse();
  // Verify checks the lab's signatures against this NSS database (default: the lab's).
  void setNssDirectory(const QString& directory) { nssDirectory_ = directory; }
  void verify();
  // The dynamic run's analysis revisions, oldest first, each a checkable row; the checked ones
  // are overlaid on the PSD plot (the latest is checked on opening).
  QListWidget* revisions() const { return revisions_; }

 signals:
  void loaded(const QString& path);
  void openFailed(const QString& path, const QString& error);
  void failed(const QString& title, const QString& message);
  void reanalysed(double sigma_deg);
  void verified(bool ok, const QString& report);

 private:
  struct Loaded;
  // A revision as the view holds it: its result without the arrays, its PSD apart (a 1 kHz
  // result's JSON holds ~10^6 numbers the view never shows).
  struct Revision {
    session::AnalysisRecord record;
    dsp::Spectrum psd;
  };
  void load(const QString& path, bool keepLog);
  void clearView(bool keepLog);
  void show(const Loaded& data);
  void showRevisions(std::vector<Revision> revisions);
  void overlayRevisions();

  QString path_;
  VerdictBanner* verdict_;
  QTextBrowser* summary_;
  SpectrumPlot* psd_;
  LinearityChart* linearity_;
  QComboBox* window_;
  QDoubleSpinBox* maxLag_;
  QListWidget* log_;
  QListWidget* revisions_;
  std::vector<Revision> shownRevisions_;
  QPushButton *reanalyse_, *verify_;
  std::optional<qint64> dynamicRun_;
  QString nssDirectory_;
};

// The σ-PSD of a stored analysis result (analysisToJson's "psd").
dsp::Spectrum psdFromJson(const QJsonObject& result);

}  // namespace rb::ui
